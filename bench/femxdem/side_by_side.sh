#!/bin/bash
# Side by side: YADE FEMxDEM's biaxialSmooth (/work/shared/peers/femxdem/run_femxdem.sh) against
# fe2dem's FE^2 on the same DEM work (bench/femxdem/biaxial_linear.prm), on this machine, in one
# session, interleaved per round: peer, then fe2dem (2 threads on 1 rank; 2 ranks of 1 thread) at
# kn = 3e6 N/m (YADE's per-contact value) and at kn = 3e5 N/m (the same stiffness per length of
# contact: YADE's disks are 0.1 m thick cylinders, fe2dem's spheres 10 mm wide). A benchmark,
# not a test.
# usage: [NSTEPS=3] [NX=8] [ROUNDS=1] [FE2DEM=build/fe2dem] [WORK=output/femxdem]
#        [SAMPLES=$WORK/samples] [LOAD_MAX=0.7] [WAIT_MAX=30] [SKIP_PEER=1] [RESUME=1]
#        bench/femxdem/side_by_side.sh
#   NX: cells in x (NY = 2 NX, both codes); NSTEPS macro steps of 1e-3 axial strain; each run
#   waits up to WAIT_MAX minutes for a quiet machine; RESUME=1 keeps the runs already in WORK.
set -eu
HERE=$(cd "$(dirname "$0")" && pwd); ROOT=$(cd "$HERE/../.." && pwd)
PEER=${PEER:-/work/shared/peers/femxdem/run_femxdem.sh}
FE2DEM=$(realpath -m "${FE2DEM:-$ROOT/build/fe2dem}")
[ -x "$FE2DEM" ] || { echo "no fe2dem at $FE2DEM (build it, or set FE2DEM=path)"; exit 1; }
NSTEPS=${NSTEPS:-3}; NX=${NX:-8}; NY=$((2 * NX)); ROUNDS=${ROUNDS:-1}; LOAD_MAX=${LOAD_MAX:-0.7}
WORK=${WORK:-output/femxdem}; mkdir -p "$WORK"; WORK=$(cd "$WORK" && pwd)
SAMPLES=${SAMPLES:-$WORK/samples}
PRM=$HERE/biaxial_linear.prm
KN3E5=(--set "Material/RVE/Contact/k1=3e5" --set "Material/RVE/Contact/k2=3e5"
       --set "Material/RVE/Contact/Sliding stiffness=2.4e5")
COMMON=(--set "Load stepping/End time=$(awk "BEGIN{print $NSTEPS * 0.01}")"
        --set "Mesh/Coarse cell size=$(awk "BEGIN{print 0.05 / $NX}")"
        --set "Material/RVE/Sample/Cache folder=$SAMPLES")

load() { cut -d' ' -f1 /proc/loadavg; }
# the machine may be shared: wait (up to 30 min) for the 1-minute load to drop below LOAD_MAX
wait_quiet() { for _ in $(seq "${WAIT_MAX:-30}"); do awk "BEGIN{exit !($(load) < $LOAD_MAX)}" && return; sleep 60; done; }
# prefix every line with the wall clock (bash 5 EPOCHREALTIME) to time fe2dem's phases
stamp() { while IFS= read -r l; do printf '%s %s\n' "$EPOCHREALTIME" "$l"; done; }
# sample the load every 10 s while a run goes (2 = this run alone on the 2 cores; more = shared)
sampler() { while :; do load; sleep 10; done > "$WORK/$1.load"; }
note_load() { kill "$3"; echo "$1: 1-min load $2 before; during: $(awk '{s+=$1; m=$1>m?$1:m} END {printf "mean %.2f, max %.2f", s/NR, m}' "$WORK/$1.load")" >> "$WORK/loads.txt"; }

fe2dem() {  # fe2dem NAME THREADS RANKS [--set ...]: one timed run into $WORK/NAME, $WORK/NAME.log
  local name=$1 threads=$2 ranks=$3; shift 3
  [ -n "${RESUME:-}" ] && grep -q "END rc=0" "$WORK/$name.log" 2>/dev/null && return
  local run=("$FE2DEM")
  [ "$ranks" -gt 1 ] && run=(mpirun --allow-run-as-root --oversubscribe -np "$ranks" "$FE2DEM")
  wait_quiet; local l0=$(load); sampler "$name" & local sp=$!
  { echo "START"; "${run[@]}" macro "$PRM" --output "$WORK/$name" "${COMMON[@]}" \
      --set "Material/RVE/Threads=$threads" "$@" 2>&1; echo "END rc=$?"; } | stamp > "$WORK/$name.log"
  note_load "$name" "$l0" $sp
}
peer() {  # peer NAME: run_femxdem.sh into $WORK/NAME, its report in $WORK/NAME.out
  [ -n "${RESUME:-}" ] && grep -q "exit code 0" "$WORK/$1.out" 2>/dev/null && return
  wait_quiet; local l0=$(load); sampler "$1" & local sp=$!
  NX=$NX NY=$NY NSTEPS=$NSTEPS "$PEER" "$WORK/$1" > "$WORK/$1.out" 2>&1 || true
  note_load "$1" "$l0" $sp
}

