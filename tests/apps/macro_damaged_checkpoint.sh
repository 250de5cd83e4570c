#!/usr/bin/env bash
# macro_damaged_checkpoint.sh FE2DEM JOB WORKDIR: through the real command, a restart from a
# checkpoint with one byte flipped in any of its files, or from a checkpoint of another mesh,
# exits 1 naming the file or the parameter (no signal, no backtrace) and leaves no output; the
# intact checkpoint still restarts.
set -uo pipefail
fe2dem=$1 job=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
quiet=(--set "Output/VTU interval=0")
"$fe2dem" macro "$job" "${quiet[@]}" --set "Load stepping/End time=0.2" --output "$work/first" \
  > "$work/first.log" || { echo "the first run failed"; exit 1; }
restart() { # checkpoint, output, extra settings... -> sets rc and out
  local checkpoint=$1 output=$2; shift 2
  out=$("$fe2dem" macro "$job" "${quiet[@]}" --set "Output/Restart from=$checkpoint" \
        --output "$output" "$@" 2>&1); rc=$?
}
failures=0
refused() { # regex, output dir
  if [ "$rc" != 1 ] || ! grep -qE -- "$1" <<<"$out" || grep -qiE "signal|stack|backtrace" <<<"$out" ||
     [ -e "$2" ]; then
    echo "NOT REFUSED AS EXPECTED (rc $rc, want 1 and /$1/, no $2): $out"; failures=$((failures + 1))
  else
    echo "refused (rc 1): $(head -c 160 <<<"$out")"
  fi
}
for file in "$work"/first/checkpoint/*; do
  name=$(basename "$file")
  copy=$work/flipped_$name
  cp -r "$work/first/checkpoint" "$copy"
  size=$(stat -c %s "$copy/$name")
  byte=$(od -An -tu1 -j $((size / 2)) -N1 "$copy/$name" | tr -d ' ')
  printf "$(printf '\\%03o' $(((byte + 1) % 256)))" |
    dd of="$copy/$name" bs=1 seek=$((size / 2)) conv=notrunc status=none
  restart "$copy" "$work/out_$name"
  refused "$name' is damaged" "$work/out_$name"
done
restart "$work/first/checkpoint" "$work/out_mesh" --set "Mesh/Global refinements=1"
refused "belongs to another job: Mesh/Global refinements is 2 there and 1 here" "$work/out_mesh"
# the states a kill leaves: during the first checkpoint (only an incomplete .tmp) and during
# the swap of a new checkpoint for the old one (no checkpoint, a complete .tmp and .old)
mkdir -p "$work/first_kill/checkpoint.tmp"
cp "$work/first/checkpoint/state.txt" "$work/first_kill/checkpoint.tmp"
restart "$work/first_kill/checkpoint" "$work/out_first_kill"
refused "checkpoint.tmp' is the incomplete first checkpoint .* run without Output/Restart from" \
  "$work/out_first_kill"
mkdir -p "$work/swap"
cp -r "$work/first/checkpoint" "$work/swap/checkpoint.tmp"
cp -r "$work/first/checkpoint" "$work/swap/checkpoint.old"
rm "$work/swap/checkpoint.old/manifest.txt"
restart "$work/swap/checkpoint" "$work/out_swap" --set "Load stepping/End time=0.3"
if [ "$rc" != 0 ] || ! grep -q "restarting from the complete '.*swap/checkpoint.tmp'" <<<"$out"; then
  echo "a kill during the swap was not restarted from checkpoint.tmp (rc $rc): $out"
  failures=$((failures + 1))
fi
restart "$work/first/checkpoint" "$work/out_intact" --set "Load stepping/End time=0.3"
if [ "$rc" != 0 ]; then echo "the intact checkpoint did not restart: $out"; exit 1; fi
[ "$failures" = 0 ] && echo "every damaged or foreign checkpoint was refused"
