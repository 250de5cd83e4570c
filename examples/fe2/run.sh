#!/usr/bin/env bash
# The FE^2 examples (docs/fe2.md): each writes output/fe2/<name>[_quick]/ and a PNG there.
# Usage: examples/fe2/run.sh [--quick] [--ranks N] [bar|biaxial|notched|cyclic|all] [-- MACRO ARGS...]
#   (default: all; MACRO ARGS are added to every fe2dem macro call, e.g.
#    -- --set "Output/Restart from=output/fe2/biaxial/checkpoint" to continue a run)
#   bar      one 3D element in uniaxial stress against fe2dem curves on the same sample
#   biaxial  plane-strain biaxial compression of a 2:1 block (FEMxDEM's biaxialSmooth size)
#   notched  notched bar in tension: no healing, healing of every point, healing by damage level
#   cyclic   the notched bar pulled and unloaded twice: adaptive FE² (frozen points) against full
# --quick runs each in well under a minute (smaller meshes, RVEs and loadings).
# FE2DEM=path/to/fe2dem if the program is not build/fe2dem; FE2_OUTPUT=DIR instead of output/fe2
# (the samples are cached in DIR/samples). Run from anywhere.
set -euo pipefail
cd "$(dirname "$0")/../.."
quick=false ranks=1 which=all extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --) shift; extra=("$@"); break ;;
    --quick) quick=true ;;
    --ranks) ranks=$2; shift ;;
    bar|biaxial|notched|cyclic|all) which=$1 ;;
    *) echo "usage: $0 [--quick] [--ranks N] [bar|biaxial|notched|cyclic|all] [-- MACRO ARGS...]" >&2
       exit 2 ;;
  esac
  shift
done
fe2dem=${FE2DEM:-build/fe2dem}
run=("$fe2dem")
if [ "$ranks" -gt 1 ]; then
  run=(mpirun -np "$ranks")
  if [ "$(id -u)" = 0 ]; then run+=(--allow-run-as-root --oversubscribe); fi
  run+=("$fe2dem")
fi
suffix="" ; $quick && suffix="_quick"
root=${FE2_OUTPUT:-output/fe2}
cache=(--set "Material/RVE/Sample/Cache folder=$root/samples")
python=/usr/bin/python3

# A run that stops early (exit 3: softening the solver cannot follow) keeps its results.
macro() {
  local status=0
  "${run[@]}" macro "$@" "${cache[@]}" ${extra[@]+"${extra[@]}"} || status=$?
  if [ "$status" != 0 ] && [ "$status" != 3 ]; then exit "$status"; fi
}

if [ "$which" = bar ] || [ "$which" = all ]; then
  out=$root/bar$suffix
  q=()
  $quick && q=(--set "Material/RVE/Steps per increment=500" --set "Load stepping/End time=0.125")
  macro examples/fe2/bar.prm --output "$out" "${q[@]}"
  cq=()
  $quick && cq=(--set "Path bar/Steps per increment=500" --set "Path bar/Strain=-3.75e-3"
                --set "Path bar/Increments=4")
  "$fe2dem" curves examples/fe2/bar_curves.prm --output "$out/curves" "${cq[@]}" \
    --set "Sample/Cache folder=$root/samples"
  $python scripts/plot_fe2_bar.py "$out/curve.csv" "$out/curves/curves_bar.csv" \
    --output "$out/bar.png"
fi

if [ "$which" = biaxial ] || [ "$which" = all ]; then
  out=$root/biaxial$suffix
  q=()
  $quick && q=(--set "Mesh/Coarse cell size=0.025" --set "Material/RVE/Sample/Particle counts=200"
               --set "Material/RVE/Sample/Seeds=1,2" --set "Material/RVE/Steps per increment=500"
               --set "Load stepping/End time=0.05" --set "Material/RVE/Snapshots/Interval=1")
  macro examples/fe2/biaxial.prm --output "$out" "${q[@]}"
  $python scripts/plot_macro.py "$out/curve.csv" --labels "FE2, confined at p_r" --boundary 3 \
    --component y --output "$out/biaxial.png"
fi

if [ "$which" = notched ] || [ "$which" = all ]; then
  base=$root/notched$suffix
  q=()
  $quick && q=(--set "Mesh/Length=0.7" --set "Material/RVE/Sample/Particle counts=64"
               --set "Material/RVE/Steps per increment=300" --set "Load stepping/End time=0.24"
               --set "Material/RVE/Snapshots/Points=0.35 0.3" --set "Newton/Maximum iterations=20"
               --set "Load stepping/Minimum step=0.01")
  macro examples/fe2/notched_bar.prm --output "$base/no_healing" "${q[@]}"
  macro examples/fe2/notched_bar.prm --output "$base/healing_all" "${q[@]}" \
    --set "Material/RVE/Healing/Trigger=time"
  macro examples/fe2/notched_bar.prm --output "$base/healing_damaged" "${q[@]}" \
    --set "Material/RVE/Healing/Trigger=damage"
  $python scripts/plot_macro.py "$base/no_healing/curve.csv" "$base/healing_all/curve.csv" \
    "$base/healing_damaged/curve.csv" --boundary 1 \
    --labels "no healing" "every point healed at t = 0.15" "points with damage > 0.02 healed" \
    --output "$base/notched_bar.png"
fi

if [ "$which" = cyclic ] || [ "$which" = all ]; then
  base=$root/notched_cyclic$suffix
  q=()
  $quick && q=(--set "Mesh/Length=0.7" --set "Material/RVE/Sample/Particle counts=64"
               --set "Material/RVE/Steps per increment=300" --set "Load stepping/End time=0.5")
  macro examples/fe2/notched_cyclic.prm --output "$base/adaptive" "${q[@]}"
  macro examples/fe2/notched_cyclic.prm --output "$base/full" "${q[@]}" \
    --set "Material/RVE/Adaptivity/Enabled=false"
  $python scripts/plot_macro.py "$base/full/curve.csv" "$base/adaptive/curve.csv" --boundary 1 \
    --labels "full FE2" "adaptive FE2 (frozen points, tolerance 0.01)" \
    --output "$base/notched_cyclic.png"
fi
