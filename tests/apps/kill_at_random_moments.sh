#!/usr/bin/env bash
# kill_at_random_moments.sh rve|curves|macro FE2DEM SOURCE_DIR WORKDIR [KILLS]: a real run of the
# command is killed with SIGKILL at KILLS moments spread over its whole length (one random
# moment in each of KILLS equal slices of an uninterrupted run's wall time, so kills land in
# steps, in output and checkpoint writes, and at the end). After each kill every file the run
# left must be usable: the run is resumed the way a user would (from its state, its cached
# samples, its checkpoint) and must end with the uninterrupted run's results, byte for byte.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mode=$1 fe2dem=$2 src=$3 work=$4 kills=${5:-6}
rm -rf "$work"; mkdir -p "$work"; cd "$work"
seed=${KILL_SEED:-$RANDOM}; RANDOM=$seed
echo "kill moments drawn with KILL_SEED=$seed (set it to repeat them)"

case $mode in
  rve) # a plain run continued from a saved state: the state and the curve survive every kill
    job=(rve "$src/examples/rve/random_packing.prm" --set "Particles/Generate/Count=60"
         --set "Simulation/Progress=false" --set "Simulation/Output interval=20"
         --set "Simulation/Snapshot interval=500")
    "$fe2dem" "${job[@]}" --set "Simulation/Number of steps=2000" --output base > /dev/null 2>&1 ||
      { echo "the first half did not run"; exit 1; }
    job+=(--set "Simulation/Number of steps=6000")
    prepare() { cp -r base "$1"; }
    command_for() { cmd=("$fe2dem" "${job[@]}" --set "Simulation/Restart file=$PWD/$1/state_final.h5" --output "$1"); }
    # a kill before the run renamed its new state into place leaves the old one: continue again
    resume() {
      if [ "$(/usr/bin/python3 -c "import h5py,sys; print(int(h5py.File(sys.argv[1])['/'].attrs['step']))" "$1/state_final.h5")" = 2000 ]; then
        command_for "$1"; "${cmd[@]}"
      fi
    }
    results=(curve.csv particles_final.csv particles.pvd particles_00008000.vtu) ;;
  curves) # a fresh study: its cached sample survives every kill and serves the resumed run
    job=(curves "$src/examples/curves/paths.prm" --set "Sample/Particle counts=120"
         --set "Sample/Seeds=1" --set "Paths/Names=compression" --set "Simulation/Progress=false")
    prepare() { :; }
    command_for() { cmd=("$fe2dem" "${job[@]}" --output "$1"); }
    resume() { command_for "$1"; "${cmd[@]}"; }
    results=(curves_compression.csv) ;;
  macro) # an FE^2 run checkpointing every step: the checkpoint survives every kill
    source "$here/fe2_quick_bar.sh"
    job=(macro "${job[@]}")
    prepare() { :; }
    command_for() { cmd=("$fe2dem" "${job[@]}" --output "$1"); }
    # a kill before the first checkpoint was complete is refused as such: start afresh
    resume() {
      if [ -e "$1/checkpoint" ] || [ -e "$1/checkpoint.tmp" ] || [ -e "$1/checkpoint.old" ]; then
        local out
        out=$("$fe2dem" "${job[@]}" --output "$1" --set "Output/Restart from=$1/checkpoint" 2>&1)
        local rc=$?; echo "$out"; [ $rc = 0 ] && return
        grep -q "incomplete first checkpoint.*nothing to restart from" <<<"$out" || return 1
      fi
      "$fe2dem" "${job[@]}" --output "$1"
    }
    results=(curve.csv) ;;
  *) echo "usage: $0 rve|curves|macro FE2DEM SOURCE_DIR WORKDIR [KILLS]"; exit 2 ;;
esac

now() { date +%s.%N; }
prepare whole
command_for whole
t0=$(now)
"${cmd[@]}" > whole.log 2>&1 || { echo "the uninterrupted run failed"; cat whole.log; exit 1; }
length=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { print b - a }')
if [ "$mode" = macro ]; then # that run prepared the samples the others find cached: time one
  prepare timed; command_for timed; t0=$(now)
  "${cmd[@]}" > timed.log 2>&1 || { echo "the second uninterrupted run failed"; exit 1; }
  length=$(awk -v a="$t0" -v b="$(now)" 'BEGIN { print b - a }')
fi
echo "uninterrupted run: $length s"

failures=0
for k in $(seq 1 "$kills"); do
  delay=$(awk -v l="$length" -v k="$k" -v r="$RANDOM" -v n="$kills" \
          'BEGIN { printf "%.3f", l * (k - 1 + r / 32768) / n }')
  dir=killed_$k
  prepare "$dir"
  command_for "$dir"
  "${cmd[@]}" > "$dir.log" 2>&1 & # $! is the command itself, not a subshell
  pid=$!
  sleep "$delay"
  if kill -9 $pid 2>/dev/null; then state="killed after $delay s"; else state="ended before the kill at $delay s"; fi
  wait $pid 2>/dev/null
  if ! resume "$dir" > "$dir.resume.log" 2>&1; then
    echo "$state: the resumed run failed:"; tail -3 "$dir.resume.log"; failures=$((failures + 1))
    continue
  fi
  same=true
  for f in "${results[@]}"; do
    cmp -s "whole/$f" "$dir/$f" || { echo "$state: $f differs from the uninterrupted run's"; same=false; }
  done
  $same && echo "$state: resumed, ${results[*]} identical" || failures=$((failures + 1))
done
[ "$failures" = 0 ] || { echo "$failures of $kills kills left an unusable run"; exit 1; }
echo "every kill left a run that resumed to the uninterrupted results"
