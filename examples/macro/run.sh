#!/usr/bin/env bash
# Runs the notched-bar example without and with healing, then plots the force-displacement
# curves. Usage: examples/macro/run.sh [RANKS] (from the repository root, after building).
set -euo pipefail
cd "$(dirname "$0")/../.."
ranks=${1:-2}
run=(mpirun -np "$ranks")
if [ "$(id -u)" = 0 ]; then run+=(--allow-run-as-root --oversubscribe); fi
fe2dem=${FE2DEM:-build/fe2dem}
"${run[@]}" "$fe2dem" macro examples/macro/notched_bar.prm --output output/macro/no_healing
"${run[@]}" "$fe2dem" macro examples/macro/notched_bar.prm --output output/macro/healing \
  --set "Material/Damage/Healing trigger=time"
/usr/bin/python3 scripts/plot_macro.py output/macro/no_healing/curve.csv \
  output/macro/healing/curve.csv --labels "no healing" "healing at t = 1.5" \
  --boundary 1 --output output/macro/notched_bar_curves.png
