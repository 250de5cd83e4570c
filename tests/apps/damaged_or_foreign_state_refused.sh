#!/usr/bin/env bash
# damaged_or_foreign_state_refused.sh FE2DEM EXAMPLES_PAPER PROTOCOL_WORK SAMPLES WORKDIR: a state
# that is damaged (NaN, an infinity) or belongs to another scene or Protocol stage is refused on
# every restart path (plain restart, Protocol, Resume, curves' sample files), naming the file and
# the dataset or the mismatch; the refused run writes nothing and leaves the state file as it was.
# PROTOCOL_WORK is what cli.rve.protocol.prepare_load_heal leaves, SAMPLES a folder of periodic
# samples (cli.curves.run_one_rank's).
set -uo pipefail
fe2dem=$1 ex=$2 chain=$3 work=$5
sample=$(ls "$4"/*.h5 | head -n 1)
err=$(dirname "$0")/expect_error.sh
rm -rf "$work"; mkdir -p "$work"
relaxed=$chain/prepared/state_after_relax.h5 saved=$chain/weak/state_strain_0.0040.h5
small=(--set "Particles/Generate/Count=125" --set "Simulation/Time step fraction=0.02")
uniaxial=(rve "$ex/uniaxial.prm" "${small[@]}" --set "Protocol/Uniaxial/End strain=0.008"
          --set "Protocol/Uniaxial/Period=6.4e-7")
plain=(rve "$ex/../rve/random_packing.prm" --set "Particles/Generate/Count=60"
       --set "Simulation/Number of steps=10" --set "Simulation/Progress=false")
failures=0 n=0

# refused REGEX STATE ARGS...: fails matching REGEX, leaves no output folder, STATE unchanged
refused() {
  local regex=$1 state=$2; shift 2
  local before out=$work/refused_$((++n))
  before=$(sha256sum < "$state")
  EXPECT_NO_OUTPUT=$out "$err" "$regex" "$fe2dem" "$@" --output "$out" || failures=$((failures + 1))
  if [ "$(sha256sum < "$state")" != "$before" ]; then
    echo "the refused run changed $state"; failures=$((failures + 1))
  fi
}
# damaged IN DATASET INDEX VALUE: prints the path of a copy of IN with one value replaced
# (DATASET @name: the root attribute name)
damaged() {
  local copy=$work/damaged_$((++n)).h5
  /usr/bin/python3 - "$1" "$copy" "$2" "$3" "$4" <<'PY'
import shutil, sys, h5py
src, dst, name, index, value = sys.argv[1:]
shutil.copy(src, dst)
with h5py.File(dst, "r+") as f:
    if name.startswith("@"):
        f.attrs[name[1:]] = float(value)
    else:
        a = f[name][...]
        a.flat[int(index)] = float(value)
        f[name][...] = a
PY
  echo "$copy"
}

"$fe2dem" "${plain[@]}" --output "$work/plain" > /dev/null 2>&1 || { echo "plain run failed"; exit 1; }
plain_state=$work/plain/state_final.h5

echo "--- damaged data, on each restart path"
f=$(damaged "$relaxed" particles/position 7 nan)
refused "'$f': dataset 'particles/position' holds NaN at entry 7" "$f" \
  "${uniaxial[@]}" --set "Simulation/Restart file=$f"
f=$(damaged "$relaxed" walls/position 2 inf)
refused "dataset 'walls/position' holds an infinite value at entry 2" "$f" \
  "${uniaxial[@]}" --set "Simulation/Restart file=$f"
f=$(damaged "$saved" neighbours/pair_history/delta_max 0 nan)
refused "dataset 'neighbours/pair_history/delta_max' holds NaN" "$f" \
  "${uniaxial[@]}" --set "Simulation/Restart file=$f" --set "Protocol/Uniaxial/Resume=true"
f=$(damaged "$plain_state" particles/velocity 4 -inf)
refused "'$f': dataset 'particles/velocity' holds an infinite value" "$f" \
  "${plain[@]}" --set "Simulation/Restart file=$f"
f=$(damaged "$plain_state" particles/mass 3 0)
refused "'$f': particle 3 has a radius or mass <= 0" "$f" \
  "${plain[@]}" --set "Simulation/Restart file=$f"
f=$(damaged "$sample" particles/velocity 5 nan)
refused "dataset 'particles/velocity' holds NaN" "$f" \
  curves "$ex/../curves/paths.prm" --set "Sample/Source=file" --set "Sample/Files=$f"
f=$(damaged "$sample" @rve_committed_kc 0 nan)
refused "'$f': attribute 'rve_committed_kc' is not a finite number" "$f" \
  curves "$ex/../curves/paths.prm" --set "Sample/Source=file" --set "Sample/Files=$f"
f=$(damaged "$relaxed" @time 0 inf)
refused "'$f': attribute 'time' is not a finite number" "$f" \
  "${uniaxial[@]}" --set "Simulation/Restart file=$f"

echo "--- another scene's or another stage's state"
refused "'$sample' cannot continue this scene: it holds a periodic sample" "$sample" \
  "${uniaxial[@]}" --set "Simulation/Restart file=$sample"
refused "'$relaxed' cannot continue this scene: the saved state has 125 particles" "$relaxed" \
  "${plain[@]}" --set "Simulation/Restart file=$relaxed"
refused "uniaxial needs a sintered .*, but would start from '$plain_state', which no stage made" \
  "$plain_state" "${uniaxial[@]}" --set "Simulation/Restart file=$plain_state"
refused "uniaxial needs a state saved during a uniaxial z compression loading, but would start from '$relaxed', a state of stage 'relax'" \
  "$relaxed" "${uniaxial[@]}" --set "Simulation/Restart file=$relaxed" \
  --set "Protocol/Uniaxial/Resume=true"
refused "uniaxial needs a sintered .*, a state of stage 'uniaxial z compression'.*Resume = true" \
  "$saved" "${uniaxial[@]}" --set "Simulation/Restart file=$saved"
refused "needs a state saved during a uniaxial z tension loading, .* a state of stage 'uniaxial z compression'" \
  "$saved" "${uniaxial[@]}" --set "Simulation/Restart file=$saved" \
  --set "Protocol/Uniaxial/Resume=true" --set "Protocol/Uniaxial/Direction=tension"
refused "relax needs a sintered sample, but would start from '$saved', a state of stage 'uniaxial z compression'" \
  "$saved" rve "$ex/prepare.prm" "${small[@]}" --set "Simulation/Restart file=$saved" \
  --set "Protocol/Stages=relax"

[ "$failures" = 0 ] || { echo "$failures check(s) failed"; exit 1; }
echo "every damaged or foreign state refused, naming it; nothing written, nothing changed"
