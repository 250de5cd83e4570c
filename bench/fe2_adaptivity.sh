#!/usr/bin/env bash
# Adaptive FE², frozen points (docs/fe2.md, "Adaptive FE²"): accuracy against cost of
# Material/RVE/Adaptivity/Tolerance. The quick notched bar of examples/fe2 (26 cells, 104 RVEs of
# 64 spheres, 300 DEM steps per increment) under two load programmes, each run in full FE² and
# with adaptivity at several tolerances:
#   cyclic     pulled to 2.2e-3, unloaded to 4e-4, reloaded, unloaded, reloaded to 2.4e-3 (before
#              the notch roots fail), 32 steps;
#   monotonic  pulled to 2.4e-3 in 24 steps (nothing unloads: every point stays in DEM).
# Prints per run: the largest force error against full FE² (relative to its peak), the share of
# point-steps answered by DEM, the particle-steps, Newton iterations and wall time; writes
# OUT/adaptivity.csv for scripts/plot_adaptivity.py.
# SHARING=1 adds shared points (Material/RVE/Adaptivity/Sharing) to the adaptive runs (PARALLEL
# too); EXTRAPOLATE=1 lets their frozen points follow unloading branches on
# (Material/RVE/Adaptivity/Extrapolate unloading; with KEEP=1 and a copy of the full run in OUT,
# only the adaptive runs are made). SET="KEY=VALUE" adds one --set to every run.
# EXAMPLE3=1 runs instead example 3 (examples/fe2/notched_bar.prm: 42 cells, 168 RVEs of 200
# spheres, 1000 DEM steps per increment) pulled monotonically to t = 0.2.
# PAST_PEAK=1 runs instead the same bar (the component study's, examples/component/fe2.prm) under
# path following on the upper notch's opening, through its peak and softening to t = 0.6: the
# errors are then read at equal pseudo-time (the opening), and the peak force's error is
# reported too.
# PARALLEL=1 runs instead the cyclic load, full and at the default tolerance, on 1 rank and on 2
# ranks of 1 RVE thread each, interleaved twice: wall times and each rank's idle share.
# Usage: bench/fe2_adaptivity.sh [OUT=output/fe2_adaptivity] (FE2DEM=path/to/fe2dem if not
# build/fe2dem; TOLERANCES="0.002 0.005 0.01 0.02 0.05" by default; KEEP=1 keeps the runs that
# OUT already holds, with their wall times, and makes only the others; the table is rewritten).
set -euo pipefail
cd "$(dirname "$0")/.."
fe2dem=${FE2DEM:-build/fe2dem}
out=${1:-output/fe2_adaptivity}
tolerances=${TOLERANCES:-0.002 0.005 0.01 0.02 0.05}
sharing=false; [ -n "${SHARING:-}" ] && sharing=true
extrapolate=false; [ -n "${EXTRAPOLATE:-}" ] && extrapolate=true
mkdir -p "$out"
base=(examples/fe2/notched_bar.prm --set "Mesh/Length=0.7"
      --set "Material/RVE/Sample/Particle counts=64" --set "Material/RVE/Steps per increment=300"
      --set "Load stepping/Initial step=0.025" --set "Load stepping/Maximum step=0.025"
      --set "Material/RVE/Sample/Cache folder=$out/samples" --set "Output/VTU interval=0"
      --set "Material/RVE/Snapshots/Interval=0" --set "Material/RVE/Threads=2")
declare -A programme=(
  [cyclic]="0 0, 0.2 2.2e-3, 0.35 4e-4, 0.5 2.2e-3, 0.65 4e-4, 0.8 2.4e-3"
  [monotonic]="0 0, 0.6 2.4e-3" [example3]="0 0, 1 1.2e-2")
loads="cyclic monotonic"
if [ -n "${EXAMPLE3:-}" ]; then # example 3 at full size, pulled to t = 0.2 (before its peak)
  base=(examples/fe2/notched_bar.prm --set "Material/RVE/Sample/Cache folder=$out/samples"
        --set "Output/VTU interval=0" --set "Material/RVE/Snapshots/Interval=0"
        --set "Output/Checkpoint interval=0")
  loads=example3
fi
if [ -n "${PAST_PEAK:-}" ]; then # the component study's bar under opening control, past its peak
  base=(examples/component/fe2.prm --set "Material/RVE/Sample/Cache folder=$out/samples"
        --set "Output/VTU interval=0" --set "Output/Checkpoint interval=0")
  programme[past_peak]="0 0, 1 1.2e-2"
  loads=past_peak
