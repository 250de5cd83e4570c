#!/usr/bin/env bash
# protocol_runs.sh FE2DEM EXAMPLES_PAPER WORKDIR: the study's chain through the CLI on a small
# sample: prepare (sinter, relax) -> compression from the saved sample, saving its state at
# eps = 0.004 -> a healing branch resumed from that state. Checks the outputs and that the branch
# continues from the saved strain with the new adhesion.
set -euo pipefail
fe2dem=$1 ex=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
small=(--set "Particles/Generate/Count=125" --set "Simulation/Time step fraction=0.02")
"$fe2dem" rve "$ex/prepare.prm" "${small[@]}" --output "$work/prepared"
grep -q '^relax,[0-9]*,1,' "$work/prepared/stages.csv"
load=("${small[@]}" --set "Simulation/Restart file=$work/prepared/state_after_relax.h5"
      --set "Protocol/Uniaxial/End strain=0.008" --set "Protocol/Uniaxial/Period=6.4e-7")
"$fe2dem" rve "$ex/uniaxial.prm" "${load[@]}" --set "Protocol/Uniaxial/Save strains=0.004" \
  --set "Protocol/Uniaxial/Snapshot strains=0.008" --output "$work/weak"
for f in curve.csv stages.csv state_strain_0.0040.h5 particles_strain_0.0080.vtu lost_contacts.csv; do
  [ -s "$work/weak/$f" ] || { echo "missing $work/weak/$f"; exit 1; }
done
"$fe2dem" rve "$ex/uniaxial.prm" "${load[@]}" \
  --set "Simulation/Restart file=$work/weak/state_strain_0.0040.h5" --set "Protocol/Uniaxial/Resume=true" \
  --set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=0.004" \
  --set "Protocol/Uniaxial/Healing/Adhesion=5e6" --output "$work/healed"
# the branch starts at the saved strain, healed (kc/k2 = 1), and ends at the end strain
/usr/bin/python3 - "$work/healed/curve.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
first, last = rows[0], rows[-1]
assert abs(float(first["strain"]) - 0.004) < 5e-4, first["strain"]
assert float(first["kc_over_k2"]) == 1.0, first["kc_over_k2"]
assert abs(float(last["strain"]) - 0.008) < 1e-6, last["strain"]
print("healing branch: from eps", first["strain"], "to", last["strain"], "at kc/k2", first["kc_over_k2"])
PY
grep -q '^uniaxial,[0-9]*,1,.*,0.004' "$work/healed/stages.csv"
# the same branch resumed in the weak run's own folder continues its curve from the saved state:
# the weak run's rows beyond it are dropped, the rows before it kept as they were
cp -r "$work/weak" "$work/branch_here"
"$fe2dem" rve "$ex/uniaxial.prm" "${load[@]}" \
  --set "Simulation/Restart file=$work/branch_here/state_strain_0.0040.h5" --set "Protocol/Uniaxial/Resume=true" \
  --set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=0.004" \
  --set "Protocol/Uniaxial/Healing/Adhesion=5e6" --output "$work/branch_here"
/usr/bin/python3 - "$work/weak/curve.csv" "$work/branch_here/curve.csv" "$work/healed/curve.csv" <<'PY'
import csv, sys
weak, here, healed = (list(csv.DictReader(open(f))) for f in sys.argv[1:])
steps = [int(r["step"]) for r in here]
assert steps == sorted(set(steps)), "the continued curve is not monotonic in its steps"
first = int(healed[0]["step"])  # the branch's first row: the step after the saved state
kept = [r for r in weak if int(r["step"]) < first]
same = lambda a, b: {k: v for k, v in a.items() if k != "wall_seconds"} == {k: v for k, v in b.items() if k != "wall_seconds"}
assert all(same(a, b) for a, b in zip(kept, here[:len(kept)])), "rows before the saved state changed"
assert len(here) == len(kept) + len(healed), (len(here), len(kept), len(healed))
assert all(same(a, b) for a, b in zip(healed, here[len(kept):])), "the branch's rows differ"
print("branch resumed in the weak run's folder:", len(kept), "rows kept,", len(here) - len(kept), "appended")
PY
# local healing from the prepared sample: only the pairs in the middle slab heal at 0.004; the
# sample's own kc stays weak, and the end stress lies between the weak and the fully healed run
"$fe2dem" rve "$ex/uniaxial.prm" "${load[@]}" \
  --set "Protocol/Uniaxial/Healing/Trigger=strain" --set "Protocol/Uniaxial/Healing/At=0.004" \
  --set "Protocol/Uniaxial/Healing/Adhesion=5e6" --set "Protocol/Uniaxial/Healing/Where=region" \
  --set "Protocol/Uniaxial/Healing/Region from=0.3" --set "Protocol/Uniaxial/Healing/Region to=0.7" \
  --output "$work/local"
grep -q '^uniaxial,[0-9]*,1,.*,0.004' "$work/local/stages.csv"
/usr/bin/python3 - "$work/weak/curve.csv" "$work/local/curve.csv" "$work/healed/curve.csv" <<'PY'
import csv, sys
end = [list(csv.DictReader(open(f)))[-1] for f in sys.argv[1:]]
weak, local, healed = (float(r["axial_stress_over_sigma0"]) for r in end)
assert float(end[1]["kc_over_k2"]) == 0.2, end[1]["kc_over_k2"]
assert weak < local < healed, (weak, local, healed)
print("local healing: end stress", local, "between weak", weak, "and healed", healed)
PY
# the prepared sample mirrored along z (scripts/mirror_state.py) is the same sample: loaded
# from the other end it has the same initial stiffness and the same end stress
/usr/bin/python3 "$ex/../../scripts/mirror_state.py" "$work/prepared/state_after_relax.h5" \
  "$work/prepared/mirrored.h5"
"$fe2dem" rve "$ex/uniaxial.prm" "${load[@]}" \
  --set "Simulation/Restart file=$work/prepared/mirrored.h5" --output "$work/mirrored"
/usr/bin/python3 - "$work/weak" "$work/mirrored" <<'PY'
import csv, sys
stage = [list(csv.DictReader(open(d + "/stages.csv")))[-1] for d in sys.argv[1:]]
end = [list(csv.DictReader(open(d + "/curve.csv")))[-1] for d in sys.argv[1:]]
c1 = [float(s["initial_stiffness_over_sigma0"]) for s in stage]
sig = [float(e["axial_stress_over_sigma0"]) for e in end]
assert abs(c1[1] / c1[0] - 1) < 1e-3, c1  # measured 5e-6 (round-off)
assert abs(sig[1] / sig[0] - 1) < 1e-3, sig  # measured 1e-5
print("mirrored sample: C1", c1, "end stress", sig)
PY
echo "protocol chain ran"
