#!/usr/bin/env bash
# Runs the notched-bar example without and with healing, and once with a softening law, then
# plots the force-displacement curves.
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
# Without the damage cap the law softens past its peak; the local damage then localises and the
# run stops cleanly (exit status 3) where displacement control cannot follow, keeping the curve
# and fields up to the last converged step.
status=0
"${run[@]}" "$fe2dem" macro examples/macro/notched_bar.prm --output output/macro/softening \
  --set "Material/Damage/Maximum damage=0.95" --set "Material/Damage/Peak strain=3e-4" \
  --set "Material/Damage/Softening strain=5e-3" --set "Load stepping/End time=1" || status=$?
if [ "$status" != 3 ] && [ "$status" != 0 ]; then exit "$status"; fi
/usr/bin/python3 scripts/plot_macro.py output/macro/no_healing/curve.csv \
  output/macro/healing/curve.csv output/macro/softening/curve.csv \
  --labels "damage capped at 0.5, no healing" "capped, healing at t = 1.5" \
  "softening (stops at snap-back)" --boundary 1 --output output/macro/notched_bar_curves.png
