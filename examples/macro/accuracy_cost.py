#!/usr/bin/python3
"""Accuracy-vs-cost measurements of the macro solver (the tables of docs/fem.md).

usage: /usr/bin/python3 examples/macro/accuracy_cost.py [FE2DEM] (from the repository root)
Runs `fe2dem macro` on
  * lame_cylinder.prm: Q1/Q2 and mesh refinement; error of the mean inner-boundary displacement
    against Lame's solution;
  * notched_bar.prm (t <= 1, no healing): load-step size and Newton tolerances; error of the grip
    force at t = 1 against a tight reference run;
and prints one markdown row per run: the knob, the error, the wall time, the command.
"""
import math
import re
import subprocess
import sys
import time

import numpy as np

FE2DEM = sys.argv[1] if len(sys.argv) > 1 else "build/fe2dem"
OUT = "output/macro/accuracy"


def run(prm, name, settings):
    command = [FE2DEM, "macro", prm, "--output", f"{OUT}/{name}"]
    for s in settings:
        command += ["--set", s]
    start = time.perf_counter()
    log = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if log.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed:\n{log.stdout[-2000:]}{log.stderr}")
    data = np.genfromtxt(f"{OUT}/{name}/curve.csv", delimiter=",", names=True)
    shown = " ".join(command[:3]) + "".join(f' --set "{s}"' for s in settings)
    dofs = re.search(r"(\d+) dofs", log.stdout).group(1)
    return data, wall, f"{dofs} dofs", shown


def lame_mean_inner_ux():
    E, nu, p, a, b = 1e9, 0.3, 1e6, 0.5, 1.0
    A = p * a * a / (b * b - a * a)
    u_r = (1 + nu) / E * ((1 - 2 * nu) * A * a + A * b * b / a)
    return u_r * 2 / math.pi  # mean of u_r cos(theta) over the quarter arc


def main():
    print("| knob | size | relative error | wall time [s] | command |\n|---|---|---|---|---|")
    exact = lame_mean_inner_ux()
    for degree in (1, 2):
        for refinements in (2, 3, 4, 5):
            data, wall, size, shown = run("examples/macro/lame_cylinder.prm", f"lame_q{degree}_r{refinements}",
                                    [f"Polynomial degree={degree}", f"Mesh/Global refinements={refinements}"])
            error = abs(data["u0_x"][-1] - exact) / exact
            print(f"| Q{degree}, {refinements} refinements | {size} | {error:.2e} | {wall:.2f} | `{shown}` |")

    base = ["Load stepping/End time=1", "Output/VTU interval=0"]
    tight = ["Newton/Residual tolerance=1e-12", "Newton/Increment tolerance=1e-12",
             "Linear solver/Relative tolerance=1e-13"]
    reference, _, _, _ = run("examples/macro/notched_bar.prm", "bar_reference",
                          base + tight + ["Load stepping/Initial step=0.0125", "Load stepping/Maximum step=0.0125"])
    force = reference["F1_x"][-1]
    for step in (0.2, 0.1, 0.05, 0.025):
        data, wall, size, shown = run("examples/macro/notched_bar.prm", f"bar_step_{step}",
                                base + [f"Load stepping/Initial step={step}", f"Load stepping/Maximum step={step}"])
        print(f"| load step {step} ({len(data) - 1} steps, {int(data['iterations'][1:].sum())} Newton its) "
              f"| {size} | {abs(data['F1_x'][-1] - force) / abs(force):.2e} | {wall:.2f} | `{shown}` |")
    for tol in ("1e-4", "1e-6", "1e-8", "1e-10"):
        data, wall, size, shown = run("examples/macro/notched_bar.prm", f"bar_tol_{tol}",
                                base + [f"Newton/Residual tolerance={tol}", f"Newton/Increment tolerance={tol}"])
        print(f"| Newton tolerances {tol} ({int(data['iterations'][1:].sum())} Newton its) "
              f"| {size} | {abs(data['F1_x'][-1] - force) / abs(force):.2e} | {wall:.2f} | `{shown}` |")


if __name__ == "__main__":
    main()
