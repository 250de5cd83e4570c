#!/usr/bin/env bash
# fe2_kill_restart.sh FE2DEM SOURCE_DIR OUT: an FE^2 run (the quick bar of examples/fe2,
# checkpointing every step) killed with SIGKILL in the middle of steps 2, 3 and 4 restarts from
# its last checkpoint and ends with the curve of an uninterrupted run, row for row.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
fe2dem=$1 src=$2 out=$3
rm -rf "$out"; mkdir -p "$out"; cd "$out"
source "$here/fe2_quick_bar.sh"
"$fe2dem" macro "${job[@]}" --output whole > whole.log
for step in 2 3 4; do
  dir=killed_$step
  "$fe2dem" macro "${job[@]}" --output "$dir" > "$dir.log" 2>&1 &
  pid=$!
  # mid-step: its first Newton iteration has been printed
  until grep -A1 "^step $step:" "$dir.log" 2>/dev/null | grep -q "iteration"; do
    kill -0 $pid 2>/dev/null || { echo "the run ended before step $step"; exit 1; }
    sleep 0.05
  done
  kill -9 $pid; wait $pid 2>/dev/null || true
  [ -f "$dir/checkpoint/state.txt" ] || { echo "no checkpoint after the kill in step $step"; exit 1; }
  "$fe2dem" macro "${job[@]}" --output "$dir" --set "Output/Restart from=$dir/checkpoint" \
    > "$dir.restart.log"
  grep -q "restarted from" "$dir.restart.log"
  if ! cmp -s whole/curve.csv "$dir/curve.csv"; then
    echo "killed in step $step: the restarted curve differs"; diff whole/curve.csv "$dir/curve.csv"
    exit 1
  fi
  echo "killed in step $step: restarted, curve identical"
done
