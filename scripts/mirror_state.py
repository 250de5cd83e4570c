#!/usr/bin/python3
"""Mirror a saved walled state of `fe2dem rve` along z (z -> z_lo + z_hi - z):

    /usr/bin/python3 scripts/mirror_state.py STATE.h5 MIRRORED.h5

Particles, their velocities, spins, forces and torques, the contact histories and the two z
walls (swapped, with their neighbour lists) are reflected; loading the mirrored state asks
whether a result belongs to the sample or to the loading (which wall moves): docs/validation.md,
"Where tension fails"."""
import shutil
import sys

import h5py

Z_LOWER, Z_UPPER = 4, 5  # walls x-, x+, y-, y+, z-, z+


def reflect(f, name, pseudo=False):
    """A true vector's z component flips; a pseudovector's (spin, torque) x and y components."""
    a = f[name][:]
    if a.size:
        if pseudo:
            a[:, :2] *= -1
        else:
            a[:, 2] *= -1
        f[name][...] = a


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    shutil.copy(sys.argv[1], sys.argv[2])
    with h5py.File(sys.argv[2], "r+") as f:
        if f["walls/position"].shape[0] != 6:
            sys.exit("mirror_state.py: the state must have the six walls of a box")
        zs = f["walls/position"][Z_LOWER] + f["walls/position"][Z_UPPER]
        for name in ("particles/position", "neighbours/reference_position"):
            a = f[name][:]
            a[:, 2] = zs - a[:, 2]
            f[name][...] = a
        reflect(f, "particles/velocity")
        reflect(f, "particles/force")
        reflect(f, "particles/spin", pseudo=True)
        reflect(f, "particles/torque", pseudo=True)
        for g in ["neighbours/pair_history"] + [f"neighbours/wall{w}/history" for w in range(6)]:
            reflect(f, g + "/xi_t")  # tangential and rolling springs: relative displacements
            reflect(f, g + "/xi_r")
            f[g + "/xi_o"][...] = -f[g + "/xi_o"][:]  # torsion: an angle about the normal
        for name, mirrored, signed in (("walls/position", True, False),
                                       ("walls/start_position", True, False),
                                       ("neighbours/reference_wall_position", True, False),
                                       ("walls/velocity", False, True),
                                       ("walls/start_time", False, False),
                                       ("walls/normal_force", False, False)):
            a = f[name][:]
            lower, upper = a[Z_UPPER], a[Z_LOWER]
            if mirrored:
                lower, upper = zs - lower, zs - upper
            if signed:
                lower, upper = -lower, -upper
            a[Z_LOWER], a[Z_UPPER] = lower, upper
            f[name][...] = a
        f.move(f"neighbours/wall{Z_LOWER}", "neighbours/swap")
        f.move(f"neighbours/wall{Z_UPPER}", f"neighbours/wall{Z_LOWER}")
        f.move("neighbours/swap", f"neighbours/wall{Z_UPPER}")


if __name__ == "__main__":
    main()
