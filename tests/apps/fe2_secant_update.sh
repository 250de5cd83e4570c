#!/usr/bin/env bash
# fe2_secant_update.sh FE2DEM SOURCE_DIR WORKDIR: Material/RVE/Secant update (Broyden's update of
# each point's tangent along the Newton iterates) converges to the same curve as the plain
# contact-network tangent, within the Newton tolerance (1e-3), in fewer iterations; and a run
# with it restarts from a checkpoint bit for bit (the update starts afresh from each committed
# state, so nothing of it needs checkpointing).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
fe2dem=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"; cd "$work"
source "$here/fe2_quick_bar.sh"
"$fe2dem" macro "${job[@]}" --output plain > plain.log
"$fe2dem" macro "${job[@]}" --set "Material/RVE/Secant update=true" --output secant > secant.log
"$fe2dem" macro "${job[@]}" --set "Material/RVE/Secant update=true" \
  --set "Load stepping/End time=0.0625" --output restarted > first_half.log
"$fe2dem" macro "${job[@]}" --set "Material/RVE/Secant update=true" --output restarted \
  --set "Output/Restart from=restarted/checkpoint" > second_half.log
cmp secant/curve.csv restarted/curve.csv || { echo "the restarted run differs"; exit 1; }
/usr/bin/python3 - plain/curve.csv secant/curve.csv <<'PY'
import csv, sys
plain, secant = (list(csv.DictReader(open(f))) for f in sys.argv[1:])
assert len(plain) == len(secant), (len(plain), len(secant))
for a, b in zip(plain, secant):
    fa, fb = float(a["F1_x"]), float(b["F1_x"])
    assert abs(fb - fa) <= 1e-3 * abs(fa), (a["step"], fa, fb)
n = [sum(int(r["iterations"]) for r in c) for c in (plain, secant)]
assert n[1] < n[0], n
print("secant update: the same curve within 1e-3, iterations", n[0], "->", n[1], "; restart exact")
PY
