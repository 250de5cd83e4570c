#!/usr/bin/env bash
# Accuracy against cost of FE^2 (docs/accuracy-cost.md, "FE^2"): the notched bar of
# examples/fe2 (26 cells, 104 RVEs) pulled to t = 0.2 (0.24 % mean strain, before the notch
# roots fail), one knob at a time against a reference: DEM steps per increment (the RVE's
# loading rate), the tangent, the RVE size, the load step, the mesh. Prints, per run, the force at
# the end, its difference from the reference, Newton iterations, RVE updates, particle-steps and
# wall time. Usage: bench/fe2_accuracy.sh [OUT] (FE2DEM=path/to/fe2dem if not build/fe2dem;
# ONLY="name" runs that knob alone against the reference already in OUT, if there is one).
set -euo pipefail
cd "$(dirname "$0")/.."
fe2dem=${FE2DEM:-build/fe2dem}
out=${1:-output/fe2_accuracy}
mkdir -p "$out"
base=(examples/fe2/notched_bar.prm --set "Mesh/Length=0.7" --set "Load stepping/End time=0.2"
      --set "Material/RVE/Sample/Cache folder=$out/samples" --set "Output/VTU interval=0"
      --set "Material/RVE/Snapshots/Interval=0" --set "Material/RVE/Threads=2")
# reference: 200 spheres, 1200 steps per increment, steps of 0.04, contact-network tangent
ref=(--set "Material/RVE/Sample/Particle counts=200" --set "Material/RVE/Steps per increment=1200")
run() { # name, extra settings...
  local name=$1; shift
  local t0 t1
  if [ -n "${ONLY:-}" ] && [ "$name" != "$ONLY" ] &&
     { [ "$name" != reference ] || [ -f "$out/reference/curve.csv" ]; }; then return; fi
  t0=$(date +%s.%N)
  "$fe2dem" macro "${base[@]}" "${ref[@]}" "$@" --output "$out/$name" > "$out/$name.log" 2>&1 || true
  t1=$(date +%s.%N)
  /usr/bin/python3 - "$out/$name" "$name" "$t0" "$t1" "$out/reference" <<'PY'
import csv, re, sys
folder, name, t0, t1, reference = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
def last(f):
    rows = list(csv.DictReader(open(f + "/curve.csv")))
    return rows[-1], sum(int(r["iterations"]) for r in rows[1:])
row, iterations = last(folder)
ref_row, _ = last(reference)
log = open(folder + ".log").read()
m = re.search(r"RVEs: (\S+) updates, (\S+) DEM steps each, (\S+) particle-steps", log)
updates, work = (m.group(1), m.group(3)) if m else ("-", "- (killed)")
f, fr = float(row["F1_x"]), float(ref_row["F1_x"])
print(f"{name:28s} t={float(row['time']):.3f} F={f:.4e} ({100 * (f / fr - 1):+6.2f} %) "
      f"newton={iterations:4d} updates={updates:>8s} particle-steps={work:>8s} "
      f"wall={t1 - t0:7.1f} s")
PY
}
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
run reference
for steps in 150 300 600; do
  run "steps per increment $steps" --set "Material/RVE/Steps per increment=$steps"
done
run "tangent perturbation" --set "Material/RVE/Tangent=perturbation"
run "tangent elastic" --set "Material/RVE/Tangent=elastic"
run "64 spheres" --set "Material/RVE/Sample/Particle counts=64"
run "400 spheres" --set "Material/RVE/Sample/Particle counts=400"
run "other seeds (4, 5, 6)" --set "Material/RVE/Sample/Seeds=4,5,6"
run "load step 0.02" --set "Load stepping/Initial step=0.02" --set "Load stepping/Maximum step=0.02" \
  --set "Material/RVE/Steps per increment=600"
run "mesh refined once" --set "Mesh/Global refinements=1"
