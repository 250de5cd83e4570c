#!/usr/bin/env bash
# curves_outputs.sh FE2DEM PRM DIR ARGS...: after `fe2dem curves PRM --output DIR ARGS...` ran
# (the test fixture), checks curves.h5 (groups, datasets, attributes), the CSV columns and the
# plots; then runs again on a copy of the sample cache and checks that it is reused (nothing
# prepared, the same curves).
set -euo pipefail
fe2dem=$1 prm=$2 dir=$3; shift 3
here=$(cd "$(dirname "$0")" && pwd)
/usr/bin/python3 - "$dir" <<'PY'
import csv, os, sys
import h5py
d = sys.argv[1]
with h5py.File(os.path.join(d, "curves.h5"), "r") as f:
    paths = [p.strip() for p in f.attrs["paths"].decode().split(",")]
    assert "compression" in paths and "tension" in paths, paths
    for p in paths:
        g = f[p]
        for a in ("kind", "control", "strain", "increments", "healing_strains", "tangent"):
            assert a in g.attrs, (p, a)
        samples = [k for k in g if not k.startswith("statistics_")]
        assert len(samples) == 2, (p, samples)
        assert "statistics_n%d" % g[samples[0]].attrs["particles"] in g, p
        for s in samples:
            r = g[s]
            assert r.attrs["status"] == b"completed", (p, s, r.attrs["status"])
            n = r["control_strain"].shape[0]
            assert n == g.attrs["increments"] + 1 or g.attrs["amplitudes"] or g.attrs["healing_strains"], (p, n)
            for ds, shape in (("strain", (n, 9)), ("stress", (n, 9)), ("displacement_gradient", (n, 9)),
                              ("control_stress", (n,)), ("steps", (n,))):
                assert r[ds].shape == shape, (p, s, ds, r[ds].shape)
            for v in ("coordination", "solid_fraction", "damage", "kc"):
                assert r["internal/" + v].shape == (n,), (p, v)
    comp = f["compression"]
    s0 = [k for k in comp if not k.startswith("statistics_")][0]
    assert comp[s0]["tangent"].shape[1] == 36 and comp[s0]["tangent"].shape[0] >= 2
    assert comp[s0]["control_strain"][-1] == comp.attrs["strain"]
    # tension is healed half way: kc rises at the healing strain
    t = f["tension"]
    s = t[[k for k in t if not k.startswith("statistics_")][0]]
    kc = s["internal/kc"][()]
    assert kc[0] < kc[-1], kc
rows = list(csv.DictReader(open(os.path.join(d, "curves_compression.csv"))))
for col in ("particles", "samples", "row", "control_strain", "control_stress_over_sigma0",
            "control_stress_over_sigma0_std", "sig_zz_min", "eps_xx_max", "coordination", "kc"):
    assert col in rows[0], col
assert float(rows[-1]["control_stress_over_sigma0"]) < 0, "compression should be negative (tension positive)"
print("curves.h5 and the CSV files have the expected layout")
PY
/usr/bin/python3 "$here/../../scripts/plot_curves.py" "$dir"
for p in compression tension all; do [ -s "$dir/curves_$p.png" ] || { echo "missing curves_$p.png"; exit 1; }; done
again=$dir.again
rm -rf "$again"; mkdir -p "$again"; cp -r "$dir/samples" "$again/"
out=$("$fe2dem" curves "$prm" --output "$again" "$@" 2>&1)
echo "$out"
if grep -q "prepared" <<<"$out"; then echo "the second run prepared again instead of using the cache"; exit 1; fi
cmp "$dir/curves_compression.csv" "$again/curves_compression.csv"
echo "the cached samples were reused and gave the same curves"
