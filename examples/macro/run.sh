#!/usr/bin/env bash
# Runs the notched-bar example without and with healing, and a softening bar under displacement
# control and path following, then plots the force-displacement curves.
# Usage: examples/macro/run.sh [RANKS] from the repository root after building (FE2DEM=path/to/fe2dem
# if the program is not build/fe2dem).
set -euo pipefail
cd "$(dirname "$0")/../.."
ranks=${1:-2}
run=(mpirun -np "$ranks")
if [ "$(id -u)" = 0 ]; then run+=(--allow-run-as-root --oversubscribe); fi
fe2dem=${FE2DEM:-build/fe2dem}
"${run[@]}" "$fe2dem" macro examples/macro/notched_bar.prm --output output/macro/no_healing
"${run[@]}" "$fe2dem" macro examples/macro/notched_bar.prm --output output/macro/healing \
  --set "Material/Damage/Healing trigger=time"
# A softening law with a crack band: displacement control stops cleanly (exit status 3) at the
# snap-back, keeping the curve and fields up to the last converged step; path following on the
# notch opening goes on to the broken bar, on two meshes.
status=0
"${run[@]}" "$fe2dem" macro examples/macro/notched_bar_past_peak.prm \
  --output output/macro/displacement_control --set "Path following/Control=none" \
  --set "Load stepping/Minimum step=1e-3" || status=$?
if [ "$status" != 3 ] && [ "$status" != 0 ]; then exit "$status"; fi
"${run[@]}" "$fe2dem" macro examples/macro/notched_bar_past_peak.prm \
  --output output/macro/past_peak_coarse --set "Mesh/Global refinements=1"
"${run[@]}" "$fe2dem" macro examples/macro/notched_bar_past_peak.prm \
  --output output/macro/past_peak
/usr/bin/python3 scripts/plot_macro.py output/macro/no_healing/curve.csv \
  output/macro/healing/curve.csv \
  --labels "damage capped at 0.5, no healing" "capped, healing at t = 1.5" \
  --boundary 1 --output output/macro/notched_bar_curves.png
/usr/bin/python3 scripts/plot_macro.py output/macro/displacement_control/curve.csv \
  output/macro/past_peak_coarse/curve.csv output/macro/past_peak/curve.csv \
  --labels "displacement control (jumps off the path at the snap-back)" \
  "path following, h = 0.025" "path following, h = 0.0125" \
  --boundary 1 --output output/macro/past_peak_curves.png
