#!/usr/bin/python3
"""Stress-strain plots of an `fe2dem curves` run, in the paper's style: sigma/sigma0 against the
control strain, compression positive and tension negative for the normal kinds (uniaxial stress
and strain, isotropic); simple shear as it is. One line per RVE size (the mean over its seeds),
a band of mean +- one standard deviation and dotted min/max lines when there are several seeds,
healing strains marked.

    /usr/bin/python3 scripts/plot_curves.py OUTDIR

reads OUTDIR/curves.h5 (what the paths are) and OUTDIR/curves_<path>.csv, and writes
OUTDIR/curves_<path>.png for every path and OUTDIR/curves_all.png (all paths, largest size)."""
import csv
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def paths(out):
    with h5py.File(os.path.join(out, "curves.h5"), "r") as f:
        names = [n.strip() for n in text(f.attrs["paths"]).split(",") if n.strip()]
        info = {}
        for n in names:
            a = f[n].attrs
            healing = [float(h) for h in text(a["healing_strains"]).split(",") if h.strip()]
            info[n] = {"kind": text(a["kind"]), "control": text(a["control"]), "healing": healing}
    return names, info


def columns(out, name):
    """{particles: {column: [values by row]}} of curves_<name>.csv."""
    sizes = {}
    with open(os.path.join(out, "curves_%s.csv" % name)) as f:
        for row in csv.DictReader(f):
            cols = sizes.setdefault(int(row["particles"]), {})
            for key, value in row.items():
                cols.setdefault(key, []).append(float(value))
    return sizes


def axis_labels(info):
    """(sign, x label, y label): the normal kinds are drawn compression positive."""
    control = info["control"]
    if info["kind"] == "simple shear":
        return 1.0, r"$\gamma_{%s}$" % control.split("_")[1], r"$\tau / \sigma_0$"
    if control == "eps_v/3":
        label = r"\varepsilon_v/3"
    else:
        label = r"\varepsilon_{%s}" % control.split("_")[1]
    return -1.0, r"$-%s$ (compression > 0)" % label, r"$-\sigma / \sigma_0$ (compression > 0)"


def plot_path(ax, name, info, sizes, only_largest=False):
    sign, xlabel, ylabel = axis_labels(info)
    chosen = sorted(sizes)[-1:] if only_largest else sorted(sizes)
    for n in chosen:
        c = sizes[n]
        x = [sign * v for v in c["control_strain"]]
        y = [sign * v for v in c["control_stress_over_sigma0"]]
        label = name if only_largest else "N = %d (%d samples)" % (n, int(max(c["samples"])))
        (line,) = ax.plot(x, y, lw=1.2, label=label)
        if "control_stress_over_sigma0_std" in c and max(c["samples"]) > 1:
            s = c["control_stress_over_sigma0_std"]
            lo = [sign * (m - d) for m, d in zip(c["control_stress_over_sigma0"], s)]
            hi = [sign * (m + d) for m, d in zip(c["control_stress_over_sigma0"], s)]
            ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.25, lw=0)
            for key in ("control_stress_over_sigma0_min", "control_stress_over_sigma0_max"):
                ax.plot(x, [sign * v for v in c[key]], ":", color=line.get_color(), lw=0.7)
    if not only_largest:
        for h in info["healing"]:
            ax.axvline(sign * h, color="0.4", ls="--", lw=0.7)
        ax.set_title("%s: %s" % (name, info["kind"]), fontsize=10)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.axhline(0, color="0.7", lw=0.5)
    ax.axvline(0, color="0.7", lw=0.5)
    ax.legend(fontsize=7)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    if not os.path.exists(os.path.join(out, "curves.h5")):
        sys.exit("plot_curves.py: %s has no curves.h5 (run `fe2dem curves PATHS.prm --output %s`)"
                 % (out, out))
    names, info = paths(out)
    data = {n: columns(out, n) for n in names if os.path.exists(os.path.join(out, "curves_%s.csv" % n))}
    for n, sizes in data.items():
        fig, ax = plt.subplots(figsize=(5, 3.8))
        plot_path(ax, n, info[n], sizes)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "curves_%s.png" % n), dpi=130)
        plt.close(fig)
    normal = [n for n in data if info[n]["kind"] != "simple shear"]
    if normal:
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for n in normal:
            plot_path(ax, n, info[n], data[n], only_largest=True)
        ax.set_xlabel(r"$-\varepsilon$ of each path's control (compression > 0)")
        ax.set_title("all paths (largest RVE)", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "curves_all.png"), dpi=130)
        plt.close(fig)
    print("plot_curves.py: wrote %d plots to %s" % (len(data) + bool(normal), out))


if __name__ == "__main__":
    main()
