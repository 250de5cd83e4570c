#!/usr/bin/python3
"""Adaptive FE2 accuracy against cost (bench/fe2_adaptivity.sh):

    /usr/bin/python3 scripts/plot_adaptivity.py OUT/adaptivity.csv [--curves OUT] --output PNG

Left: the force error against full FE2 (relative to its peak) against wall time, one point per
tolerance; right: the share of point-steps answered by DEM against wall time; full FE2 is the
point at 100 % DEM. With --curves OUT, a third panel shows the force-displacement curves (of the
cyclic load if the table has it; against the notch opening for the runs past the peak) of full
FE2 and of the largest tolerance (or of --curve-tolerance)."""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("table")
    parser.add_argument("--curves", help="the benchmark's output folder (OUT)")
    parser.add_argument("--curve-tolerance", help="the tolerance whose curve the third panel shows")
    parser.add_argument("--output", required=True)
    args = parser.parse_args()
    rows = list(csv.DictReader(open(args.table)))
    loads = sorted({r["load"] for r in rows})
    panels = 3 if args.curves else 2
    fig, ax = plt.subplots(1, panels, figsize=(4.6 * panels, 3.8))
    for load, marker in zip(loads, "os^"):
        mine = sorted((r for r in rows if r["load"] == load), key=lambda r: float(r["wall_s"]))
        adaptive = [r for r in mine if r["tolerance"] != "full"]
        full = [r for r in mine if r["tolerance"] == "full"]
        wall = [float(r["wall_s"]) for r in adaptive]
        line = ax[0].plot(wall, [100 * float(r["force_error"]) for r in adaptive],
                          marker=marker, label=load)[0]
        for r, w in zip(adaptive, wall):
            if float(r["force_error"]) == 0:
                continue  # every point in DEM: the full run's answer
            label = r["tolerance"]
            if full and float(r.get("reached") or "inf") < float(full[0].get("reached") or "inf"):
                label += f" (stopped at t = {float(r['reached']):g})"
            ax[0].annotate(label, (w, 100 * float(r["force_error"])), fontsize=7,
                           xytext=(3, 3), textcoords="offset points")
        ax[1].plot([float(r["wall_s"]) for r in mine], [100 * float(r["dem_share"]) for r in mine],
                   marker=marker, color=line.get_color(), label=load)
        for r in full:
            ax[1].annotate("full", (float(r["wall_s"]), 100.0), fontsize=7, xytext=(3, -10),
                           textcoords="offset points")
    ax[0].set_xlabel("wall time [s]")
    ax[0].set_ylabel("largest force error [% of the full run's peak]")
    ax[0].set_title("error against cost (labels: tolerance)", fontsize=9)
    ax[1].set_xlabel("wall time [s]")
    ax[1].set_ylabel("point-steps answered by DEM [%]")
    ax[1].set_title("DEM share against cost", fontsize=9)
    for a in ax[:2]:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    if args.curves:
        load = "cyclic" if "cyclic" in loads else loads[0]
        tolerances = [r["tolerance"] for r in rows if r["load"] == load and r["tolerance"] != "full"]
        shown = args.curve_tolerance or max(tolerances, key=float)
        for name, style in ((f"{load}_full", "-"), (f"{load}_{shown}", "--")):
            curve = list(csv.DictReader(open(os.path.join(args.curves, name, "curve.csv"))))
            column = "opening" if "opening" in curve[0] else "u1_x"
            ax[2].plot([float(r[column]) for r in curve], [float(r["F1_x"]) for r in curve], style,
                       label=name.replace(f"{load}_", "tolerance ").replace(
                           "tolerance full", "full FE2"))
        ax[2].set_xlabel("notch opening [m]" if column == "opening"
                         else "displacement of the pulled face [m]")
        ax[2].set_ylabel("force [N/m]")
        ax[2].set_title(f"{load} load", fontsize=9)
        ax[2].grid(alpha=0.3)
        ax[2].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=130)


if __name__ == "__main__":
    main()
