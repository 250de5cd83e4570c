#!/usr/bin/env bash
# The component study of self-healing (docs/component.md): a notched component loaded past its
# peak under path following, healed under load, reloaded, with four healing strategies (none;
# every point at t_h; each point once its damage passes 0.02; every point in a band around the
# notch at t_h) at three levels of description:
#   continuum  FE with the damage law calibrated (scripts/calibrate_damage.py) to homogenised
#              curves of the very RVE samples (fe2dem curves calibration.prm)
#   strengthened  the same, with a strengthened skeleton and a healing decay strain fitted
#              through three healing states (calibration_strengthened.prm): healed points
#              fail again, and heal less the farther they were strained (not in the defaults)
#   adaptive   FE^2 with frozen points (Material/RVE/Adaptivity)
#   full       FE^2, a DEM RVE at every quadrature point
# then tabulates peak, healed peak, recovered strength, wall time and DEM particle-steps
# (scripts/component_study.py) and plots every curve in one PNG.
# Usage: examples/component/study.sh [--quick] [--component bar|beam] [--ranks N]
#          [--levels "continuum [strengthened] adaptive full"] [--strategies "none all damaged region"]
#          [--calibration-set KEY=VALUE ...] [--fe2-set KEY=VALUE ...] [--resume]
#   --component: bar (default), the double-notched bar in tension of notched_bar.prm (t_h =
#     0.32), or beam, the notched beam in three-point bending of notched_beam.prm (t_h = 0.7;
#     its continuum law uses Mazars' tension-driven equivalent strain: the load patch
#     compresses the beam's top).
#   --quick: a smaller component (bar 0.7 long; beam 0.9 x 0.3), RVEs of 64 spheres, 300 DEM
#     steps per increment (minutes); the full study: RVEs of 200 spheres, 1000 steps.
#   --calibration-set: a --set for the calibration's fe2dem curves (a perturbation).
#   --fe2-set: a --set for the FE^2 levels' fe2dem macro runs (e.g. the RVE tangent).
#   --strategies: only these healing strategies.
#   --resume: keep the calibration and the runs an interrupted study finished, and continue a
#     run it interrupted from that run's last checkpoint (every run checkpoints each step).
# Writes output/component[_beam][_quick]/ (FE2DEM=path/to/fe2dem if not build/fe2dem;
# COMPONENT_OUTPUT=DIR instead; COMPONENT_SAMPLES=DIR caches the samples elsewhere than
# output/fe2/samples). Run from anywhere.
set -euo pipefail
cd "$(dirname "$0")/../.."
quick=false component=bar ranks=1 levels="continuum adaptive full"
strategies="none all damaged region"
calibration_sets=() fe2_sets=() resume=false
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=true ;;
    --component) component=$2; shift ;;
    --ranks) ranks=$2; shift ;;
    --levels) levels=$2; shift ;;
    --strategies) strategies=$2; shift ;;
    --calibration-set) calibration_sets+=(--set "$2"); shift ;;
    --fe2-set) fe2_sets+=(--set "$2"); shift ;;
    --resume) resume=true ;;
    *) echo "usage: $0 [--quick] [--component bar|beam] [--ranks N] [--levels \"continuum adaptive full\"] [--strategies \"none all damaged region\"] [--calibration-set KEY=VALUE] [--fe2-set KEY=VALUE] [--resume]" >&2; exit 2 ;;
  esac
  shift
done
case "$component" in
  bar|beam) ;;
  *) echo "$0: --component must be bar or beam, not '$component'" >&2; exit 2 ;;
esac
fe2dem=$(realpath "${FE2DEM:-build/fe2dem}")
run=("$fe2dem")
if [ "$ranks" -gt 1 ]; then
  run=(mpirun -np "$ranks")
  if [ "$(id -u)" = 0 ]; then run+=(--allow-run-as-root --oversubscribe); fi
  run+=("$fe2dem")
fi
suffix="" ; $quick && suffix="_quick"
[ "$component" = beam ] && suffix="_beam$suffix"
out=${COMPONENT_OUTPUT:-output/component$suffix}
mkdir -p "$out"
out=$(realpath "$out")
here=$(pwd)/examples/component
cache=${COMPONENT_SAMPLES:-output/fe2/samples}
heal_level=0.02

