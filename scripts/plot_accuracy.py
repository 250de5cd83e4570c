#!/usr/bin/python3
"""Accuracy against cost of the study (examples/paper/accuracy.sh):

    /usr/bin/python3 scripts/plot_accuracy.py OUTDIR

For each run: compressive peak sigma/sigma0, its strain, and the curve's RMS deviation from the
reference run of its series (the finest time step, the slowest loading; for the particle count
the spread over seeds), over 0 <= eps <= 0.05 in units of the reference peak; wall and CPU time.
Writes OUTDIR/accuracy.csv, accuracy.md (the tables) and accuracy.png."""
import csv
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(run):
    eps, sig = [], []
    with open(os.path.join(run, "curve.csv")) as f:
        for r in csv.DictReader(f):
            if r["stage"] == "uniaxial":
                eps.append(float(r["strain"]))
                sig.append(float(r["axial_stress_over_sigma0"]))
    with open(os.path.join(run, "stages.csv")) as f:
        st = {r["stage"]: r for r in csv.DictReader(f)}
    wall = cpu = math.nan
    tpath = os.path.join(run, "time.txt")
    if os.path.exists(tpath):
        parts = open(tpath).read().split()
        wall, cpu = float(parts[-2]), float(parts[-1])
    steps = sum(int(r["steps"]) for r in st.values())
    return {"eps": eps, "sig": sig, "stages": st, "wall": wall, "cpu": cpu, "steps": steps}


def at(c, e):
    E, S = c["eps"], c["sig"]
    for k in range(1, len(E)):
        if E[k] >= e:
            f = (e - E[k - 1]) / (E[k] - E[k - 1]) if E[k] > E[k - 1] else 1.0
            return S[k - 1] + f * (S[k] - S[k - 1])
    return S[-1]


def deviation(c, ref):
    grid = [0.05 * k / 200 for k in range(201)]
    peak = max(ref["sig"])
    return math.sqrt(sum((at(c, e) - at(ref, e)) ** 2 for e in grid) / len(grid)) / peak