fi
[ -n "${SET:-}" ] && base+=(--set "$SET")
declare -A end_time=([cyclic]=0.8 [monotonic]=0.6 [example3]=0.2 [past_peak]=0.6)
run() { # load, tolerance (full: adaptivity off)
  local load=$1 tolerance=$2 name="$1_$2" t0 t1
  local a=()
  [ "$tolerance" != full ] && a=(--set "Material/RVE/Adaptivity/Enabled=true"
                                 --set "Material/RVE/Adaptivity/Tolerance=$tolerance"
                                 --set "Material/RVE/Adaptivity/Sharing=$sharing"
                                 --set "Material/RVE/Adaptivity/Extrapolate unloading=$extrapolate")
  if [ -n "${KEEP:-}" ] && [ -f "$out/$name.wall" ]; then # a run made before, kept
    read -r t0 t1 < "$out/$name.wall"
  else
    t0=$(date +%s.%N)
    "$fe2dem" macro "${base[@]}" --set "Load stepping/End time=${end_time[$load]}" \
      --set "Boundary conditions/Displacement=0: y: 0; 1: x: ${programme[$load]}" \
      ${a[@]+"${a[@]}"} --output "$out/$name" > "$out/$name.log" 2>&1 || true
    t1=$(date +%s.%N)
    echo "$t0 $t1" > "$out/$name.wall"
  fi
  /usr/bin/python3 - "$out" "$load" "$tolerance" "$t0" "$t1" <<'PY'
import csv, re, sys
out, load, tolerance, t0, t1 = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
def curve(name):
    rows = list(csv.DictReader(open(f"{out}/{name}/curve.csv")))
    return ([float(r["time"]) for r in rows], [float(r["F1_x"]) for r in rows],
            sum(int(r["iterations"]) for r in rows[1:]))
time, force, newton = curve(f"{load}_{tolerance}")
full_time, full, _ = curve(f"{load}_full")
peak = max(abs(f) for f in full)
# at equal times (steps cut differently under path following: linear between a run's steps;
# only up to where both runs got)
reach = min(time[-1], full_time[-1])
def at(t):
    k = next(k for k in range(1, len(time)) if time[k] >= t)
    return force[k - 1] + (force[k] - force[k - 1]) * (t - time[k - 1]) / (time[k] - time[k - 1])
errors = [abs(at(t) - f) for t, f in zip(full_time[1:], full[1:]) if t <= reach]
error = max(errors) / peak if errors else float("nan")
peak_error = (max(abs(f) for t, f in zip(time, force) if t <= reach) - max(
    abs(f) for t, f in zip(full_time, full) if t <= reach)) / peak
log = open(f"{out}/{load}_{tolerance}.log").read()
work = re.search(r"RVEs: \S+ updates, \S+ DEM steps each, (\S+) particle-steps", log)
modes = re.search(r"point-steps by DEM ([^,\s]+), frozen ([^,\s]+)(?:, shared (\S+))?", log)
share = (float(modes.group(1)) / sum(float(g) for g in modes.groups() if g) if modes else 1.0)
steps = float(work.group(1)) if work else float("nan")
print(f"{load:9s} tolerance {tolerance:>6s}: force error {100 * error:6.3f} % of the peak "
      f"(peak {100 * peak_error:+6.3f} %, to t = {reach:g}), "
      f"DEM point-steps {100 * share:5.1f} %, particle-steps {steps:9.3g}, newton {newton:4d}, "
      f"wall {t1 - t0:6.1f} s")
with open(f"{out}/adaptivity.csv", "a") as f:
    f.write(f"{load},{tolerance},{error},{share},{steps},{newton},{t1 - t0},{peak_error},{reach}\n")
PY
}
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
if [ -n "${PARALLEL:-}" ]; then
  mpirun=(mpirun -np 2)
  if [ "$(id -u)" = 0 ]; then mpirun+=(--allow-run-as-root --oversubscribe); fi
  for round in 1 2; do
    for adaptive in false true; do
      for ranks in 1 2; do
        launch=("$fe2dem")
        [ "$ranks" = 2 ] && launch=("${mpirun[@]}" "$fe2dem")
        t0=$(date +%s.%N)
        "${launch[@]}" macro "${base[@]}" --set "Material/RVE/Threads=1" \
          --set "Load stepping/End time=${end_time[cyclic]}" \
          --set "Boundary conditions/Displacement=0: y: 0; 1: x: ${programme[cyclic]}" \
          --set "Material/RVE/Adaptivity/Enabled=$adaptive" \
          --set "Material/RVE/Adaptivity/Sharing=$($adaptive && echo "$sharing" || echo false)" \
          --output "$out/parallel_${adaptive}_$ranks" > "$out/parallel_${adaptive}_$ranks.log" 2>&1
        t1=$(date +%s.%N)
        printf "round %s, adaptivity %-5s, %s rank(s) x 1 thread: %6.1f s  %s\n" "$round" "$adaptive" \
          "$ranks" "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" \
          "$(grep -o "idle per rank.*" "$out/parallel_${adaptive}_$ranks.log" || true)"
      done
    done
  done
  exit 0
fi
echo "load,tolerance,force_error,dem_share,particle_steps,newton,wall_s,peak_error,reached" > "$out/adaptivity.csv"
for load in $loads; do
  run "$load" full
  for tolerance in $tolerances; do
    run "$load" "$tolerance"
  done
done
