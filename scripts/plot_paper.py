#!/usr/bin/python3
"""Figures of the self-healing study in the paper's style (sigma/sigma0 against eps, compression
positive, tension negative) from the runs of examples/paper/run.sh:

    /usr/bin/python3 scripts/plot_paper.py OUTDIR

writes OUTDIR/fig2.png (compression and tension for several kc), fig3.png (healing in
compression), fig4.png (healing in tension), fig_beyond.png (healing strategies), fig_localisation.png
(where contacts were lost in tension, and the touching contacts across each plane normal to
the axis before and after) and summary.csv (peak, peak strain, C1 of every run)."""
import csv
import math
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def curve(out, name):
    path = os.path.join(out, name, "curve.csv")
    if not os.path.exists(path):
        return None
    eps, sig = [], []
    with open(path) as f:
        for r in csv.DictReader(f):
            if r["stage"] == "uniaxial":
                eps.append(float(r["strain"]))
                sig.append(float(r["axial_stress_over_sigma0"]))
    return eps, sig


def stages(out, name):
    path = os.path.join(out, name, "stages.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows[-1] if rows else {}


def runs(out, prefix):
    return sorted(d for d in os.listdir(out) if d.startswith(prefix) and os.path.isdir(os.path.join(out, d)))


def style(ax, title):
    ax.set_xlabel(r"axial strain $\varepsilon$")
    ax.set_ylabel(r"$\sigma / \sigma_0$")
    ax.axhline(0, color="0.7", lw=0.5)
    ax.axvline(0, color="0.7", lw=0.5)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7)


def kc_label(name):
    return r"$k_c/\hat k_2$ = " + name.split("_kc")[1].replace("_mur0.2", r", $\mu_r=\mu_o$=0.2")


def fig2(out):
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for name in runs(out, "comp_kc") + runs(out, "tens_kc"):
        c = curve(out, name)
        if c:
            ls = "--" if "mur" in name else "-"
            for ax in (a, b) if name.startswith("tens") else (a,):
                ax.plot(*c, ls, lw=1, label=("C " if name.startswith("comp") else "T ") + kc_label(name))
    style(a, "Fig. 2 (left): uniaxial compression (+) and tension (-)")
    style(b, "Fig. 2 (right): tension, magnified")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig2.png"), dpi=130)


def healing_fig(out, weak, strong, prefix, title, file, extra_strong=()):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for name, lab, col in [(weak, "weak (1/5)", "k")] + [(s, "envelope " + s.split("_kc")[1], "C1") for s in (strong,) + tuple(extra_strong)]:
        c = curve(out, name)
        if c:
            ax.plot(*c, color=col if col != "C1" else None, lw=2, alpha=0.6, label=lab)
    for name in runs(out, prefix):
        c = curve(out, name)
        if c:
            ax.plot(*c, lw=1, label=name.replace(prefix, "healed ").replace("_at", r" at $|\varepsilon|$="))
    style(ax, title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, file), dpi=130)


def beyond(out):
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.5))
    names = ["tens_kc0.2", "tens_kc1", "tens_heal1_at0.0050", "tens_heal1_at0.005"] + runs(out, "beyond_")
    peaks = []
    for name in dict.fromkeys(names):
        c = curve(out, name)
        if not c:
            continue
        a.plot(*c, lw=1, label=name)
        s = stages(out, name)
        healed = s.get("healed_at_strain", "nan")
        peaks.append((name, -min(c[1]), healed))
    style(a, "healing strategies, tension, kc/k2 1/5 -> 1")
    b.barh([p[0] for p in peaks], [p[1] for p in peaks], color="C0")
    for k, p in enumerate(peaks):
        h = float(p[2]) if p[2] not in ("", "nan") else math.nan
        b.text(p[1], k, "" if math.isnan(h) else r" healed at $\varepsilon$=%.4f" % h, va="center", fontsize=7)
    b.set_xlabel(r"tensile peak $|\sigma|/\sigma_0$")
    b.ticklabel_format(axis="x", style="sci", scilimits=(0, 0))
    b.set_title("strength reached by each strategy", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig_beyond.png"), dpi=130)


def crossing_profile(state, planes=24, axis=2):
    """Touching particle pairs whose centre-to-centre segment crosses each of `planes` planes
    normal to `axis`, evenly spaced between that axis' walls (walls x-, x+, y-, y+, z-, z+)."""
    with h5py.File(state) as f:
        x = f["particles/position"][:, axis]
        lo, hi = f["walls/position"][2 * axis : 2 * axis + 2]
        touching = f["neighbours/pair_history/touching"][:].astype(bool)
        i, j = f["neighbours/pair_i"][:][touching], f["neighbours/pair_j"][:][touching]
    a, b = np.minimum(x[i], x[j]), np.maximum(x[i], x[j])
    z = lo + (np.arange(planes) + 0.5) / planes * (hi - lo)
    return (z - lo) / (hi - lo), [int(np.sum((a < p) & (b > p))) for p in z]


def localisation(out):
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.5))
    for name in runs(out, "tens_kc"):
        path = os.path.join(out, name, "lost_contacts.csv")
        if not os.path.exists(path):
            continue
        with open(path) as f:
            rows = list(csv.DictReader(f))
        z = [float(r["axial_position_over_length"]) for r in rows]
        n = [float(r["lost_contacts"]) for r in rows]
        total = sum(n) or 1
        ax.plot([v / total for v in n], z, "o-", label=kc_label(name))
    ax.set_xlabel("share of the contacts lost in tension")
    ax.set_ylabel("axial position / length\n(0: fixed wall, 1: moving wall)")
    ax.set_title("where the tensile failure localises", fontsize=10)
    ax.legend(fontsize=7)
    for label, state in (("prepared", os.path.join(out, "prepared", "state_after_relax.h5")),
                         (r"after tension, $k_c/\hat k_2$ = 0.2", os.path.join(out, "tens_kc0.2", "state_after_uniaxial.h5"))):
        if os.path.exists(state):
            z, n = crossing_profile(state)
            ax2.plot(n, z, "o-", label=label)
    ax2.set_xlabel("touching contacts across the plane")
    ax2.set_ylabel("plane position / length")
    ax2.set_title("contacts across planes normal to the axis", fontsize=10)
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig_localisation.png"), dpi=130)


def summary(out):
    with open(os.path.join(out, "summary.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["run", "peak_stress_over_sigma0", "peak_strain", "C1_over_sigma0", "healed_at", "steps", "wall_seconds"])
        for name in sorted(os.listdir(out)):
            s = stages(out, name)
            if s:
                w.writerow([name, s["peak_stress_over_sigma0"], s["peak_strain"], s["initial_stiffness_over_sigma0"],
                            s["healed_at_strain"], s["steps"], s["wall_seconds"]])


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    fig2(out)
    healing_fig(out, "comp_kc0.2", "comp_kc1", "comp_heal1_at", "Fig. 3: healing in compression, kc 1/5 -> 1", "fig3.png")
    healing_fig(out, "tens_kc0.2", "tens_kc1", "tens_heal", "Fig. 4: healing in tension, kc 1/5 -> 1 and 20", "fig4.png",
                extra_strong=("tens_kc20",))
    beyond(out)
    localisation(out)
    summary(out)


if __name__ == "__main__":
    main()