def main():
    out = sys.argv[1]
    runs = {d: load(os.path.join(out, d)) for d in sorted(os.listdir(out))
            if os.path.exists(os.path.join(out, d, "stages.csv")) and "uniaxial" in open(os.path.join(out, d, "stages.csv")).read()}
    series = {
        "dt": sorted((k for k in runs if k.startswith("dt_")), key=lambda k: int(k[3:])),
        "dtload": sorted((k for k in runs if k.startswith("dtload_")), key=lambda k: int(k[7:])),
        "period": sorted((k for k in runs if k.startswith("period_")), key=lambda k: float(k[7:])),
        "n": sorted((k for k in runs if k.startswith("n_")), key=lambda k: (int(k.split("_")[1]), k)),
    }
    rows = []
    for name, keys in series.items():
        if not keys:
            continue
        ref = runs[keys[-1]] if name != "n" else None
        for k in keys:
            c = runs[k]
            u = c["stages"]["uniaxial"]
            if "relax" not in c["stages"]:  # loading only: the preparation of its sample
                c["stages"]["relax"] = {"solid_fraction": "nan", "coordination": "nan"}
            dev = deviation(c, ref) if ref else math.nan
            rows.append([name, k, float(u["peak_stress_over_sigma0"]), float(u["peak_strain"]), at(c, 0.02),
                         float(c["stages"]["relax"]["solid_fraction"]), float(c["stages"]["relax"]["coordination"]),
                         dev, c["steps"], c["wall"], c["cpu"]])
    with open(os.path.join(out, "accuracy.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["series", "run", "peak_over_sigma0", "peak_strain", "stress_at_0.02_over_sigma0", "nu_relaxed", "C_relaxed",
                    "rms_deviation_over_ref_peak", "steps", "wall_s", "cpu_s"])
        w.writerows(rows)
    with open(os.path.join(out, "accuracy.md"), "w") as f:
        f.write("| series | run | peak σ/σ0 | peak ε | σ/σ0 at ε = 0.02 | ν relaxed | C relaxed | RMS dev. / ref. peak | steps | wall s | CPU s |\n")
        f.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            f.write("| %s | %s | %.3e | %.4f | %.3e | %.3f | %.2f | %s | %d | %.0f | %.0f |\n" % (
                r[0], r[1], r[2], r[3], r[4], r[5], r[6], "ref." if r[1] in (series["dt"][-1:] + series["dtload"][-1:] + series["period"][-1:]) else
                ("%.3f" % r[7] if not math.isnan(r[7]) else "-"), r[8], r[9], r[10]))
        # seeds: mean and spread of the peak per count
        # radius spread (512 spheres, seeds 1-3; std 0.1 is the n_512 series)
        spreads = {"0.1": [k for k in series["n"] if k.startswith("n_512_")]}
        for k in sorted(runs):
            if k.startswith("spread_"):
                spreads.setdefault(k.split("_")[1], []).append(k)
        if len(spreads) > 1:
            f.write("\n| radius std / mean (N = 512) | seeds | peak σ/σ0 mean | std/mean | σ(0.02)/σ0 mean | std/mean | relaxed ν mean | relaxed C mean |\n|---|---|---|---|---|---|---|---|\n")
            for sd in sorted(spreads, key=float):
                ks = spreads[sd]
                p = [float(runs[k]["stages"]["uniaxial"]["peak_stress_over_sigma0"]) for k in ks]
                q = [at(runs[k], 0.02) for k in ks]
                nu = [float(runs[k]["stages"]["relax"]["solid_fraction"]) for k in ks]
                cc = [float(runs[k]["stages"]["relax"]["coordination"]) for k in ks]
                f.write("| %s | %d | %.3e | %.2f | %.3e | %.2f | %.3f | %.2f |\n" % (
                    sd, len(ks), statistics.mean(p), statistics.stdev(p) / statistics.mean(p) if len(p) > 1 else math.nan,
                    statistics.mean(q), statistics.stdev(q) / statistics.mean(q) if len(q) > 1 else math.nan,
                    statistics.mean(nu), statistics.mean(cc)))
        f.write("\n| N | seeds | peak σ/σ0 mean | std | std/mean | σ(0.02)/σ0 mean | std/mean | CPU s per run |\n|---|---|---|---|---|---|---|---|\n")
        counts = sorted({int(k.split("_")[1]) for k in series["n"]})
        for n in counts:
            ks = [k for k in series["n"] if int(k.split("_")[1]) == n]
            p = [float(runs[k]["stages"]["uniaxial"]["peak_stress_over_sigma0"]) for k in ks]
            q = [at(runs[k], 0.02) for k in ks]
            sd = statistics.stdev(p) if len(p) > 1 else math.nan
            sq = statistics.stdev(q) if len(q) > 1 else math.nan
            f.write("| %d | %d | %.3e | %.1e | %.2f | %.3e | %.2f | %.0f |\n" % (n, len(p), statistics.mean(p), sd,
                    sd / statistics.mean(p), statistics.mean(q), sq / statistics.mean(q), statistics.mean(runs[k]["cpu"] for k in ks)))
    fig, axes = plt.subplots(1, 4, figsize=(18, 4))
    for ax, (name, keys) in zip(axes, series.items()):
        for k in keys:
            ax.plot(runs[k]["eps"], runs[k]["sig"], lw=1, label=k)
        ax.set_xlabel(r"axial strain $\varepsilon$")
        ax.set_ylabel(r"$\sigma/\sigma_0$")
        ax.set_title({"dt": "(a) time step (preparation + loading)", "dtload": "(a') time step (loading of one sample)", "period": "(b) loading period", "n": "(c) particle count, seeds"}[name], fontsize=10)
        ax.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "accuracy.png"), dpi=130)


if __name__ == "__main__":
    main()
