#!/usr/bin/env bash
# calibrate_damage_recovers.sh FE2DEM SOURCE_DIR WORKDIR: scripts/calibrate_damage.py recovers
# the parameters of a uniaxial-stress curve that the damage material itself produced (one 3D
# element of fe2dem macro pulled past its peak into softening), within 0.5 %.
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
# the unit cube's face 1 (x = 1) and face 3 (y = 1) give the axial and lateral strains
/usr/bin/python3 - <<'PY'
import numpy as np
d = np.genfromtxt("run/curve.csv", delimiter=",", names=True)
with open("curve_as_curves.csv", "w") as f:
    f.write("control_strain,control_stress,eps_xx,eps_yy,eps_zz\n")
    for r in d:
        f.write(f"{r['u1_x']:.17g},{r['F1_x']:.17g},{r['u1_x']:.17g},{r['u3_y']:.17g},{r['u3_y']:.17g}\n")
PY
/usr/bin/python3 "$src/scripts/calibrate_damage.py" curve_as_curves.csv --prm fit.prm --plot fit.png
/usr/bin/python3 - <<'PY'
import re
text = open("fit.prm").read()
get = lambda name: float(re.search(rf"set {name}\s*=\s*(\S+)", text).group(1))
known = {"Young's modulus": 2e9, "Poisson's ratio": 0.2, "Threshold strain": 1e-4,
         "Peak strain": 4e-4, "Softening strain": 1e-3}
for name, value in known.items():
    assert abs(get(name) / value - 1) < 5e-3, (name, get(name), value)
print("recovered", {name: get(name) for name in known})
PY
