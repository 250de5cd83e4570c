#!/usr/bin/env bash
# component_resume.sh FE2DEM WORKDIR: a run of the component study (study.sh --quick, full FE²
# without healing, to t = 0.2) killed with SIGKILL in the middle of its step 3, study script and
# all, continues under --resume from the run's last checkpoint and ends with the curve of an
# uninterrupted study, row for row, and the same DEM work in its table.
set -euo pipefail
fe2dem=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
study=$here/../../examples/component/study.sh
rm -rf "$work"; mkdir -p "$work"
args=(--quick --levels full --strategies none --fe2-set "Load stepping/End time=0.2")
export FE2DEM=$fe2dem COMPONENT_SAMPLES=$work/samples
COMPONENT_OUTPUT=$work/whole "$study" "${args[@]}" > "$work/whole.log" 2>&1 ||
  { tail -20 "$work/whole.log"; exit 1; }

log=$work/killed/full/none/run.log
COMPONENT_OUTPUT=$work/killed setsid "$study" "${args[@]}" > "$work/killed.log" 2>&1 &
pid=$!
until grep -A1 "^step 3:" "$log" 2>/dev/null | grep -q "iteration"; do
  kill -0 $pid 2>/dev/null || { echo "the study ended before step 3"; exit 1; }
  sleep 0.05
done
kill -9 -- -$pid; wait $pid 2>/dev/null || true
[ ! -f "$work/killed/full/none/wall_seconds" ] || { echo "the killed run has a wall time"; exit 1; }

COMPONENT_OUTPUT=$work/killed "$study" --resume "${args[@]}" > "$work/resumed.log" 2>&1 ||
  { tail -20 "$work/resumed.log"; exit 1; }
grep -q "full/none: resumed from its checkpoint" "$work/resumed.log" ||
  { echo "the run did not resume from its checkpoint"; cat "$work/resumed.log"; exit 1; }
grep -q "restarted from" "$log" || { echo "fe2dem did not restart"; exit 1; }
if ! cmp -s "$work/whole/full/none/curve.csv" "$work/killed/full/none/curve.csv"; then
  echo "the resumed curve differs"
  diff "$work/whole/full/none/curve.csv" "$work/killed/full/none/curve.csv" | head
  exit 1
fi
work_of() {
  /usr/bin/python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['full/none']['particle_steps'])" "$1/numbers.json"
}
if [ "$(work_of "$work/whole")" != "$(work_of "$work/killed")" ]; then
  echo "DEM work: $(work_of "$work/whole") uninterrupted, $(work_of "$work/killed") resumed"
  exit 1
fi
echo "killed in step 3, resumed: curve identical, DEM work $(work_of "$work/killed") particle-steps"
