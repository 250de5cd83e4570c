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
: > "$work/cpu.txt"
# Each peer command also runs with 1 step (YADE takes 0 as "run forever"): its CPU time (user +
# sys, /usr/bin/time) minus the 1-step run's is the window's CPU time, fair on a loaded machine
# where wall clocks are not.
peer_cmd() { # peer nsteps tag
  case $1 in
    lammps)        (cd "$work/lammps"   && lmp -in bench.in -var NSTEPS "$2" -var TAG "$3" -log "bench_$3.log" -screen none) ;;
    liggghts)      (cd "$work/liggghts" && liggghts -in bench.in -var NSTEPS "$2" -var TAG "$3" -log "bench_$3.log" -screen none) ;;
    yade-luding)   (cd "$work/yade" && yade -j1 -n -x benchA.py bench luding "$2" "$3" > "bench_luding_$3.log" 2>&1) ;;
    yade-hooke)    (cd "$work/yade" && yade -j1 -n -x benchA.py bench hooke "$2" "$3" > "bench_hooke_$3.log" 2>&1) ;;
  esac
}
cpu_of() { # peer nsteps tag -> CPU seconds
  /usr/bin/time -f "%U %S" -o "$work/time.tmp" \
    bash -c "$(declare -f peer_cmd); work=$work; peer_cmd $1 $2 $3" > /dev/null 2>&1 || true
  awk '{print $1 + $2}' "$work/time.tmp"
}
for r in $(seq 1 "$repeats"); do
  for peer in lammps liggghts yade-luding yade-hooke; do
    full=$(cpu_of $peer "$steps" "n${steps}_r$r")
    setup=$(cpu_of $peer 1 "n1_r$r")
    echo "$peer $full $setup" >> "$work/cpu.txt"
    [ "$peer" = lammps ] && "$bench" --steps "$steps" --repeats 1 --state "$state" \
      --variants full,normal,rt,linear | tee -a "$work/fe2dem.txt"
  done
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
print("\nwall clock: fe2dem steps/s (median over reps) and ratio to each peer's steps/s:")
for v, rates in fe.items():
    r = statistics.median(rates)
    print(f"  fe2dem-{v:7s} {r:9.0f} steps/s  " + "  ".join(f"x{r / s:.2f} {p}" for p, s in peers.items()))
fe_cpu = {}
for line in open(f"{work}/fe2dem.txt"):
    f = line.split()
    if f and f[0] in ("full", "normal", "rt", "linear") and len(f) >= 8:
        fe_cpu.setdefault(f[0], []).append(float(f[7]))
peer_cpu = {}
for line in open(f"{work}/cpu.txt"):
    p, full, setup = line.split()
    peer_cpu.setdefault(p, []).append((steps - 1) / (float(full) - float(setup)))
print("\nCPU time: steps/s per CPU second (median over reps) and fe2dem's ratio to each peer:")
for p, rates in peer_cpu.items():
    print(f"  {p:12s} {statistics.median(rates):9.0f} steps/s  {statistics.median(rates) * 1728:.3g} particle-steps/s")
for v, rates in fe_cpu.items():
    r = statistics.median(rates)
    print(f"  fe2dem-{v:7s} {r:9.0f} steps/s  {r * 1728:.3g} particle-steps/s  " +
          "  ".join(f"x{r / statistics.median(s):.2f} {p}" for p, s in peer_cpu.items()))
PY
