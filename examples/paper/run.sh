#!/usr/bin/env bash
# Reproduces the self-healing study (shared/spec/paper.md, Figs. 2-4) and the healing strategies
# beyond it, then plots them:
#   examples/paper/run.sh [--quick] [--set KEY=VALUE]... [--jobs N] [--out DIR] [--fe2dem PATH]
# --quick: 216 spheres at dt = tc/50 (a smoke run of a few minutes); default: 1728 at tc/200.
# --set KEY=VALUE: a parameter for every run (preparation and loading), e.g. the variants of
# docs/validation.md: "Protocol/Relaxation/Sliding friction=1" (friction while unloading).
# Steps: (1) one prepared sample (sinter + relax, reused when DIR/prepared exists); (2) the
# loading curves of Fig. 2 from it, the weak ones saving their state at the healing strains;
# (3) the healing branches of Figs. 3-4 and the strategies, each resumed from the weak run's
# saved state; (4) scripts/plot_paper.py. Independent curves run in parallel (xargs -P N).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
quick=0 jobs=$(nproc) out="" fe2dem="$root/build/fe2dem" sets=()
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --set) sets+=(--set "$2"); shift ;;
    --jobs) jobs=$2; shift ;;
    --out) out=$2; shift ;;
    --fe2dem) fe2dem=$2; shift ;;
    *) echo "usage: $0 [--quick] [--set KEY=VALUE]... [--jobs N] [--out DIR] [--fe2dem PATH]" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$fe2dem" ] || { echo "no fe2dem at $fe2dem: build it (scripts/build) or pass --fe2dem" >&2; exit 2; }
if [ $quick = 1 ]; then
  out=${out:-$root/output/paper-quick}
  size=(--set "Particles/Generate/Count=216" --set "Simulation/Time step fraction=0.02")
else
  out=${out:-$root/output/paper}
  size=()
fi
mkdir -p "$out"
log() { echo "[run.sh $(date +%H:%M:%S)] $*" >&2; }

# (1) the prepared sample
if [ ! -f "$out/prepared/state_after_relax.h5" ]; then
  log "preparing the sample -> $out/prepared"
  "$fe2dem" rve "$here/prepare.prm" "${size[@]}" "${sets[@]}" --output "$out/prepared" 2> "$out/prepared.log" \
    || { cat "$out/prepared.log" >&2; exit 1; }
fi
# every loading run uses the prepared run's time step (a scene with other friction modes would
# otherwise take another tc)
dt=$(sed -n 's/.*dt = \([0-9.e+-]*\) s.*/\1/p' "$out/prepared.log" | head -1)
[ -n "$dt" ] || { echo "cannot read the time step from $out/prepared.log" >&2; exit 1; }
base=("${size[@]}" "${sets[@]}" --set "Simulation/Time step=$dt"
      --set "Simulation/Restart file=$out/prepared/state_after_relax.h5")

# Loading: compression to 15 % (the paper heals up to 12 %), tension to 3 %, both reaching the
# end at T/2 with the same peak wall speed per strain (T proportional to the end strain).
comp=(--set "Protocol/Uniaxial/Direction=compression" --set "Protocol/Uniaxial/End strain=0.15"
      --set "Protocol/Uniaxial/Period=1.2e-5")
tens=(--set "Protocol/Uniaxial/Direction=tension" --set "Protocol/Uniaxial/End strain=0.03"
      --set "Protocol/Uniaxial/Period=2.4e-6")
k2=5e6
comp_heal="0.016 0.019 0.022 0.026 0.035 0.045 0.12"
tens_heal="0.005 0.006 0.007 0.009"
join() { local IFS=,; echo "$*"; }

# A job is one line: NAME ARGS... (ARGS already quoted for xargs); run_job writes $out/NAME.
jobfile=$out/jobs.txt
: > "$jobfile"
job() { printf '%q ' "$@" | sed 's/ $//' >> "$jobfile"; echo >> "$jobfile"; } # no trailing blank: -L 1 would join lines
run_jobs() {
  export fe2dem here out
  xargs -P "$jobs" -L 1 bash -c '
    name=$0; mkdir -p "$out/$name"
    if [ -f "$out/$name/state_after_uniaxial.h5" ]; then exit 0; fi
    start=$(date +%s)
    "$fe2dem" rve "$here/uniaxial.prm" "$@" --output "$out/$name" 2> "$out/$name/log.txt" \
      || { echo "FAILED: $name (see $out/$name/log.txt)" >&2; exit 1; }
    echo "[run.sh] $name done in $(( $(date +%s) - start )) s" >&2' < "$jobfile"
  : > "$jobfile"
}

