#!/usr/bin/env bash
# fe2_bar_matches_curves.sh FE2DEM SOURCE_DIR OUT: the FE^2 bar of examples/fe2 (one 3D element
# in uniaxial stress, quick: 4 increments of 9.375e-4 over 500 steps) against fe2dem curves on the
# same sample and increments; passes when the stresses agree within 5e-3 of the largest
# (measured: 1.1e-3, the cell servo's lag against Newton's exact lateral equilibrium).
set -euo pipefail
fe2dem=$1 src=$2 out=$3
rm -rf "$out"; mkdir -p "$out"; cd "$out"
"$fe2dem" macro "$src/examples/fe2/bar.prm" --output bar \
  --set "Material/RVE/Steps per increment=500" --set "Load stepping/End time=0.125" > bar.log
"$fe2dem" curves "$src/examples/fe2/bar_curves.prm" --output curves \
  --set "Path bar/Steps per increment=500" --set "Path bar/Strain=-3.75e-3" \
  --set "Path bar/Increments=4" > curves.log 2>&1
/usr/bin/python3 "$src/scripts/plot_fe2_bar.py" bar/curve.csv curves/curves_bar.csv \
  --output bar.png --check 5e-3
