#!/usr/bin/env bash
# The direct DEM check of the component study (docs/component.md, "The bar made of particles"):
# the notched bar of ../notched_bar.prm made of 10^4 spheres (prepare.prm), pulled in tension
# (tension.prm) without healing, then healed at the strain HEAL of the unhealed run's softening
# branch (every contact; only the band 0.1 on either side of the notches, as the study's region
# strategy) and pulled on: each healed run continues the unhealed run's state saved at HEAL.
# Usage: examples/component/dem/run.sh [--quick] [--heal STRAIN] [--strategies "none all region"]
#   --quick: 2000 spheres (18 min); the full check: 10^4 spheres (about 1 h; docs/component.md).
# Writes output/component/dem[_quick]/ (COMPONENT_DEM_OUTPUT=DIR instead; FE2DEM=path/to/fe2dem
# if not build/fe2dem). Run from anywhere.
set -euo pipefail
cd "$(dirname "$0")/../../.."
quick=false heal=0.004 strategies="none all region"
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=true ;;
    --heal) heal=$2; shift ;;
    --strategies) strategies=$2; shift ;;
    *) echo "usage: $0 [--quick] [--heal STRAIN] [--strategies \"none all region\"]" >&2; exit 2 ;;
  esac
  shift
done
fe2dem=$(realpath "${FE2DEM:-build/fe2dem}")
here=examples/component/dem
suffix="" ; $quick && suffix="_quick"
out=${COMPONENT_DEM_OUTPUT:-output/component/dem$suffix}
mkdir -p "$out"
out=$(realpath "$out")
size=()
$quick && size=(--set "Particles/Generate/Count=2000")
saves="0.0028, 0.0032, 0.0036, 0.004, 0.0045, $heal" # branch points; the healing strain among them

timed() { # DIR COMMAND...: runs it, its log in DIR.log and wall time in DIR/wall_seconds
  local dir=$1 start; shift
  start=$(date +%s.%N)
  "$@" --output "$dir" > "$dir.log" 2>&1 || { tail -5 "$dir.log" >&2; exit 1; }
  /usr/bin/python3 -c "print($(date +%s.%N) - $start)" > "$dir/wall_seconds"
  echo "$(basename "$dir"): $(tail -1 "$dir.log" | cut -c1-110)"
}

if [ ! -f "$out/prepared/state_after_relax.h5" ]; then
  timed "$out/prepared" "$fe2dem" rve "$here/prepare.prm" "${size[@]}"
fi
tension=("$fe2dem" rve "$here/tension.prm" --set "Simulation/Restart file=$out/prepared/state_after_relax.h5")
for strategy in $strategies; do
  case $strategy in
    none) timed "$out/none" "${tension[@]}" --set "Protocol/Uniaxial/Save strains=$saves" \
            --set "Protocol/Uniaxial/Snapshot strains=0.0025, $heal, 0.016" ;;
    all|region)
      state=$out/none/state_strain_$(printf %.4f "$heal").h5
      [ -f "$state" ] || { echo "no saved state $state: run the none strategy first (it saves $saves)" >&2; exit 1; }
      where=(--set "Protocol/Uniaxial/Healing/Where=$strategy")
      # the band 0.1 on either side of the notches (x = 0.45 .. 0.65 of 1.1), as the study's
      [ "$strategy" = region ] && where+=(--set "Protocol/Uniaxial/Healing/Region axis=x"
        --set "Protocol/Uniaxial/Healing/Region from=0.4091" --set "Protocol/Uniaxial/Healing/Region to=0.5909")
      timed "$out/$strategy" "${tension[@]}" --set "Simulation/Restart file=$state" \
        --set "Particles/Material regions=" --set "Protocol/Uniaxial/Resume=true" \
        --set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=$heal" \
        --set "Protocol/Uniaxial/Healing/Adhesion=5e6" "${where[@]}" \
        --set "Protocol/Uniaxial/Snapshot strains=0.016" ;;
    *) echo "unknown strategy '$strategy' (none, all or region)" >&2; exit 2 ;;
  esac
done
