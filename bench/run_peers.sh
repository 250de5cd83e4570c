#!/usr/bin/env bash
# bench-A side by side: fe2dem (bench_a) and the peers of ../shared/peers (LAMMPS, LIGGGHTS,
# YADE; Debian packages lammps liggghts yade), interleaved on the same machine, then the ratios.
#   bench/run_peers.sh [STEPS=20000] [REPEATS=3] [WORKDIR=build/peers]
# Needs a built tree (scripts/build). Installs the peer packages with apt when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-20000} repeats=${2:-3} work=${3:-build/peers}
peers_src=$(cd ../shared/peers && pwd)
for p in lammps liggghts yade; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="${missing:-} $p"
done
if [ -n "${missing:-}" ]; then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo=sudo
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends $missing python3-numpy
fi
export OMP_NUM_THREADS=1
if [ ! -f "$work/.prepared" ]; then
  rm -rf "$work"; mkdir -p "$work"; cp -r "$peers_src"/. "$work"/; chmod -R u+w "$work"
  (cd "$work" && ./prep_all.sh)
  touch "$work/.prepared"
fi
bench=$(pwd)/build/bench/bench_a
state=$(pwd)/build/bench_a_dense.h5
[ -f "$state" ] || "$bench" --steps 10 --repeats 1 --state "$state" --variants full >/dev/null
: > "$work/fe2dem.txt"
for r in $(seq 1 "$repeats"); do
  (cd "$work/lammps"   && lmp      -in bench.in -var NSTEPS "$steps" -var TAG "n${steps}_r$r" -log "bench_n${steps}_r$r.log" -screen none)
  "$bench" --steps "$steps" --repeats 1 --state "$state" --variants full,normal,rt,linear | tee -a "$work/fe2dem.txt"
  (cd "$work/liggghts" && liggghts -in bench.in -var NSTEPS "$steps" -var TAG "n${steps}_r$r" -log "bench_n${steps}_r$r.log" -screen none)
  (cd "$work/yade" && yade -j1 -n -x benchA.py bench luding "$steps" "n${steps}_r$r" > "bench_luding_n${steps}_r$r.log" 2>&1)
  (cd "$work/yade" && yade -j1 -n -x benchA.py bench hooke "$steps" "n${steps}_r$r" > "bench_hooke_n${steps}_r$r.log" 2>&1)
  echo "rep $r done $(date +%T) load $(cut -d' ' -f1-3 /proc/loadavg)"
done
(cd "$work" && /usr/bin/python3 summarize.py "$steps" "$repeats") | tee "$work/summary.txt"
/usr/bin/python3 - "$work" "$steps" <<'PY'
import re, statistics, sys
work, steps = sys.argv[1], int(sys.argv[2])
fe = {}
for line in open(f"{work}/fe2dem.txt"):
    m = re.match(r"(\w+)\s+(\d+)\s+([\d.e+]+)\s+([\d.]+)", line)
    if m and m.group(1) in ("full", "normal", "rt", "linear"):
        fe.setdefault(m.group(1), []).append(float(m.group(2)))
peers = {}
for line in open(f"{work}/summary.txt"):
    fields = line.split()
    if fields and re.fullmatch(r"\S+-(hooke|luding)", fields[0]) and len(fields) >= 6:
        peers.setdefault(fields[0], float(fields[-3]))  # steps/s column of the first table
print("\nfe2dem steps/s (median over reps) and ratio to each peer's steps/s:")
for v, rates in fe.items():
    r = statistics.median(rates)
    print(f"  fe2dem-{v:7s} {r:9.0f} steps/s  " + "  ".join(f"x{r / s:.2f} {p}" for p, s in peers.items()))
PY
