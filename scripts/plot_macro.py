#!/usr/bin/python3
"""Force-displacement curves of `fe2dem macro` runs (curve.csv) as a PNG.

usage: /usr/bin/python3 scripts/plot_macro.py A/curve.csv [B/curve.csv ...]
           [--labels LA LB ...] [--boundary ID] [--component x|y|z] [--output FILE.png]
Plots the mean displacement of boundary ID against the force on it (columns uID_c, FID_c).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("curves", nargs="+")
    parser.add_argument("--labels", nargs="+")
    parser.add_argument("--boundary", default="1")
    parser.add_argument("--component", default="x", choices=["x", "y", "z"])
    parser.add_argument("--output", default="macro_curves.png")
    args = parser.parse_args()
    labels = args.labels or args.curves
    if len(labels) != len(args.curves):
        parser.error("give one label per curve")

    u, f = f"u{args.boundary}_{args.component}", f"F{args.boundary}_{args.component}"
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for path, label in zip(args.curves, labels):
        data = np.genfromtxt(path, delimiter=",", names=True)
        if u not in data.dtype.names:
            raise SystemExit(f"{path}: no column {u}; columns are {', '.join(data.dtype.names)}")
        ax.plot(data[u], data[f], marker=".", markersize=3, label=label)
    ax.set_xlabel(f"mean displacement of boundary {args.boundary}, {args.component}")
    ax.set_ylabel(f"force on boundary {args.boundary}, {args.component} (2D: per thickness)")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.output, dpi=150)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
