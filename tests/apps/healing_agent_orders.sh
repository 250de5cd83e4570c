#!/usr/bin/env bash
# healing_agent_orders.sh FE2DEM WORKDIR: the quick healing-agent study (examples/paper/
# healing_agent.sh) heals, per agent share f, the damaged contacts touching an agent particle:
# the healed pairs must be the share 1 - (1 - f)^2 of all damaged ones (to sampling noise), and
# the tensile peak must grow with f, between no healing and healing every damaged contact.
set -euo pipefail
fe2dem=$1 work=$2
rm -rf "$work"
"$(dirname "$0")/../../examples/paper/healing_agent.sh" --quick --jobs 2 --fe2dem "$fe2dem" \
  --out "$work" > /dev/null
/usr/bin/python3 - "$work/healing_agent.csv" <<'PY'
import csv, sys
rows = {r["run"]: r for r in csv.DictReader(open(sys.argv[1]))}
peak = {k: float(r["peak_stress_over_sigma0"]) for k, r in rows.items()}
order = ["none", "agent_0.1", "agent_0.2", "agent_0.5", "all_damaged"]
assert all(peak[a] < peak[b] for a, b in zip(order, order[1:])), peak
every = float(rows["all_damaged"]["healed_pairs"])
for f in (0.1, 0.2, 0.5):
    share = float(rows[f"agent_{f}"]["healed_pairs"]) / every
    expected = 1 - (1 - f) ** 2
    assert abs(share - expected) < 0.1, (f, share, expected)
print("healing-agent study: peaks", [round(peak[k], 6) for k in order])
PY