rve=(--set "Material/RVE/Sample/Cache folder=$cache")
particles=200 steps=1000
if $quick; then
  particles=64 steps=300
  rve+=(--set "Material/RVE/Sample/Particle counts=$particles"
        --set "Material/RVE/Steps per increment=$steps")
fi
# Per component: its job files, geometry, the opening's points, the healing band, t_h and the
# load whose force-displacement curve the table reads.
geometry=() equivalent=energy
if [ "$component" = bar ]; then
  geometry_prm=$here/notched_bar.prm fe2_prm=$here/fe2.prm heal_time=0.32
  length=1.1 width=0.4
  $quick && length=0.7 && geometry=(--set "Mesh/Length=$length")
  read -r lips region < <(/usr/bin/python3 -c "m = $length / 2; print(f'{m - 0.05:g},{$width:g};{m + 0.05:g},{$width:g} {m - 0.1:g},0;{m + 0.1:g},{$width:g}')")
  load=(--force F1_x --title "notched bar in tension")
else
  geometry_prm=$here/notched_beam.prm fe2_prm=$here/fe2_beam.prm heal_time=0.7
  length=1.7 width=0.4
  $quick && length=0.9 width=0.3 && geometry=(--set "Mesh/Length=$length" --set "Mesh/Width=$width")
  read -r lips region < <(/usr/bin/python3 -c "m = $length / 2; print(f'{m - 0.05:g},0;{m + 0.05:g},0 {m - 0.1:g},0;{m + 0.1:g},{$width:g}')")
  equivalent=Mazars
  load=(--force=-F9_y --title "notched beam in three-point bending")
fi
geometry+=(--set "Path following/Opening points=${lips/;/; }")
region=${region/;/; }

# Level 1's law: calibrated to the samples' tension curve and the same curve healed at 0.9 %
# (LEVEL continuum: the healed phase on a held skeleton, the healed curve to 1.2 %; LEVEL
# strengthened: on a strengthened skeleton with a healing decay strain, through the healed
# curve followed to 3.6 %, past its peak, and two more healed at 2 % and 4 %:
# calibration_strengthened.prm).
calibrate() {
  local level=$1 skeleton=$2 file=calibration.prm late=() curves=$out/calibration_$1
  if [ "$skeleton" = strengthened ]; then
    file=calibration_strengthened.prm
    late=(--set "Path tension_healed_late/Steps per increment=$steps"
          --set "Path tension_healed_far/Steps per increment=$steps")
  fi
  "$fe2dem" curves "$here/$file" --output "$curves" \
    --set "Sample/Particle counts=$particles" --set "Sample/Cache folder=$cache" \
    --set "Path tension/Steps per increment=$steps" \
    --set "Path tension_healed/Steps per increment=$steps" ${late[@]+"${late[@]}"} \
    "${calibration_sets[@]}" > "$out/calibration_$level.log"
  [ "$skeleton" = strengthened ] &&
    late=(--healed "$curves/curves_tension_healed_late.csv" --healing-strain 0.02
          --healed "$curves/curves_tension_healed_far.csv" --healing-strain 0.04 --fit-decay)
  /usr/bin/python3 scripts/calibrate_damage.py "$curves/curves_tension.csv" \
    --healed "$curves/curves_tension_healed.csv" --healing-strain 0.009 ${late[@]+"${late[@]}"} \
    --healing-model phase --skeleton "$skeleton" --prm "$out/damage_fit_$level.prm" \
    --plot "$out/damage_fit_$level.png"
  cat > "$out/$level.prm" <<PRM
# Level 1 of the component study: the component with the damage law fitted to the RVEs'
# curves ($skeleton skeleton). The law is fitted above the confinement, so the faces carry no
# pressure: compare forces above the initial (step 0) force.
include $geometry_prm
subsection Material
  set Model = damage
  include $out/damage_fit_$level.prm
  subsection Damage
    # the consistent tangent cycles between loading and unloading states of the localising
    # points (docs/fem.md); the secant one converges, linearly, as the FE^2 levels do
    set Tangent = secant
    # energy for the bar; Mazars (extension only) for the beam, whose top the load compresses
    set Equivalent strain = $equivalent
  end
end
subsection Newton
  set Maximum iterations = 100
end
PRM
}
for level in continuum strengthened; do
  skeleton=held; [ "$level" = strengthened ] && skeleton=strengthened
  if [[ " $levels " == *" $level "* ]] && ! { $resume && [ -f "$out/$level.prm" ]; }; then
    calibrate "$level" "$skeleton"
  fi
