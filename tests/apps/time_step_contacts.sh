#!/usr/bin/env bash
# time_step_contacts.sh FE2DEM SCENE WORKDIR: a wall's Adhesion enters the shortest contact time,
# and Simulation/Time step contacts decides whether it sets dt: with "particle pairs" dt equals
# the non-adhesive scene's (and the run warns about the wall), with "all" it is shorter.
set -euo pipefail
fe2dem=$1 scene=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
dt() { # NAME ARGS...: runs one step, prints its dt
  local name=$1; shift
  "$fe2dem" rve "$scene" --set "Simulation/Number of steps=1" "$@" --output "$work/$name" \
    2> "$work/$name.log"
  sed -n 's/.* walls, dt = \([0-9.e+-]*\) s.*/\1/p' "$work/$name.log"
}
adhesive=(--set "Walls/z-/Adhesion=1e8" --set "Walls/z+/Adhesion=1e8")
plain=$(dt plain)
pairs=$(dt pairs "${adhesive[@]}" --set "Simulation/Time step contacts=particle pairs")
all=$(dt all "${adhesive[@]}" --set "Simulation/Time step contacts=all")
echo "dt: plain $plain, adhesive walls with dt of the pairs $pairs, of all contacts $all"
[ -n "$plain" ] && [ "$pairs" = "$plain" ]
awk -v a="$all" -v p="$plain" 'BEGIN { exit !(a < 0.5 * p) }'
grep -q "warning: time step .*wall z" "$work/pairs.log"
