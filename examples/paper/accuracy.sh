#!/usr/bin/env bash
# Accuracy against cost for the study (docs/accuracy-cost.md): the weak sample (kc = k2/5) in
# uniaxial compression to 5 %, prepared and loaded in one run (chain.prm), varying
#   (a) the time step: tc/50 ... tc/400 of the particle pairs (216 spheres, T = 4e-6 s; tc/25 is
#       refused: the axial walls' kc = 20 k2 on a particle's full mass shortens tc by sqrt(10),
#       so tc/25 of the pairs is tc/7.9 of the walls, above the tc/10 limit), once
#       for preparation and loading together (dt_*), once for the loading of one sample prepared
#       at tc/50 (dtload_*: separates the time step's effect from the sample's),
#   (b) the loading period T: 1e-6 ... 4e-5 s (216 spheres, dt = tc/50),
#   (c) the particle count: 216, 512, 1000, 1728, 8000 with seeds 1-3 (dt = tc/50, T = 4e-6 s),
#   (d) the radius spread the paper leaves open: std 0.05 and 0.2 of the mean (512, seeds 1-3;
#       0.1 is series (c)),
# then tabulates and plots with scripts/plot_accuracy.py:
#   examples/paper/accuracy.sh [--jobs N] [--out DIR] [--fe2dem PATH]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
jobs=$(nproc) out=$root/output/accuracy fe2dem=$root/build/fe2dem
while [ $# -gt 0 ]; do
  case $1 in
    --jobs) jobs=$2; shift ;;
    --out) out=$2; shift ;;
    --fe2dem) fe2dem=$2; shift ;;
    *) echo "usage: $0 [--jobs N] [--out DIR] [--fe2dem PATH]" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$out"
jobfile=$out/jobs.txt
: > "$jobfile"
job() { printf '%q ' "$@" | sed 's/ $//' >> "$jobfile"; echo >> "$jobfile"; }
for f in 50 100 200 400; do
  job "dt_$f" chain.prm --set "Particles/Generate/Count=216" \
    --set "Simulation/Time step fraction=$(awk "BEGIN{print 1/$f}")"
done
for T in 1e-6 2e-6 4e-6 1e-5 4e-5; do
  job "period_$T" chain.prm --set "Particles/Generate/Count=216" --set "Simulation/Time step fraction=0.02" \
    --set "Protocol/Uniaxial/Period=$T"
done
for n in 216 512 1000 1728 8000; do
  for seed in 1 2 3; do
    job "n_${n}_seed$seed" chain.prm --set "Particles/Generate/Count=$n" \
      --set "Simulation/Time step fraction=0.02" --set "Particles/Generate/Seed=$seed"
  done
done
for sd in 0.05 0.2; do
  for seed in 1 2 3; do
    job "spread_${sd}_seed$seed" chain.prm --set "Particles/Generate/Count=512" \
      --set "Simulation/Time step fraction=0.02" --set "Particles/Generate/Seed=$seed" \
      --set "Particles/Generate/Radius standard deviation=$sd"
  done
done
# one sample prepared at tc/50, loaded at four time steps
prep=$out/prepared216
if [ ! -f "$prep/state_after_relax.h5" ]; then
  "$fe2dem" rve "$here/prepare.prm" --set "Particles/Generate/Count=216" \
    --set "Simulation/Time step fraction=0.02" --output "$prep" 2> "$out/prepared216.log"
fi
dt=$(sed -n 's/.*dt = \([0-9.e+-]*\) s.*/\1/p' "$out/prepared216.log" | head -1)
for f in 1 2 4 8; do
  job "dtload_$((50 * f))" uniaxial.prm --set "Particles/Generate/Count=216" \
    --set "Simulation/Restart file=$prep/state_after_relax.h5" \
    --set "Simulation/Time step=$(awk "BEGIN{print $dt / $f}")"
done
export fe2dem here out
xargs -P "$jobs" -L 1 bash -c '
  name=$0 prm=$1; shift; mkdir -p "$out/$name"
  [ -f "$out/$name/state_after_uniaxial.h5" ] && exit 0
  # CPU seconds (user) beside wall seconds: the machine may be shared
  TIMEFORMAT="%R %U"
  { time "$fe2dem" rve "$here/$prm" "$@" --output "$out/$name" 2> "$out/$name/log.txt" ; } \
    2> "$out/$name/time.txt" || { echo "FAILED: $name" >&2; exit 1; }
  echo "[accuracy.sh] $name done" >&2' < "$jobfile"
/usr/bin/python3 "$root/scripts/plot_accuracy.py" "$out"