# fe2dem's samples first, untimed (FEMxDEM's 0.yade.gz is also made before its timed run)
for kn in "" KN3E5; do
  [ -z "$kn" ] && extra=() || extra=("${KN3E5[@]}")
  "$FE2DEM" macro "$PRM" --output "$WORK/warmup" --set "Load stepping/End time=0.01" \
    --set "Mesh/Coarse cell size=0.05" --set "Material/RVE/Sample/Cache folder=$SAMPLES" \
    "${extra[@]}" > "$WORK/warmup.log" 2>&1 ||
    { echo "fe2dem warm-up failed: $WORK/warmup.log"; tail "$WORK/warmup.log"; exit 1; }
done
[ -n "${RESUME:-}" ] || : > "$WORK/loads.txt"
RUNS="t2 np2 t2_kn3e5 np2_kn3e5"
for r in $(seq "$ROUNDS"); do
  [ -n "${SKIP_PEER:-}" ] || peer "femxdem_$r"
  fe2dem "t2_$r" 2 1
  fe2dem "np2_$r" 1 2
  fe2dem "t2_kn3e5_$r" 2 1 "${KN3E5[@]}"
  fe2dem "np2_kn3e5_$r" 1 2 "${KN3E5[@]}"
done

# the table: means over the NSTEPS macro steps; particle-steps/s = RVEs x particles x DEM steps
# per update x updates per step / wall per step
printf '\nbiaxialSmooth-sized FE2 runs: %dx%d cells, %d steps of 1e-3 axial strain, %s cores\n' \
  "$NX" "$NY" "$NSTEPS" "$(nproc)"
FMT="%-18s %5d %5d %6d %7.2f %8.2f %8.2f %9.2f %9d %10.3g %10.6g %10.6g\n"
printf '%-18s %5s %5s %6s %7s %8s %8s %9s %9s %10s %10s %10s\n' run RVEs part st/upd newton \
  upd/step init[s] wall/step bytes/RVE psteps/s F_top1 F_top2
for r in $(seq "$ROUNDS"); do
  # FEMxDEM: its report (run_femxdem.sh); ~100 DEM steps per call, iterations + 1 calls per step
  [ -n "${SKIP_PEER:-}" ] || awk -v name="femxdem_$r" -v fmt="$FMT" '
    /^RVEs/ {n=$2; p=$4; b=$7} /^init/ {init=$2}
    /^ +[0-9]+ +[0-9.]+ +[0-9.]+ +[0-9]+$/ {k++; w+=$2; it+=$4}
    /^ +[0-9]+ +-?[0-9.e-]+ +-[0-9.e+]+ +[0-9.e-]+$/ {f[$1]=$3}
    END {if (!k) {print name ": no steps (see its .out)"; exit}
      printf fmt, name, n, p, 100, it/k, it/k+1, init, w/k, b, n*p*100*(it/k+1)/(w/k), f[1], f[2]}' \
    "$WORK/femxdem_$r.out"
  # fe2dem: init = start to "step 1:" (process start, mesh, cloning the cached sample to every
  # point, step 0); step k = "step k:" to "step k+1:", the last one to its "converged" line plus
  # the others' mean output time (not the end-of-run checkpoint); one RVE update per iteration;
  # bytes/RVE = checkpoint of the RVE states / RVEs
  for run in t2 np2 t2_kn3e5 np2_kn3e5; do
    awk -F'[ ,]+' -v name="${run}_$r" -v fmt="$FMT" -v csv="$WORK/${run}_$r/curve.csv" \
        -v ck="$WORK/${run}_$r/checkpoint/mesh_variable.data" '
      NR == 1 {t0=$1} / step [0-9]+: t = / {s=$3+0; ts[s]=$1; last=s}
      /converged in/ {it[last]=$4; tc[last]=$1} /RVEs: .* updates/ {ds=$5}
      /fe2dem macro: [23]D/ {cells=$6}
      END {if (!last) {print name ": no steps (see its .log)"; exit}
        n=4*cells; for (s=1; s<last; s++) {w+=ts[s+1]-ts[s]; post+=ts[s+1]-tc[s]; itr+=it[s]}
        w+=tc[last]-ts[last]+(last>1 ? post/(last-1) : 0); itr+=it[last]
        while ((getline l < csv) > 0) {split(l, c, ","); f[c[1]]=c[19]}
        ("stat -c %s " ck) | getline bytes
        printf fmt, name, n, 400, ds, itr/last, itr/last, ts[1]-t0, w/last, bytes/n,
          n*400*ds*(itr/last)/(w/last), f[1], f[2]}' "$WORK/${run}_$r.log"
  done
done
echo "t2: 1 rank x 2 threads, np2: 2 MPI ranks x 1 thread; kn3e5: kn = 3e5, ks = 2.4e5 N/m."
echo "F_top: top force [N per m] after steps 1, 2. bytes/RVE: FEMxDEM's serialized scene (crosses its"
echo "pool in every call); fe2dem's checkpointed RVE state (written at checkpoints only)."
cat "$WORK/loads.txt"
