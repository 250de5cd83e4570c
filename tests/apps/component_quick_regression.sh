#!/usr/bin/env bash
# component_quick_regression.sh FE2DEM WORKDIR: level 1 of the quick component study
# (examples/component/study.sh --quick --levels continuum: calibration to the RVE samples'
# curves, then the notched bar with four healing strategies) against stored values
# (tests/data/component_quick_continuum.json): peak, healed peaks and recovered fractions, within
# the tolerances stored beside them (docs/component.md says how they were measured).
set -euo pipefail
fe2dem=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
FE2DEM=$fe2dem COMPONENT_OUTPUT=$work COMPONENT_SAMPLES=$work/samples \
  "$here/../../examples/component/study.sh" --quick --levels continuum > "$work.log" 2>&1 ||
  { tail -20 "$work.log"; exit 1; }
/usr/bin/python3 - "$work/numbers.json" "$here/../data/component_quick_continuum.json" <<'PY'
import json, sys
got, reference = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
bad = []
for run, values in reference["values"].items():
    for key, expected in values.items():
        tolerance = reference["relative_tolerance"][run][key] * abs(expected)
        if abs(got[run][key] - expected) > tolerance:
            bad.append(f"{run} {key}: {got[run][key]:.6g}, stored {expected:.6g} +- {tolerance:.2g}")
    if got[run]["time"] < 0.8 - 1e-9:
        bad.append(f"{run} stopped at t = {got[run]['time']} before the end, 0.8")
if bad:
    sys.exit("component study (continuum level) moved:\n  " + "\n  ".join(bad))
print("component study, continuum level: as stored,", len(reference["values"]), "runs")
PY
