#!/usr/bin/env bash
# restart_continues.sh FE2DEM SCENE WORKDIR: a run of 2N steps and a run of N steps continued
# from its state_final.h5 for N more must end in identical particle files.
set -euo pipefail
fe2dem=$1 scene=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
common=(--set "Simulation/Progress=false" --set "Particles/Generate/Count=60")
"$fe2dem" rve "$scene" "${common[@]}" --set "Simulation/Number of steps=3000" --output "$work/full"
"$fe2dem" rve "$scene" "${common[@]}" --set "Simulation/Number of steps=1500" --output "$work/split"
"$fe2dem" rve "$scene" "${common[@]}" --set "Simulation/Number of steps=1500" \
  --set "Simulation/Restart file=$work/split/state_final.h5" --output "$work/split"
cmp "$work/full/particles_final.csv" "$work/split/particles_final.csv"
# the continued curve appends to the first half's
[ "$(wc -l < "$work/split/curve.csv")" -eq "$(wc -l < "$work/full/curve.csv")" ]
echo "restart continued bit-identically"
