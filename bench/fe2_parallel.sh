#!/usr/bin/env bash
# Parallel efficiency of an FE^2 run (docs/fe2.md, "Cost"): the biaxial example at 4 x 8 cells
# (128 RVEs of 200 spheres, 500 DEM steps per increment, 3 load steps) on 1 rank with 1 and 2
# RVE threads and on 2 ranks with 1 thread each, interleaved twice, on this machine; the
# contact-network tangent (the example's own perturbation tangent would add DEM runs per point).
# Usage: bench/fe2_parallel.sh [OUT] (FE2DEM=path/to/fe2dem if not build/fe2dem)
set -euo pipefail
cd "$(dirname "$0")/.."
fe2dem=${FE2DEM:-build/fe2dem}
out=${1:-output/fe2_parallel}
mpirun=(mpirun -np 2)
if [ "$(id -u)" = 0 ]; then mpirun+=(--allow-run-as-root --oversubscribe); fi
job=(examples/fe2/biaxial.prm --set "Mesh/Coarse cell size=0.0125"
     --set "Material/RVE/Sample/Particle counts=200" --set "Material/RVE/Sample/Seeds=1,2"
     --set "Material/RVE/Steps per increment=500" --set "Load stepping/End time=0.03"
     --set "Material/RVE/Tangent=contact network" --set "Material/RVE/Secant update=false"
     --set "Material/RVE/Sample/Cache folder=$out/samples" --set "Output/VTU interval=0"
     --set "Material/RVE/Snapshots/Interval=0")
"$fe2dem" macro "${job[@]}" --output "$out/warmup" --set "Load stepping/End time=0.01" > /dev/null
run() { # name, command...: wall seconds and the RVE line
  local name=$1; shift
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > "$out/$name.log" 2>&1
  t1=$(date +%s.%N)
  printf "%-22s %8.2f s   %s\n" "$name" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" \
    "$(grep -o 'RVEs: .* updates.*' "$out/$name.log" | sed 's/ in .* s of RVE/ .../')"
}
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for round in 1 2; do
  run "1 rank, 1 thread #$round" "$fe2dem" macro "${job[@]}" --output "$out/t1" \
    --set "Material/RVE/Threads=1"
  run "1 rank, 2 threads #$round" "$fe2dem" macro "${job[@]}" --output "$out/t2" \
    --set "Material/RVE/Threads=2"
  run "2 ranks, 1 thread #$round" "${mpirun[@]}" "$fe2dem" macro "${job[@]}" --output "$out/r2" \
    --set "Material/RVE/Threads=1"
done
for f in t1 t2 r2; do cmp -s "$out/t1/curve.csv" "$out/$f/curve.csv" && same=identical || same=differs
  echo "curve.csv of $f against 1 rank, 1 thread: $same"; done
