#!/usr/bin/env bash
# component_quick_regression.sh FE2DEM WORKDIR [bar|beam]: level 1 of the quick component
# study (examples/component/study.sh --quick --component C --levels "continuum strengthened",
# the levels the reference lists: calibration to the RVE samples' curves, then the notched bar
# or beam with four healing strategies) against
# stored values (tests/data/component_quick_continuum[_beam].json): peak, healed peaks and
# recovered fractions, within the tolerances stored beside them (docs/component.md says how they
# were measured), and every run reaching the stored end time.
set -euo pipefail
fe2dem=$1 work=$2 component=${3:-bar}
here=$(cd "$(dirname "$0")" && pwd)
reference=$here/../data/component_quick_continuum.json
[ "$component" = beam ] && reference=$here/../data/component_quick_continuum_beam.json
levels=$(/usr/bin/python3 -c "import json, sys; print(' '.join(json.load(open(sys.argv[1])).get('levels', ['continuum'])))" "$reference")
rm -rf "$work"
FE2DEM=$fe2dem COMPONENT_OUTPUT=$work COMPONENT_SAMPLES=$work/samples \
  "$here/../../examples/component/study.sh" --quick --component "$component" \
  --levels "$levels" > "$work.log" 2>&1 || { tail -20 "$work.log"; exit 1; }
/usr/bin/python3 - "$work/numbers.json" "$reference" <<'PY'
import json, sys
got, reference = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
end = reference["end_time"]
bad = []
for run, values in reference["values"].items():
    for key, expected in values.items():
        tolerance = reference["relative_tolerance"][run][key] * abs(expected)
        if abs(got[run][key] - expected) > tolerance:
            bad.append(f"{run} {key}: {got[run][key]:.6g}, stored {expected:.6g} +- {tolerance:.2g}")
    if got[run]["time"] < end - 1e-9:
        bad.append(f"{run} stopped at t = {got[run]['time']} before the end, {end}")
if bad:
    sys.exit("component study (continuum levels) moved:\n  " + "\n  ".join(bad))
print("component study, continuum levels: as stored,", len(reference["values"]), "runs")
PY
