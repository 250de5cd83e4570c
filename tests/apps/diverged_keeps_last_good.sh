#!/usr/bin/env bash
# diverged_keeps_last_good.sh FE2DEM SCENE CSV WORKDIR: a runaway particle stops the run with a
# diagnostic naming it and the step, exit code 3, and the last good state on disk.
fe2dem=$1 scene=$2 csv=$3 work=$4
rm -rf "$work"
out=$("$fe2dem" rve "$scene" --set "Particles/File=$csv" --output "$work" 2>&1); rc=$?
echo "$out"
[ $rc -eq 3 ] || { echo "expected exit code 3, got $rc"; exit 1; }
grep -q "diverged at step 1 .*particle 0" <<<"$out" || { echo "no diagnostic naming particle and step"; exit 1; }
[ -f "$work/state_last_good.h5" ] || { echo "state_last_good.h5 missing"; exit 1; }
echo "diverged run stopped cleanly"
