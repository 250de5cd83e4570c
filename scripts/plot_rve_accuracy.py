#!/usr/bin/python3
"""Plots the RVE material point's accuracy against cost (bench/rve_accuracy output):

    /usr/bin/python3 scripts/plot_rve_accuracy.py OUTDIR [PNG]

OUTDIR holds tangent.csv, increments.csv and size.csv; PNG defaults to OUTDIR/rve_accuracy.png.
"""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def rows(out, name):
    with open(os.path.join(out, name)) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def tangent_panel(ax, out):
    t = rows(out, "tangent.csv")
    eps = [abs(r["strain"]) for r in t]
    ax.plot(eps, [r["E_a_over_sigma0"] for r in t], "o-", label="(a) contact network")
    for key in sorted(k for k in t[0] if k.startswith("E_b_")):
        size = key[len("E_b_"):-len("_over_sigma0")]
        ax.plot(eps, [r[key] for r in t], "s-", ms=3, label="(b) perturbation %s" % size)
    ax.plot(eps, [r["E_curve_over_sigma0"] for r in t], "^-", label="slope of the curve")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel(r"tensile strain $|\varepsilon|$")
    ax.set_ylabel(r"uniaxial modulus $1/S_{11}$ / $\sigma_0$")
    ta = sum(r["seconds_a"] for r in t) / len(t)
    tb = sum(r["seconds_b"] for r in t) / len(t)
    ax.set_title("tangent along uniaxial tension\n(a) %.1e s, (b, 1e-05) %.2f s per tangent" % (ta, tb),
                 fontsize=9)
    s = ax.twinx()
    s.plot(eps, [abs(r["stress_over_sigma0"]) for r in t], "k:", lw=1)
    s.set_ylabel(r"$|\sigma|/\sigma_0$ (dotted)")
    ax.legend(fontsize=6, loc="center right")


def increments_panel(ax, out):
    by_size = defaultdict(list)
    for r in rows(out, "increments.csv"):
        by_size[r["increment"]].append(r)
    for de, rs in sorted(by_size.items()):
        rs = [r for r in rs if r["relative_error"] > 0]
        if rs:
            ax.loglog([r["steps_per_increment"] / de for r in rs],
                      [r["relative_error"] for r in rs], "o-",
                      label=r"$\Delta\varepsilon$ = %g, 125 ... 8000 steps each" % de)
    ax.set_xlabel(r"steps per unit strain (steps per increment / $\Delta\varepsilon$)")
    ax.set_ylabel(r"|$\sigma$ - $\sigma_{ref}$| / $|\sigma_{ref}|$ at $\varepsilon$ = 0.004")
    ax.set_title("increment size and steps per increment: only the rate counts\n"
                 "(uniaxial compression to 0.004; reference 2.5e-4 x 8000 steps)", fontsize=9)
    ax.legend(fontsize=7)


def size_panel(ax, out):
    by_n = defaultdict(list)
    for r in rows(out, "size.csv"):
        by_n[int(r["particles"])].append(r)
    ns = sorted(by_n)
    for n in ns:
        c1 = [r["C1_over_sigma0"] for r in by_n[n]]
        ax.plot([n] * len(c1), c1, "o", color="C0", alpha=0.6)
    means = [sum(r["C1_over_sigma0"] for r in by_n[n]) / len(by_n[n]) for n in ns]
    ax.plot(ns, means, "-", color="C0", label="C1 (mean, seeds as dots)")
    ax.set_xscale("log")
    ax.set_xlabel("particles")
    ax.set_ylabel(r"$C_1/\sigma_0$")
    cost = ax.twinx()
    cost.plot(ns, [sum(r["preparation_seconds"] + r["path_seconds"] for r in by_n[n]) / len(by_n[n])
                   for n in ns], "s--", color="C3")
    cost.set_ylabel("preparation + path [s] (dashed)", color="C3")
    ax.set_title("RVE size: scatter and cost", fontsize=9)
    ax.legend(fontsize=7)


def main():
    out = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(out, "rve_accuracy.png")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    tangent_panel(axes[0], out)
    increments_panel(axes[1], out)
    size_panel(axes[2], out)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print("wrote", png)


if __name__ == "__main__":
    main()
