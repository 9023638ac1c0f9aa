#!/bin/bash
# Multi-rate stepping's gain on the paper-size damage scene with a refined continuum (docs/multirate.md): the loop
# wall time (summary.json's wall_time_s) of single-rate runs against Substeps = 0, to End time 0.2 s with energy
# rows every 0.01 s (the fault series' interval, so that the records do not hold the long step below it).
#   scripts/multirate_gain.sh [FRACAS [ROUNDS]]   (about 5 minutes a round on one core)
set -euo pipefail
fracas=$(realpath "${1:-build/app/fracas}")
rounds=${2:-2}
scene=$(realpath "$(dirname "$0")/../input/planar_s1.0_damage.xml")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

variant() {  # NAME ELEMENT_SIZE HALF_WIDTH
  sed -e "s|name=\"Element size\" type=\"double\" value=\"2000\"|name=\"Element size\" type=\"double\" value=\"$2\"|" \
      -e "s|name=\"Half width\" type=\"double\" value=\"3000\"|name=\"Half width\" type=\"double\" value=\"$3\"|" \
      -e 's|name="End time" type="double" value="14.0"|name="End time" type="double" value="0.2"|' \
      -e 's|<ParameterList name="Output">|<ParameterList name="Output"><Parameter name="Energy interval" type="double" value="0.01"/>|' \
      "$scene" > "$1-single.xml"
  sed 's|<ParameterList name="Time">|<ParameterList name="Time"><Parameter name="Substeps" type="int" value="0"/>|' \
      "$1-single.xml" > "$1-multi.xml"
}
run() {  # SCENE -> wall_time_s steps substeps peak balance error
  rm -rf results
  "$fracas" --quiet "$1" > /dev/null
  /usr/bin/python3 -c "import json; s = json.load(open('results/planar_s1.0_damage/summary.json')); \
print(s['wall_time_s'], s['steps'], s['substeps'], s['peak_energy_balance_relative_error'], s['elements'])"
}

# One row per round, then the fastest of the rounds of each (the other jobs of a shared host only slow a run).
echo "| far field | zone half width | elements | single-rate loop | multi-rate loop | substeps | gain | peak balance error (single / multi) |"
echo "|---|---|---|---|---|---|---|---|"
for spec in "600 3000" "300 3000" "300 1000"; do
  set -- $spec
  variant v "$1" "$2"
  fastest_single=1e300 fastest_multi=1e300
  for r in $(seq "$rounds"); do
    read -r ws ss _ bs elements < <(run v-single.xml)
    read -r wm sm mm bm _ < <(run v-multi.xml)
    /usr/bin/python3 -c "print(f'| $1 m | $2 m | $elements | {$ws:.2f} s ($ss steps) | {$wm:.2f} s ($sm steps) | $mm | {$ws / $wm:.2f} | {$bs:.2e} / {$bm:.2e} |')"
    fastest_single=$(/usr/bin/python3 -c "print(min($fastest_single, $ws))")
    fastest_multi=$(/usr/bin/python3 -c "print(min($fastest_multi, $wm))")
  done
  /usr/bin/python3 -c "print(f'| $1 m | $2 m | $elements | fastest {$fastest_single:.2f} s | fastest {$fastest_multi:.2f} s | $mm | {$fastest_single / $fastest_multi:.2f} | |')"
done
