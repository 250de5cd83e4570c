#!/usr/bin/python3
"""The direct DEM check of the component study: the notched bar made of particles
(examples/component/dem/run.sh) against the study's FE runs of the same bar
(examples/component/study.sh), in nominal stress against nominal strain.

usage: /usr/bin/python3 scripts/component_dem_check.py DEM_OUT STUDY_OUT [--levels full ...]
           [--more-dem DEM_OUT ...]
           [--heal-time T] [--length L] [--width W] [--output FILE.png] [--table FILE.md]
           [--json FILE.json] [--fields START.h5 END.h5 [END.h5 ...] --fields-output FILE.png]
DEM_OUT/<strategy>/ holds the particle bar's curve.csv and wall_seconds (none; all and region
continue the state none saved at the healing strain); STUDY_OUT/<level>/<strategy>/ the FE runs.
Nominal strain: the grip displacement over the bar's length (DEM: between the end walls);
nominal stress: the grip force per unit thickness over the width (DEM: the end walls' mean
stress), above its initial value (the confinement p_r). Peak: the largest stress without
healing; healed peak: the largest after the healing, marked ">=" where it is the run's last
value (the branch still rising: a lower bound); recovered = healed peak / peak.
--fields: the particles in the x-y plane coloured by the share of the contacts touching in
START (a state saved early in the loading) that are open in each END state: where it cracked.
"""
import argparse
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from component_study import LEVEL_LABELS, healed_peak, run as study_run  # noqa: E402

STRATEGIES = ("none", "all", "region")
COLOURS = {"dem0": "C0", "dem1": "C9", "dem2": "C8", "continuum": "C1", "adaptive": "C4",
           "full": "C2"}
LABELS = {"none": "no healing", "all": "every contact / point healed",
          "region": "the notch band healed"}


def dem_run(out, strategy, none=None):
    folder = os.path.join(out, strategy)
    if not os.path.exists(os.path.join(folder, "wall_seconds")):
        return None
    d = np.genfromtxt(os.path.join(folder, "curve.csv"), delimiter=",", names=True)
    strain, stress, step = -d["strain"], -d["axial_wall_stress"], d["step"]
    with open(os.path.join(folder, "wall_seconds")) as f:
        wall = float(f.read())
    with open(folder + ".log") as f:
        particles = int(re.search(r"(\d+) particles, dt", f.read()).group(1))
    r = {"strain": strain, "stress": stress, "wall": wall,
         "particle_steps": particles * float(step[-1] - step[0]), "particles": particles}
    if none is not None:  # a healed branch: the unhealed run up to where it was saved
        before = none["strain"] < strain[0]
        r["strain"] = np.concatenate([none["strain"][before], strain])
        r["stress"] = np.concatenate([none["stress"][before], stress])
        r["healed_from"] = float(strain[0])
    r["stress0"] = float(r["stress"][0])
    r["stress"] = r["stress"] - r["stress0"]
    return r


def touching_pairs(h5):
    n = h5["neighbours"]
    touching = n["pair_history/touching"][:] != 0
    return (n["pair_i"][:][touching].astype(np.int64), n["pair_j"][:][touching].astype(np.int64))


