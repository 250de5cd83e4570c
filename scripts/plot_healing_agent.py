#!/usr/bin/python3
"""The healing-agent study of examples/paper/healing_agent.sh: tensile stress against strain
(tension negative, in sigma0) without healing, with healing of the damaged contacts that touch
an agent particle (agent shares f), and of every damaged contact, and a table of the peaks:

    /usr/bin/python3 scripts/plot_healing_agent.py OUTDIR

writes OUTDIR/healing_agent.png and OUTDIR/healing_agent.csv (run, agent share, healed pairs,
peak stress over sigma0, its strain, the strength recovered: (peak - unhealed peak) /
(fully healed peak - unhealed peak))."""
import csv
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_run(folder):
    eps, sig = [], []
    with open(os.path.join(folder, "curve.csv")) as f:
        for r in csv.DictReader(f):
            if r["stage"] == "uniaxial":
                eps.append(-float(r["strain"]))
                sig.append(-float(r["axial_stress_over_sigma0"]))
    with open(os.path.join(folder, "stages.csv")) as f:
        stage = list(csv.DictReader(f))[-1]
    healed = 0
    log = folder + ".log"
    if os.path.exists(log):
        m = re.search(r"for (\d+) of (\d+) listed pairs", open(log).read())
        healed = int(m.group(1)) if m else 0
    return eps, sig, -float(stage["peak_stress_over_sigma0"]), -float(stage["peak_strain"]), healed


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    runs = [("none", "no healing", None)]
    for folder in sorted(glob.glob(os.path.join(out, "agent_*"))):
        if os.path.isdir(folder):
            f = os.path.basename(folder)[len("agent_"):]
            runs.append((os.path.basename(folder), f"agent share {float(f):.0%}", float(f)))
    runs.append(("all_damaged", "every damaged contact", 1.0))
    data = {name: read_run(os.path.join(out, name)) for name, _, _ in runs}
    low, high = data["none"][2], data["all_damaged"][2]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    rows = []
    for name, label, share in runs:
        eps, sig, peak, at, healed = data[name]
        ax.plot(eps, sig, label=label, lw=1.6 if share in (None, 1.0) else 1.2)
        recovered = (peak - low) / (high - low) if high != low else float("nan")
        rows.append([name, "" if share is None else share, healed, peak, at, recovered])
    ax.axvline(0.005, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("tensile strain")
    ax.set_ylabel(r"tensile stress / $\sigma_0$")
    ax.set_title("healing only the damaged contacts that touch a healing agent\n"
                 r"(kc = k2/5 $\rightarrow$ k2 at 0.5 % strain)")
    ax.legend(frameon=False)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "healing_agent.png"), dpi=130)
    with open(os.path.join(out, "healing_agent.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["run", "agent_share", "healed_pairs", "peak_stress_over_sigma0", "peak_strain",
                    "recovered"])
        w.writerows(rows)
    for r in rows:
        print(",".join(str(x) for x in r))


if __name__ == "__main__":
    main()
