#!/usr/bin/env bash
# Prints the speed figures of the issues as ratios measured in one run on this machine:
#   1. eodbench run --controller replay  vs  mujoco-testspeed, same number of steps (goal <= 1.1)
#   2. eodbench tables --jobs 1          vs  mujoco-testspeed, same number of steps (goal <= 1.25)
#   3. eodbench tables --jobs 1 / --jobs 2 (speed-up)
# Each figure is the best of 3 repetitions, to keep other load on the machine out of it.
set -euo pipefail
cd "$(dirname "$0")/.."
B=./build/bench/eodbench
[ -x "$B" ] || bash scripts/setup.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

best() {  # best wall time in seconds of "$@" over 3 runs
  local best=""
  for _ in 1 2 3; do
    local t0 t1 d
    t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N)
    d=$(echo "$t1 - $t0" | bc -l)
    if [ -z "$best" ] || [ "$(echo "$d < $best" | bc -l)" = 1 ]; then best=$d; fi
  done
  echo "$best"
}
ratio() { echo "scale=3; $1 / $2" | bc -l; }

steps=600000
cat > "$tmp/long.json" <<JSON
{"model": "$PWD/models/eod3.xml", "duration": 600, "initial_pose": [90, 120, 90],
 "reference": {"type": "steps", "table": [{"t": 0, "q": [100, 130, 100]}]}}
JSON
printf 't,u1,u2,u3\n0,6,3,-2\n' > "$tmp/v.csv"
mj=$(best mujoco-testspeed models/eod3.xml $steps 1)
eb=$(best "$B" run --scenario "$tmp/long.json" --controller replay --voltages "$tmp/v.csv")
echo "run --controller replay, $steps steps: eodbench ${eb} s, mujoco-testspeed ${mj} s, ratio $(ratio "$eb" "$mj") (goal <= 1.1)"

"$B" tables --out "$tmp/t" --jobs 1 >/dev/null
table_steps=$(python3 -c "import json,sys; print(int(json.load(open(sys.argv[1]))['physics_steps']))" "$tmp/t/timing.json")
mj=$(best mujoco-testspeed models/eod3.xml "$table_steps" 1)
t1=$(best "$B" tables --out "$tmp/t" --jobs 1)
t2=$(best "$B" tables --out "$tmp/t" --jobs 2)
echo "tables, $table_steps steps: --jobs 1 ${t1} s, mujoco-testspeed ${mj} s, ratio $(ratio "$t1" "$mj") (goal <= 1.25)"
echo "tables --jobs 2: ${t2} s, speed-up over --jobs 1: $(ratio "$t1" "$t2") on $(nproc) cores"