def plot_fields(start, ends, output):
    import h5py
    with h5py.File(start) as f:
        x = f["particles/position"][:]
        notch = f["particles/material"][:] != 0
        i0, j0 = touching_pairs(f)
    before = set(zip(i0.tolist(), j0.tolist()))
    count = np.bincount(np.concatenate([i0, j0]), minlength=len(x)).astype(float)
    fig, axes = plt.subplots(len(ends), 1, figsize=(9, 3.4 * len(ends)), squeeze=False)
    for ax, end in zip(axes[:, 0], ends):
        with h5py.File(end) as f:
            i1, j1 = touching_pairs(f)
            strain = os.path.basename(os.path.dirname(os.path.abspath(end)))
        lost = before - set(zip(i1.tolist(), j1.tolist()))
        li = np.array([p[0] for p in lost] + [p[1] for p in lost], dtype=int)
        share = np.bincount(li, minlength=len(x)) / np.maximum(count, 1)
        sc = ax.scatter(x[~notch, 0] * 1e6, x[~notch, 1] * 1e6, c=share[~notch], s=4,
                        cmap="magma_r", vmin=0, vmax=0.5)
        ax.scatter(x[notch, 0] * 1e6, x[notch, 1] * 1e6, c="0.75", s=4)
        ax.set_aspect("equal")
        ax.set_title(f"{strain}: share of each particle's contacts opened (grey: the notches)",
                     fontsize=9)
        ax.set_ylabel("y [µm]")
        fig.colorbar(sc, ax=ax, fraction=0.02)
    axes[-1, 0].set_xlabel("x [µm]")
    fig.tight_layout()
    fig.savefig(output, dpi=110)
    print(f"wrote {output}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("dem_out")
    parser.add_argument("study_out")
    parser.add_argument("--levels", nargs="+", default=["continuum", "full"])
    parser.add_argument("--heal-time", type=float, default=0.32)
    parser.add_argument("--length", type=float, default=1.1)
    parser.add_argument("--width", type=float, default=0.4)
    parser.add_argument("--output", default="component_dem.png")
    parser.add_argument("--table", default="component_dem.md")
    parser.add_argument("--json")
    parser.add_argument("--more-dem", nargs="+", default=[], metavar="DEM_OUT",
                        help="further DEM outputs (healed at other strains)")
    parser.add_argument("--fields", nargs="+", metavar="STATE.h5")
    parser.add_argument("--fields-output", default="component_dem_fields.png")
    args = parser.parse_args()
    if args.fields:
        if len(args.fields) < 2:
            parser.error("--fields needs a START state and at least one END state")
        plot_fields(args.fields[0], args.fields[1:], args.fields_output)

    curves = {}  # (level, strategy) -> strain, stress, healing point, cost
    dem_levels, labels = [], dict(LEVEL_LABELS)
    for k, out in enumerate([args.dem_out] + args.more_dem):
        none = dem_run(out, "none")
        if none is None:
            continue
        level = f"dem{k}"
        dem_levels.append(level)
        labels[level] = f"DEM bar ({none['particles']} spheres)"
        for s in STRATEGIES:
            r = none if s == "none" else dem_run(out, s, none)
            if r is None or (k > 0 and s == "none"):  # one unhealed curve (the runs' are equal)
                continue
            heal = r.get("healed_from")
            curves[(level, s)] = {"strain": r["strain"], "stress": r["stress"], "heal": heal,
                                  "wall": r["wall"], "particle_steps": r["particle_steps"],
                                  "peak": float(np.max(none["stress"])),
                                  "peak_strain": float(none["strain"][np.argmax(none["stress"])])}
            if heal is not None and "healed" not in labels[level]:
                labels[level] += f", healed at {heal:.3g}"
    for level in args.levels:
        for s in STRATEGIES:
            r = study_run(args.study_out, level, s)
            if r is None:
                continue
            strain, stress = r["u"] / args.length, r["force"] / args.width
            heal = None
            if s != "none":
                heal = float(np.interp(args.heal_time, r["time"], strain))
            curves[(level, s)] = {"strain": strain, "stress": stress, "heal": heal,
                                  "time": r["time"], "wall": r["wall"],
                                  "particle_steps": r["particle_steps"]}

    rows, numbers = [], {}
    for level in dem_levels + args.levels:
        base = curves.get((level, "none"))
        peak = float(np.max(base["stress"])) if base else float("nan")
        peak_strain = float(base["strain"][np.argmax(base["stress"])]) if base else float("nan")
        for s in STRATEGIES:
            c = curves.get((level, s))
            if c is not None and "peak" in c:
                peak, peak_strain = c["peak"], c["peak_strain"]
            if c is None and level in dem_levels[1:]:
                continue
            if c is None:
                rows.append(f"| {labels[level]} | {LABELS[s]} | not run | | | | | |")
                continue
            healed, rising = float("nan"), False
            if c["heal"] is not None:
                after = (c["time"] > args.heal_time * (1 + 1e-9)) if "time" in c else \
                    (c["strain"] > c["heal"])
                healed, rising = healed_peak(c["stress"], after)
            numbers[f"{level}/{s}"] = {"peak": peak, "peak_strain": peak_strain,
                                       "healed_peak": healed, "recovered": healed / peak,
                                       "healed_still_rising": rising,
                                       "healed_at_strain": c["heal"],
                                       "wall_seconds": c["wall"],
                                       "particle_steps": c["particle_steps"]}
            rows.append(f"| {labels[level]} | {LABELS[s]} | {peak:.3g} | {peak_strain:.2e} | "
                        + (f"{'>= ' * rising}{healed:.3g}, healed at {c['heal']:.2e} | "
                           f"{'>= ' * rising}{healed / peak:.2f} |"
                           if c["heal"] is not None else " | |")
                        + f" {c['wall']:.0f} | {c['particle_steps']:.2g} |")

    fig, axes = plt.subplots(1, len(STRATEGIES), figsize=(13, 4.2), sharey=True)
    for ax, s in zip(axes, STRATEGIES):
        for level in dem_levels + args.levels:
            c = curves.get((level, s))
            if c is None:
                continue
            line, = ax.plot(c["strain"] * 1e3, c["stress"] / 1e6, marker=None if level in dem_levels else ".",
                            markersize=3, label=labels[level], color=COLOURS.get(level))
            if c["heal"] is not None:
                ax.axvline(c["heal"] * 1e3, color=line.get_color(), ls=":", lw=1)
        ax.set_title(LABELS[s], fontsize=10)
        ax.set_xlabel("nominal strain u / L [10⁻³]")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("nominal stress F / W above the confinement [MPa]")
    axes[1].legend(fontsize=8)
    fig.suptitle("the notched bar: made of particles against FE (dotted: where each healed)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    header = ("| level | healing | peak [Pa] | strain at peak | healed peak [Pa] | "
              "recovered | wall [s] | DEM particle-steps |\n|---|---|---|---|---|---|---|---|\n")
    with open(args.table, "w") as f:
        f.write(header + "\n".join(rows) + "\n")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(numbers, f, indent=1, sort_keys=True)
    print(header + "\n".join(rows))
    print(f"wrote {args.output} and {args.table}")


if __name__ == "__main__":
    main()
