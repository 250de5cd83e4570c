#!/usr/bin/env bash
# A healing agent (species): the study's sample with a share f of its particles labelled as an
# agent (material 1, mechanically the matrix's own), loaded in tension at the weak adhesion
# kc = k2/5; at 0.5 % strain only the damaged contacts (broken or pulling on the tensile branch)
# that touch an agent particle heal to kc = k2 (Protocol/Uniaxial/Healing/Material = 1). Against
# no healing and healing every damaged contact (f = 1): how much strength which agent share buys.
#   examples/paper/healing_agent.sh [--quick] [--jobs N] [--out DIR] [--fe2dem PATH]
# --quick: 216 spheres at dt = tc/50 (some 30 s); default: 1728 at tc/200 (some 15 min on 2 cores).
# Writes DIR/<run>/ (curve.csv, stages.csv), DIR/healing_agent.csv and DIR/healing_agent.png.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
quick=0 jobs=$(nproc) out="" fe2dem="$root/build/fe2dem"
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --jobs) jobs=$2; shift ;;
    --out) out=$2; shift ;;
    --fe2dem) fe2dem=$2; shift ;;
    *) echo "usage: $0 [--quick] [--jobs N] [--out DIR] [--fe2dem PATH]" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$fe2dem" ] || { echo "no fe2dem at $fe2dem: build it (scripts/build) or pass --fe2dem" >&2; exit 2; }
if [ $quick = 1 ]; then
  out=${out:-$root/output/healing-agent-quick}
  size=(--set "Particles/Generate/Count=216" --set "Simulation/Time step fraction=0.02")
else
  out=${out:-$root/output/healing-agent}
  size=()
fi
mkdir -p "$out"
shares="0.1 0.2 0.5"
two=(--set "Particles/Density=2000, 2000")
species() { echo "Particles/Generate/Material fractions=$(awk "BEGIN{print 1 - $1}"), $1"; }

export fe2dem here out
# One job line, its arguments quoted (no trailing blank: xargs -L 1 would join the next line).
job() { printf '%q ' "$@" | sed 's/ $//'; echo; }
# Runs one job per input line, NAME SCENE ARGS... (quoted), at most $jobs at a time: writes
# $out/NAME/ and $out/NAME.log; a run whose final state exists is not repeated.
run_jobs() {
  xargs -P "$jobs" -L 1 bash -c '
    name=$0 scene=$1; shift; mkdir -p "$out/$name"
    ls "$out/$name"/state_after_* > /dev/null 2>&1 && exit 0
    "$fe2dem" rve "$here/$scene" "$@" --output "$out/$name" 2> "$out/$name.log" \
      || { cat "$out/$name.log" >&2; exit 1; }'
}

# (1) one prepared sample per share: the same seed, so the same spheres; the labels do not
# change the preparation (one law for all pairs)
for f in $shares; do
  job "prepared_$f" prepare.prm "${size[@]}" "${two[@]}" --set "$(species $f)"
done | run_jobs
dt=$(sed -n 's/.*dt = \([0-9.e+-]*\) s.*/\1/p' "$out/prepared_0.2.log" | head -1)
[ -n "$dt" ] || { echo "cannot read the time step from $out/prepared_0.2.log" >&2; exit 1; }

# (2) tension at kc = k2/5; healing at 0.5 % of the damaged contacts with an agent particle
load=(--set "Simulation/Time step=$dt" --set "Protocol/Uniaxial/Direction=tension"
      --set "Protocol/Uniaxial/End strain=0.03" --set "Protocol/Uniaxial/Period=2.4e-6"
      --set "Protocol/Uniaxial/Adhesion=1e6")
heal=(--set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=0.005"
      --set "Protocol/Uniaxial/Healing/Adhesion=5e6" --set "Protocol/Uniaxial/Healing/Where=damaged")
from() { echo "Simulation/Restart file=$out/prepared_$1/state_after_relax.h5"; }
{
  for f in $shares; do
    job "agent_$f" uniaxial.prm "${size[@]}" "${two[@]}" --set "$(species $f)" \
      --set "$(from $f)" "${load[@]}" "${heal[@]}" --set "Protocol/Uniaxial/Healing/Material=1"
  done
  job none uniaxial.prm "${size[@]}" "${two[@]}" --set "$(species 0.2)" --set "$(from 0.2)" \
    "${load[@]}"
  job all_damaged uniaxial.prm "${size[@]}" "${two[@]}" --set "$(species 0.2)" \
    --set "$(from 0.2)" "${load[@]}" "${heal[@]}"
} | run_jobs

# (3) the table and the figure
/usr/bin/python3 "$root/scripts/plot_healing_agent.py" "$out"
