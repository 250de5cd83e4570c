#!/usr/bin/python3
"""The table and the figure of the component study (examples/component/study.sh).

usage: /usr/bin/python3 scripts/component_study.py OUT [--levels continuum adaptive full]
           [--heal-time T] [--force [-]COLUMN] [--title TEXT] [--output FILE.png]
           [--table FILE.md] [--json FILE.json]
OUT/<level>/<strategy>/ holds each run's curve.csv, run.log and wall_seconds. Forces are those
above the run's initial (step 0) force: the FE^2 bar starts at the samples' confinement, the
continuum one (fitted above it) stress-free. --force names the curve.csv column of the
load (default F1_x, the bar's grip; --force=-F9_y for the beam's load patch pushed down: a
leading minus flips the sign), plotted against the displacement of the same boundary. The peak
is the largest force of the run without healing; the healed peak the largest force after the
healing time T of each run; recovered = healed peak / peak of the same level; where that
largest force is the run's last (the healed branch still rising when the run ends) it is no
peak but a lower bound, marked ">=". A run not (yet) made is listed as such.
"""
import argparse
import json
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

STRATEGIES = ("none", "all", "damaged", "region")
LABELS = {"none": "no healing", "all": "every point at t_h", "damaged": "each point at damage 0.02",
          "region": "the notch band at t_h"}
LEVEL_LABELS = {"continuum": "FE, calibrated continuum law",
                "strengthened": "FE, calibrated law, strengthened skeleton",
                "adaptive": "adaptive FE²", "full": "full FE²"}


def run(out, level, strategy, force_column):
    folder = os.path.join(out, level, strategy)
    if not os.path.exists(os.path.join(folder, "wall_seconds")):
        return None
    data = np.genfromtxt(os.path.join(folder, "curve.csv"), delimiter=",", names=True)
    with open(os.path.join(folder, "wall_seconds")) as f:
        wall = float(f.read())
    with open(os.path.join(folder, "run.log")) as f:
        log = f.read()
    # every step's own DEM work (a run resumed from its checkpoint logs each piece's; logs of
    # runs that report no steps: the total at their end)
    per_step = re.findall(r"([0-9.e+]+) particle-steps \(this step", log)
    total = re.search(r"([0-9.e+]+) particle-steps in", log)
    particle_steps = (sum(float(x) for x in per_step) if per_step
                      else float(total.group(1)) if total else 0.0)
    sign = -1.0 if force_column.startswith("-") else 1.0
    column = force_column.lstrip("-")
    force = sign * data[column]
    return {"time": data["time"], "u": sign * data["u" + column[1:]], "force": force - force[0],
            "wall": wall, "particle_steps": particle_steps,
            "stopped": "stopped at" in log}


def healed_peak(force, after):
    """The largest force where `after` holds, and whether it is the last of them (the branch still
    rising when the run ends: a lower bound, not a peak)."""
    if not np.any(after):
        return float("nan"), False
    f = force[after]
    k = int(np.argmax(f))
    return float(f[k]), k == len(f) - 1


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("out")
    parser.add_argument("--levels", nargs="+", default=["continuum", "adaptive", "full"])
    parser.add_argument("--heal-time", type=float, default=0.32)
    parser.add_argument("--force", default="F1_x")
    parser.add_argument("--title", default="notched bar in tension")
    parser.add_argument("--output", default="component.png")
    parser.add_argument("--table", default="table.md")
    parser.add_argument("--json")
    args = parser.parse_args()

    rows, numbers = [], {}
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.2), sharex=True, sharey=True)
    for level in args.levels:
        runs = {s: run(args.out, level, s, args.force) for s in STRATEGIES}
        peak = float(np.max(runs["none"]["force"])) if runs["none"] else float("nan")
        for s, r in runs.items():
            if r is None:
                rows.append(f"| {LEVEL_LABELS[level]} | {LABELS[s]} | not run | | | | | |")
                continue
            after = r["time"] > args.heal_time * (1 + 1e-9)
            healed, rising = healed_peak(r["force"], after)
            bound = ">= " if rising else ""
            numbers[f"{level}/{s}"] = {"peak": peak, "healed_peak": healed,
                                       "recovered": healed / peak, "time": float(r["time"][-1]),
                                       "healed_still_rising": rising,
                                       "wall_seconds": r["wall"],
                                       "particle_steps": r["particle_steps"]}
            rows.append(f"| {LEVEL_LABELS[level]} | {LABELS[s]} | {peak:.3g} | {bound}{healed:.3g} | "
                        f"{bound}{healed / peak:.2f} | {r['time'][-1]:.2f}{' (stopped)' if r['stopped'] else ''} | "
                        f"{r['wall']:.0f} | {r['particle_steps']:.2g} |")
            ax = axes.flat[STRATEGIES.index(s)]
            # one colour per level in every panel, also where a level's run is missing
            ax.plot(r["u"], r["force"], marker=".", markersize=3, label=LEVEL_LABELS[level],
                    color=f"C{args.levels.index(level)}")
    for ax, s in zip(axes.flat, STRATEGIES):
        ax.set_title(LABELS[s], fontsize=10)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("load displacement u [m]")
    for ax in axes[:, 0]:
        ax.set_ylabel("force above the initial [N/m]")
    axes.flat[0].legend(fontsize=8)
    fig.suptitle(f"{args.title}, healing under load at t_h = {args.heal_time} (opening control)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=150)

    header = ("| level | healing | peak [N/m] | healed peak [N/m] | recovered | reached t | "
              "wall [s] | DEM particle-steps |\n|---|---|---|---|---|---|---|---|")
    table = header + "\n" + "\n".join(rows) + "\n"
    with open(args.table, "w") as f:
        f.write(table)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(numbers, f, indent=1, sort_keys=True)
    print(table)
    print(f"wrote {args.output} and {args.table}")


if __name__ == "__main__":
    main()
