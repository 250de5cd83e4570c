#!/usr/bin/env bash
# calibrate_damage_recovers.sh FE2DEM SOURCE_DIR WORKDIR: scripts/calibrate_damage.py recovers
# the parameters of uniaxial-stress curves that the damage material itself produced (one 3D
# element of fe2dem macro pulled past its peak into softening, and the same healed part-way by
# either healing model, the healed phase also with a strengthened skeleton, healed once or, one
# law through two curves, at two strains, with and without a healing decay strain), within
# 0.5 %.
set -euo pipefail
fe2dem=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"; cd "$work"
cat > bar.prm <<'PRM'
set Dimension = 3
subsection Mesh
  set Type = bar
  set Length = 1
  set Width = 1
  set Thickness = 1
  set Coarse cell size = 1
end
subsection Boundary conditions
  set Symmetry = 0: x; 2: y; 4: z
  set Displacement = 1: x: 0 0, 1 2e-3
  set Pressure = 3: 0
end
subsection Material
  set Model = damage
  set Young's modulus = 2e9
  set Poisson's ratio = 0.2
  subsection Damage
    set Threshold strain = 1e-4
    set Peak strain = 4e-4
    set Softening strain = 1e-3
    set Maximum damage = 0.9999
  end
end
subsection Load stepping
  set End time = 1
  set Initial step = 0.02
  set Maximum step = 0.02
end
subsection Output
  set VTU interval = 0
end
PRM
"$fe2dem" macro bar.prm --output run > run.log
# the same bar pulled twice as far and healed at the first step's end past t = 0.25 (t = 0.26,
# e = 1.04e-3, virgin damage 0.90; its row still shows the stress before healing): 70 % of the
# damage removed, a healed law elastic to 1.5e-3, peaking at 2.5e-3
sed -e 's/1 2e-3/1 4e-3/' -e 's/    set Maximum damage = 0.9999/&\
    set Healing trigger = time\
    set Healing time = 0.25\
    set Healing fraction = 0.7\
    set Healed threshold strain = 1.5e-3\
    set Healed peak strain = 2.5e-3\
    set Healed softening strain = 2e-3/' bar.prm > healed.prm
"$fe2dem" macro healed.prm --output healed > healed.log
# and healed by the healed-phase model (its strains count from the strain of healing)
sed -e 's/set Healing fraction = 0.7/&\
    set Healing model = healed phase/' -e 's/Healed threshold strain = 1.5e-3/Healed threshold strain = 5e-4/' \
    -e 's/Healed peak strain = 2.5e-3/Healed peak strain = 1.5e-3/' healed.prm > phase.prm
"$fe2dem" macro phase.prm --output phase > phase.log
# and with a strengthened skeleton: from 0.90 it loses stiffness as the healed law does since
# healing (on the total strain), failing again within the run (to 4e-3)
sed -e 's/set Healing model = healed phase/&\
    set Healed skeleton = strengthened/' phase.prm > strengthened.prm
"$fe2dem" macro strengthened.prm --output strengthened > strengthened.log
# and the same healed later (t = 0.46, e = 1.84e-3, virgin damage 0.98): one law through both
sed -e 's/set Healing time = 0.25/set Healing time = 0.45/' strengthened.prm > late.prm
"$fe2dem" macro late.prm --output late > late.log
# and both again with a healing decay strain of 2e-3 (eta exp(-kappa_0 / 2e-3): 0.41 and 0.28)
for run in strengthened late; do
  sed -e 's/set Healing fraction = 0.7/&\
    set Healing decay strain = 2e-3/' $run.prm > ${run}_decay.prm
  "$fe2dem" macro ${run}_decay.prm --output ${run}_decay > ${run}_decay.log
