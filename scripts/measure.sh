#!/usr/bin/env bash
# Prints the speed figures of the issues as ratios measured in one run on this machine:
#   1. eodbench run --controller replay  vs  mujoco-testspeed, same number of steps (goal <= 1.1)
#   2. eodbench tables --jobs 1          vs  mujoco-testspeed, same number of steps (goal <= 1.25)
#   3. eodbench tables --jobs 1 / --jobs 2 (speed-up)
#   4. eodbench sweep of a 200-sample exp2 campaign, --jobs 1, vs mujoco-testspeed on the same
#      steps (goal <= 1.15), and its --jobs 2 speed-up (goal >= 1.9)
#   5. eodbench sweep's peak memory (max RSS) at N = 100 and N = 2000 samples (goal: flat)
# SAMPLES=50 scripts/measure.sh makes figure 4 quicker (the goal is stated for 200).
# build/tests/campaign_benchmark measures figure 4 interleaved with bare mj_step in one loop.
# Each figure is the best of 3 repetitions, to keep other load on the machine out of it.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/python.sh   # EODBENCH_PYTHON, the one Python (README.md, "One Python")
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
table_steps=$("$EODBENCH_PYTHON" -c "import json,sys; print(int(json.load(open(sys.argv[1]))['physics_steps']))" "$tmp/t/timing.json")
mj=$(best mujoco-testspeed models/eod3.xml "$table_steps" 1)
t1=$(best "$B" tables --out "$tmp/t" --jobs 1)
t2=$(best "$B" tables --out "$tmp/t" --jobs 2)
echo "tables, $table_steps steps: --jobs 1 ${t1} s, mujoco-testspeed ${mj} s, ratio $(ratio "$t1" "$mj") (goal <= 1.25)"
echo "tables --jobs 2: ${t2} s, speed-up over --jobs 1: $(ratio "$t1" "$t2") on $(nproc) cores"

# 4. A campaign: 200 samples of exp2 with a payload of 0-15 kg grabbed in the first 5 s, on
# three controllers (600 runs of 20 000 steps). The figures are left out (EODBENCH_PYTHON
# points nowhere): they are matplotlib's time, not the runs'.
samples=${SAMPLES:-200}
cat > "$tmp/exp2-campaign.json" <<JSON
{"scenarios": ["$PWD/scenarios/exp2.json"], "controllers": ["pid", "rcsmc", "abftsmc"],
 "samples": $samples, "seed": 1,
 "vary": {"/payload_mass": {"uniform": [0, 15]}, "/payload_attach_at": {"uniform": [0, 5]}}}
JSON
sweep() {  # a fresh sweep of campaign $1 with --jobs $2
  rm -rf "$tmp/sweep"
  EODBENCH_PYTHON=/nonexistent "$B" sweep --campaign "$1" --out "$tmp/sweep" --jobs "$2"
}
campaign_steps=$((samples * 3 * 20000))
mj=$(best mujoco-testspeed models/eod3.xml "$campaign_steps" 1)
s1=$(best sweep "$tmp/exp2-campaign.json" 1)
s2=$(best sweep "$tmp/exp2-campaign.json" 2)
echo "sweep, $samples-sample exp2 campaign, $campaign_steps steps: --jobs 1 ${s1} s, mujoco-testspeed ${mj} s, ratio $(ratio "$s1" "$mj") (goal <= 1.15)"
echo "sweep --jobs 2: ${s2} s, speed-up over --jobs 1: $(ratio "$s1" "$s2") on $(nproc) cores (goal >= 1.9)"

# 5. Peak memory against N: a short campaign (exp2 cut to 0.5 s and one step, one controller)
# at N = 100 and N = 2000, the maximum resident set size of the sweep (getrusage of the
# waited-for child). What a run holds does not depend on N; what could grow with N is the
# rows, the journal and the summary.
maxrss() {  # KiB
  "$EODBENCH_PYTHON" -c 'import resource, subprocess, sys
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' "$@"
}
for n in 100 2000; do
  cat > "$tmp/memory-$n.json" <<JSON
{"scenarios": ["$PWD/scenarios/exp2.json"], "controllers": ["pid"], "samples": $n, "seed": 1,
 "set": {"/duration": 0.5, "/reference/table": [{"t": 0, "q": [100, 130, 100]}]},
 "vary": {"/payload_mass": {"uniform": [0, 15]}}}
JSON
  rm -rf "$tmp/mem"
  kib=$(maxrss env EODBENCH_PYTHON=/nonexistent "$B" sweep --campaign "$tmp/memory-$n.json" --out "$tmp/mem" --jobs 2)
  echo "sweep peak memory, N = $n: $((kib / 1024)) MiB (max RSS)"
done
