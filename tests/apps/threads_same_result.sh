#!/usr/bin/env bash
# threads_same_result.sh FE2DEM SCENE WORKDIR: the scene on 1, 2 and 3 threads over its pair
# loop ends in byte-identical particle files and stress columns of curve.csv (the energy
# columns agree to round-off: dem/pair_threads.h).
set -euo pipefail
fe2dem=$1 scene=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
for t in 1 2 3; do
  "$fe2dem" rve "$scene" --set "Simulation/Progress=false" --set "Particles/Generate/Count=2000" \
    --set "Simulation/Number of steps=1500" --set "Simulation/Snapshot interval=0" \
    --set "Simulation/Threads=$t" --output "$work/t$t"
done
for t in 2 3; do
  cmp "$work/t1/particles_final.csv" "$work/t$t/particles_final.csv"
  /usr/bin/python3 - "$work/t1/curve.csv" "$work/t$t/curve.csv" <<'PY'
import csv, sys
rows = [list(csv.DictReader(open(f))) for f in sys.argv[1:]]
assert len(rows[0]) == len(rows[1]) > 2
for a, b in zip(*rows):
    for k in a:
        if not k.startswith(("stored_", "dissipated_", "energy_")):
            assert a[k] == b[k], (k, a[k], b[k])
        else:
            x, y = float(a[k]), float(b[k])
            assert abs(x - y) <= 1e-9 * max(1.0, abs(x)), (k, x, y)
PY
done
echo "1, 2 and 3 threads: the same particles and stresses"