done
# the unit cube's face 1 (x = 1) and face 3 (y = 1) give the axial and lateral strains
/usr/bin/python3 - <<'PY'
import numpy as np
for run, name in (("run", "curve_as_curves.csv"), ("healed", "healed_as_curves.csv"),
                  ("phase", "phase_as_curves.csv"),
                  ("strengthened", "strengthened_as_curves.csv"), ("late", "late_as_curves.csv"),
                  ("strengthened_decay", "strengthened_decay_as_curves.csv"),
                  ("late_decay", "late_decay_as_curves.csv")):
    d = np.genfromtxt(f"{run}/curve.csv", delimiter=",", names=True)
    with open(name, "w") as f:
        f.write("control_strain,control_stress,eps_xx,eps_yy,eps_zz\n")
        for r in d:
            f.write(f"{r['u1_x']:.17g},{r['F1_x']:.17g},{r['u1_x']:.17g},{r['u3_y']:.17g},{r['u3_y']:.17g}\n")
# the strengthened skeleton must have failed again by the end (else it would be the phase run)
end = {run: np.genfromtxt(f"{run}/curve.csv", delimiter=",", names=True)["F1_x"][-1]
       for run in ("phase", "strengthened")}
assert end["strengthened"] < 0.8 * end["phase"], end
PY
/usr/bin/python3 "$src/scripts/calibrate_damage.py" curve_as_curves.csv --healed healed_as_curves.csv \
  --healing-strain 1.04e-3 --prm fit.prm --plot fit.png
/usr/bin/python3 "$src/scripts/calibrate_damage.py" curve_as_curves.csv --healed phase_as_curves.csv \
  --healing-strain 1.04e-3 --healing-model phase --prm fit_phase.prm --plot fit_phase.png
/usr/bin/python3 "$src/scripts/calibrate_damage.py" curve_as_curves.csv --healed strengthened_as_curves.csv \
  --healing-strain 1.04e-3 --healing-model phase --skeleton strengthened --prm fit_strengthened.prm \
  --plot fit_strengthened.png
grep -q "set Healed skeleton = strengthened" fit_strengthened.prm
/usr/bin/python3 "$src/scripts/calibrate_damage.py" curve_as_curves.csv --healed strengthened_as_curves.csv \
  --healing-strain 1.04e-3 --healed late_as_curves.csv --healing-strain 1.84e-3 \
  --healing-model phase --skeleton strengthened --prm fit_both.prm --plot fit_both.png
/usr/bin/python3 "$src/scripts/calibrate_damage.py" curve_as_curves.csv \
  --healed strengthened_decay_as_curves.csv --healing-strain 1.04e-3 \
  --healed late_decay_as_curves.csv --healing-strain 1.84e-3 --fit-decay \
  --healing-model phase --skeleton strengthened --prm fit_decay.prm --plot fit_decay.png
/usr/bin/python3 - <<'PY'
import re
virgin = {"Young's modulus": 2e9, "Poisson's ratio": 0.2, "Threshold strain": 1e-4,
          "Peak strain": 4e-4, "Softening strain": 1e-3, "Healing fraction": 0.7,
          "Healed softening strain": 2e-3}
for prm, healed in (("fit.prm", {"Healed threshold strain": 1.5e-3, "Healed peak strain": 2.5e-3}),
                    ("fit_phase.prm", {"Healed threshold strain": 5e-4, "Healed peak strain": 1.5e-3}),
                    ("fit_strengthened.prm", {"Healed threshold strain": 5e-4,
                                              "Healed peak strain": 1.5e-3}),
                    ("fit_both.prm", {"Healed threshold strain": 5e-4, "Healed peak strain": 1.5e-3}),
                    ("fit_decay.prm", {"Healed threshold strain": 5e-4, "Healed peak strain": 1.5e-3,
                                       "Healing decay strain": 2e-3})):
    text = open(prm).read()
    get = lambda name: float(re.search(rf"set {name}\s*=\s*(\S+)", text).group(1))
    for name, value in {**virgin, **healed}.items():
        assert abs(get(name) / value - 1) < 5e-3, (prm, name, get(name), value)
    print(prm, "recovered", {name: get(name) for name in {**virgin, **healed}})
PY