done

# One run: LEVEL STRATEGY; its wall time goes to DIR/wall_seconds.
one() {
  local level=$1 strategy=$2 dir="$out/$1/$2" job args=()
  case "$level" in
    continuum|strengthened) job="$out/$level.prm"
      case "$strategy" in
        none) args=(--set "Material/Damage/Healing trigger=none") ;;
        all) args=(--set "Material/Damage/Healing trigger=time"
                   --set "Material/Damage/Healing time=$heal_time") ;;
        damaged) args=(--set "Material/Damage/Healing trigger=damage level"
                       --set "Material/Damage/Healing level=$heal_level") ;;
        region) args=(--set "Material/Damage/Healing trigger=time"
                      --set "Material/Damage/Healing time=$heal_time"
                      --set "Material/Damage/Healing region=$region") ;;
      esac ;;
    adaptive|full) job="$fe2_prm"
      args=("${rve[@]}" ${fe2_sets[@]+"${fe2_sets[@]}"}
            --set "Material/RVE/Adaptivity/Enabled=$([ "$level" = adaptive ] && echo true || echo false)")
      case "$strategy" in
        none) args+=(--set "Material/RVE/Healing/Trigger=none") ;;
        all) args+=(--set "Material/RVE/Healing/Trigger=time"
                    --set "Material/RVE/Healing/Time=$heal_time") ;;
        damaged) args+=(--set "Material/RVE/Healing/Trigger=damage"
                        --set "Material/RVE/Healing/Level=$heal_level") ;;
        region) args+=(--set "Material/RVE/Healing/Trigger=time"
                       --set "Material/RVE/Healing/Time=$heal_time"
                       --set "Material/RVE/Healing/Region=$region") ;;
      esac ;;
  esac
  if $resume && [ -f "$dir/wall_seconds" ]; then
    echo "$level/$strategy: kept ($(tail -1 "$dir/run.log" | cut -c1-80))"
    return
  fi
  mkdir -p "$dir"
  # Every run checkpoints each step, so that one killed before its end (the full study's runs
  # take up to hours) continues from its last checkpoint under --resume: its log goes on in
  # run.log, and its wall time adds each earlier piece up to that piece's last checkpoint.
  local start status=0 prior=0 restart=()
  if $resume && [ -f "$dir/started" ] && [ -d "$dir/checkpoint" ]; then
    local saved before
    saved=$(find "$dir/checkpoint" -type f -printf '%T@\n' | sort -n | tail -1)
    before=$(cat "$dir/wall_prior" 2>/dev/null || echo 0)
    prior=$(/usr/bin/python3 -c "print($before + max(0, ${saved:-0} - $(cat "$dir/started")))")
    echo "$prior" > "$dir/wall_prior"
    restart=(--set "Output/Restart from=$dir/checkpoint")
    echo "study.sh: resumed from $dir/checkpoint at $(date -u +%FT%TZ)" >> "$dir/run.log"
    echo "$level/$strategy: resumed from its checkpoint (${prior%.*} s before)"
  else
    rm -f "$dir/wall_prior"
    : > "$dir/run.log"
  fi
  start=$(date +%s.%N)
  echo "$start" > "$dir/started"
  "${run[@]}" macro "$job" --output "$dir" "${geometry[@]}" "${args[@]}" \
    --set "Output/Checkpoint interval=1" ${restart[@]+"${restart[@]}"} >> "$dir/run.log" 2>&1 ||
    status=$?
  /usr/bin/python3 -c "print($prior + $(date +%s.%N) - $start)" > "$dir/wall_seconds"
  rm -f "$dir/started" "$dir/wall_prior"
  # exit status 3: the run stopped early (kept its results; the table says how far it got)
  if [ "$status" != 0 ] && [ "$status" != 3 ]; then
    tail -5 "$dir/run.log" >&2
    exit "$status"
  fi
  echo "$level/$strategy: $(tail -1 "$dir/run.log" | cut -c1-100)"
}

for level in $levels; do
  for strategy in $strategies; do
    one "$level" "$strategy"
  done
done
/usr/bin/python3 scripts/component_study.py "$out" --levels $levels --heal-time "$heal_time" "${load[@]}" \
  --output "$out/component.png" --table "$out/table.md" --json "$out/numbers.json"