# (2) Fig. 2: compression and tension for several kc (weak 1/5 saves its healing states)
for kc in 0.2 1 20; do
  kcv=$(awk "BEGIN{print $kc*$k2}")
  extra_c=() extra_t=()
  if [ $kc = 0.2 ]; then
    extra_c=(--set "Protocol/Uniaxial/Save strains=$(join $comp_heal)"
             --set "Protocol/Uniaxial/Snapshot strains=0.02,0.05,0.15")
    extra_t=(--set "Protocol/Uniaxial/Save strains=$(join $tens_heal)"
             --set "Protocol/Uniaxial/Snapshot strains=0.01,0.03")
  fi
  job "comp_kc$kc" "${base[@]}" "${comp[@]}" --set "Protocol/Uniaxial/Adhesion=$kcv" "${extra_c[@]}"
  job "tens_kc$kc" "${base[@]}" "${tens[@]}" --set "Protocol/Uniaxial/Adhesion=$kcv" "${extra_t[@]}"
done
# rolling and torsion friction 0.2 (paper: tensile peak +20 %)
job "tens_kc0.2_mur0.2" "${base[@]}" "${tens[@]}" --set "Protocol/Uniaxial/Adhesion=1e6" \
  --set "Contact/Rolling friction=0.2" --set "Contact/Torsion friction=0.2"
log "Fig. 2 curves: $(wc -l < "$jobfile") runs, $jobs at a time"
run_jobs

# (3) healing branches from the weak runs' saved states
heal() { # NAME STATE DIRECTION_ARGS... -- trigger at kc ramp
  local name=$1 state=$2; shift 2
  local args=("$@")
  job "$name" "${base[@]}" --set "Simulation/Restart file=$state" --set "Protocol/Uniaxial/Resume=true" "${args[@]}"
}
for e in $comp_heal; do
  heal "comp_heal1_at$e" "$out/comp_kc0.2/state_strain_$(printf %.4f $e).h5" "${comp[@]}" \
    --set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=$e" \
    --set "Protocol/Uniaxial/Healing/Adhesion=5e6"
done
for e in $tens_heal; do
  for to in 1 20; do
    heal "tens_heal${to}_at$e" "$out/tens_kc0.2/state_strain_$(printf %.4f $e).h5" "${tens[@]}" \
      --set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=$e" \
      --set "Protocol/Uniaxial/Healing/Adhesion=$(awk "BEGIN{print $to*$k2}")"
  done
done
# beyond the paper: healing ramped over a time span, and triggered by damage indicators (tension,
# kc 1/5 -> 1, from the prepared sample)
ramp=$(awk "BEGIN{print 0.2 * 2.4e-6}")
heal "beyond_ramp_at0.005" "$out/tens_kc0.2/state_strain_0.0050.h5" "${tens[@]}" \
  --set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=0.005" \
  --set "Protocol/Uniaxial/Healing/Adhesion=5e6" --set "Protocol/Uniaxial/Healing/Ramp time=$ramp"
for level in 0.3 0.6; do
  job "beyond_stiffness_loss$level" "${base[@]}" "${tens[@]}" \
    --set "Protocol/Uniaxial/Healing/Trigger=stiffness loss" --set "Protocol/Uniaxial/Healing/At=$level" \
    --set "Protocol/Uniaxial/Healing/Adhesion=5e6"
done
job "beyond_broken_rate" "${base[@]}" "${tens[@]}" \
  --set "Protocol/Uniaxial/Healing/Trigger=broken rate" --set "Protocol/Uniaxial/Healing/At=10" \
  --set "Protocol/Uniaxial/Healing/Adhesion=5e6"
# local healing at 0.005: only the damaged contacts (broken since the start or pulling on the
# tensile branch), or only the pairs in a slab of the sample: the middle one, or the one next to
# the fixed wall (where the study's sample cracks; docs/validation.md). From the prepared sample,
# so that "broken" counts from the start of loading.
local_heal() { # NAME WHERE FROM TO
  job "$1" "${base[@]}" "${tens[@]}" \
    --set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=0.005" \
    --set "Protocol/Uniaxial/Healing/Adhesion=5e6" --set "Protocol/Uniaxial/Healing/Where=$2" \
    --set "Protocol/Uniaxial/Healing/Region from=$3" --set "Protocol/Uniaxial/Healing/Region to=$4"
}
local_heal beyond_damaged_at0.005 damaged 0 1
local_heal beyond_region_at0.005 region 0.3 0.7
local_heal beyond_region_fixed_end_at0.005 region 0 0.3
log "healing branches: $(wc -l < "$jobfile") runs, $jobs at a time"
run_jobs

# (4) figures
log "plotting -> $out/*.png"
/usr/bin/python3 "$root/scripts/plot_paper.py" "$out"
