#!/usr/bin/python3
"""Regenerates the stored numbers of the quick component study's continuum levels
(tests/data/component_quick_continuum[_beam].json, read by cli.component.quick_continuum_regression
and its beam variant).

Runs examples/component/study.sh --quick --levels "continuum strengthened" once as it is and once
with each perturbation of the calibration's DEM time step (Simulation/Time step fraction 0.02 ->
0.02002 and 0.01998), and stores the first run's peak, healed peak and recovered fraction per run
with the tolerance: twice the largest relative change a perturbation caused, at least 1 %. Not
stored: the unhealed component's residual force (none: healed_peak, recovered: the tail of a
softening branch), and any value that a perturbation changed by more than half (a tolerance
above 100 %), which the quick study's inputs do not determine (listed under "not_compared").

  /usr/bin/python3 scripts/component_reference.py --component bar --work /tmp/reference \\
      --reason "why the numbers moved" [--fe2dem build/fe2dem]
"""
import argparse
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
PERTURBATIONS = ["Simulation/Time step fraction=0.02002", "Simulation/Time step fraction=0.01998"]
LEVELS = ["continuum", "strengthened"]
KEYS = ["peak", "healed_peak", "recovered"]


def study(component, fe2dem, work, setting=None, reuse=False):
    """The study's numbers.json, run into work (its log beside it); with reuse, that of an
    earlier run there."""
    numbers = os.path.join(work, "numbers.json")
    if reuse and os.path.exists(numbers):
        with open(numbers) as f:
            return json.load(f)
    env = dict(os.environ, FE2DEM=fe2dem, COMPONENT_OUTPUT=work,
               COMPONENT_SAMPLES=os.path.join(work, "samples"))
    command = [os.path.join(ROOT, "examples", "component", "study.sh"), "--quick", "--component",
               component, "--levels", " ".join(LEVELS)]
    if setting:
        command += ["--calibration-set", setting]
    with open(work + ".log", "w") as log:
        if subprocess.run(command, env=env, stdout=log, stderr=subprocess.STDOUT).returncode:
            sys.exit(f"{' '.join(command)} failed: see {work}.log")
    with open(numbers) as f:
        return json.load(f)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--component", choices=("bar", "beam"), default="bar")
    parser.add_argument("--work", required=True, help="a scratch folder for the three studies")
    parser.add_argument("--reason", required=True, help="why the stored numbers are regenerated")
    parser.add_argument("--fe2dem", default=os.path.join(ROOT, "build", "fe2dem"))
    parser.add_argument("--output", help="the JSON to write (default: the test's own)")
    parser.add_argument("--reuse", action="store_true",
                        help="take the studies an earlier call left in --work")
    args = parser.parse_args()
    suffix = "_beam" if args.component == "beam" else ""
    output = args.output or os.path.join(ROOT, "tests", "data",
                                         f"component_quick_continuum{suffix}.json")
    os.makedirs(args.work, exist_ok=True)
    nominal = study(args.component, os.path.abspath(args.fe2dem),
                    os.path.join(args.work, "nominal"), reuse=args.reuse)
    perturbed = [study(args.component, os.path.abspath(args.fe2dem),
                       os.path.join(args.work, f"perturbed_{k}"), setting, args.reuse)
                 for k, setting in enumerate(PERTURBATIONS)]
    values, tolerance, not_compared = {}, {}, {}
    for run in sorted(nominal):
        for key in ["peak"] if run.endswith("/none") else KEYS:
            change = max(abs(p[run][key] - nominal[run][key]) / abs(nominal[run][key])
                         for p in perturbed)
            if change > 0.5:
                not_compared.setdefault(run, {})[key] = round(change, 3)
                continue
            values.setdefault(run, {})[key] = nominal[run][key]
            tolerance.setdefault(run, {})[key] = round(max(0.01, 2 * change), 3)
    reference = {
        "about": (f"scripts/component_reference.py --component {args.component} (study.sh --quick "
                  f"--component {args.component} --levels '{' '.join(LEVELS)}'); tolerance: twice "
                  "the largest relative change that perturbing the calibration's DEM time step by "
                  f"+-1e-3 ({'; '.join(PERTURBATIONS)}) caused, at least 1 %; the unhealed "
                  "component's residual force (none: healed_peak, recovered) is not compared, nor "
                  "is a value a perturbation changed by more than half (not_compared: that "
                  "change). "
                  f"Regenerated because: {args.reason}"),
        "end_time": max(r["time"] for r in nominal.values()),
        "levels": LEVELS,
        "not_compared": not_compared,
        "relative_tolerance": tolerance,
        "values": values,
    }
    with open(output, "w") as f:
        json.dump(reference, f, indent=1, sort_keys=True)
        f.write("\n")
    for run in values:
        print(run, {k: f"{values[run][k]:.4g} +- {100 * tolerance[run][k]:.1f} %"
                    for k in values[run]})
    print("wrote", output)


if __name__ == "__main__":
    main()
