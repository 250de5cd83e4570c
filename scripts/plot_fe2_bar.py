#!/usr/bin/python3
"""The FE^2 bar (examples/fe2/bar.prm) against fe2dem curves on the same sample, as a PNG.

usage: /usr/bin/python3 scripts/plot_fe2_bar.py BAR/curve.csv CURVES/curves_bar.csv
           [--length L] [--area A] [--output FILE.png] [--check TOL]
The bar's stress is the force on its pulled face (boundary 1) over the face's area, its strain
the face's displacement over the length; the standalone path gives control_strain and
control_stress. Prints the largest stress difference at the strains both reached, relative to
the largest stress; with
--check, exits 1 if it exceeds TOL (ctest uses it).
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("bar")
    parser.add_argument("curves")
    parser.add_argument("--length", type=float, default=1.0)
    parser.add_argument("--area", type=float, default=1.0)
    parser.add_argument("--output", default="fe2_bar.png")
    parser.add_argument("--check", type=float)
    args = parser.parse_args()

    bar = np.genfromtxt(args.bar, delimiter=",", names=True)
    path = np.genfromtxt(args.curves, delimiter=",", names=True)
    eps_fe2, sig_fe2 = bar["u1_x"] / args.length, bar["F1_x"] / args.area
    eps_dem, sig_dem = path["control_strain"], path["control_stress"]
    # the rows at the strains both runs reached (the macro solver may cut a step in between)
    tolerance = 1e-9 * np.max(np.abs(eps_dem))
    pairs = [(i, j) for i in range(len(eps_fe2)) for j in range(len(eps_dem))
             if abs(eps_fe2[i] - eps_dem[j]) <= tolerance]
    if len(pairs) < 2:
        sys.exit("the two runs share no strains: the same increments are needed")
    fe2_rows, dem_rows = np.array(pairs).T
    scale = np.max(np.abs(sig_dem[dem_rows]))
    difference = np.max(np.abs(sig_fe2[fe2_rows] - sig_dem[dem_rows])) / scale
    print(f"FE2 bar against fe2dem curves: largest stress difference {difference:.2e} of the "
          f"largest stress ({len(pairs)} shared strains)")

    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(-eps_dem * 100, -sig_dem / 1e6, "o-", label="fe2dem curves (cell servo)", markersize=5)
    ax.plot(-eps_fe2 * 100, -sig_fe2 / 1e6, "x--", label="FE$^2$ bar, one element", markersize=7)
    ax.set_xlabel("axial compression [%]")
    ax.set_ylabel("axial stress [MPa], compression positive")
    ax.set_title(f"uniaxial stress, same sample and increments ({difference:.1e} apart)", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")
    if args.check is not None and not difference <= args.check:
        sys.exit(f"difference {difference:.2e} above {args.check}")


if __name__ == "__main__":
    main()
