#!/usr/bin/env bash
# A campaign through a real, one-node Slurm (local_slurm.sh) with scripts/slurm/submit.sh:
#   1. a local `eodbench sweep --jobs 2` of tests/slurm/slurm_campaign.json, the reference;
#   2. the same campaign as 4 array tasks and a merge job: the merged folder must equal the
#      reference byte for byte; the wall times and Slurm's per-task overhead are printed;
#   3. again, killing tasks 0 and 1 (scancel --signal=KILL) once their shard journals have
#      rows, then rerunning them as README.md says: task 0 requeued under its id (scontrol
#      requeue), task 1 submitted again (submit.sh --tasks 1 --after), with a new merge job;
#      the first merge job must be stuck (DependencyNeverSatisfied), as README.md says.
#      Each must resume (compute fewer runs than its share; task 0 with restart count 1), and
#      the merge must still equal the reference;
#   4. a campaign with the example plugin's law (tests/slurm/slurm_plugin_campaign.json) through
#      submit.sh --plugin with SBATCH_EXPORT=NONE, so that the jobs get nothing from the
#      submitting shell (a setup file records each job's environment to show it): the merge must
#      complete and equal a local sweep with the plugin byte for byte.
#   tests/slurm/slurm_array_test.sh EODBENCH_BINARY PLUGIN
# PLUGIN is the example plugin (examples/my_controller) as the build made it.
# Exit 0 passed, 1 failed, 77 skipped (not root, or Slurm's packages are not installed; with
# EODBENCH_REQUIRE_SLURM=1, as in CI, that is a failure instead).
# Every wait is bounded; every daemon is stopped on exit, pass or fail.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
[ $# -eq 2 ] || { echo "usage: $0 EODBENCH_BINARY PLUGIN" >&2; exit 2; }
eodbench=$(realpath "$1")
plugin=$(realpath "$2")
campaign=$here/slurm_campaign.json
plugin_campaign=$here/slurm_plugin_campaign.json
shards=4
share=40  # runs per shard: 40 samples x 2 scenarios x 2 controllers / 4

# shellcheck source=tests/slurm/local_slurm.sh
source "$here/local_slurm.sh"
if ! local_slurm_available; then
  if [ "${EODBENCH_REQUIRE_SLURM:-0}" = 1 ]; then
    echo "FAIL: no local Slurm cluster can be started here, and EODBENCH_REQUIRE_SLURM=1" >&2
    exit 1
  fi
  echo "SKIPPED: no local Slurm cluster can be started here (see the line above)"
  exit 77
fi

scratch=$(mktemp -d /tmp/eodbench_slurm_test.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
local_slurm_exit_hook() { rm -rf "$scratch"; }

# Everything the jobs said, and the cluster's logs, for a failure.
fail() {
  echo "FAIL: $*" >&2
  local log
  for log in "$scratch"/*.logs/*.log; do
    [ -f "$log" ] || continue
    echo "----- $log" >&2
    tail -n 20 "$log" >&2
  done
  [ -z "${array_id:-}" ] || scontrol -o show job "$array_id" >&2 2>/dev/null || true
  [ -z "${merge_id:-}" ] || scontrol -o show job "$merge_id" >&2 2>/dev/null || true
  local_slurm_dump_logs
  exit 1
}

now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

# wait_for SECONDS WHAT COMMAND...: runs COMMAND every 0.1 s until it succeeds; fails the test
# naming WHAT after SECONDS.
wait_for() {
  local limit=$1 what=$2
  shift 2
  local deadline
  deadline=$(awk -v t="$(now)" -v l="$limit" 'BEGIN { printf "%.0f", t + l }')
  until "$@"; do
    [ "$(date +%s)" -lt "$deadline" ] || fail "waited ${limit} s for $what"
    sleep 0.1
  done
}

# The state of job (or array task) $1: PENDING, RUNNING, COMPLETED, CANCELLED, ...
state() { scontrol -o show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2; }
# A field of job (or array task) $1, e.g. field 5_0 Restarts.
field() { scontrol -o show job "$1" 2>/dev/null | grep -o " $2=[^ ]*" | head -n 1 | cut -d= -f2-; }
# Whether every task of array $1 and job $2 have finished, and all COMPLETED.
finished() {
  [ -z "$(squeue --noheader -j "$1,$2" 2>/dev/null)" ] || return 1
  local states
  states=$({ scontrol -o show job "$1"; scontrol -o show job "$2"; } 2>/dev/null |
    grep -o 'JobState=[A-Z_]*')
  [ -n "$states" ] && ! grep -qv COMPLETED <<<"$states"
}
# Whether none of the jobs $@ is pending or running any more.
left_queue() { [ -z "$(IFS=,; squeue --noheader -j "$*" 2>/dev/null)" ]; }
# check_resumed LOG JOURNALED: the last sweep line in LOG must show a resumed shard: all of its
# share, at least JOURNALED runs already done and fewer than its share computed now.
check_resumed() {
  said_line=$(grep '^sweep: ' "$1" | tail -n 1)
  [[ $said_line =~ :\ ([0-9]+)\ runs\ \(([0-9]+)\ already\ done,\ ([0-9]+)\ run\ now ]] ||
    fail "no sweep line in $1: '$said_line'"
  local total=${BASH_REMATCH[1]} resumed=${BASH_REMATCH[2]} computed=${BASH_REMATCH[3]}
  [ "$total" = "$share" ] || fail "$1: a share of $total runs, expected $share"
  [ "$resumed" -ge "$2" ] && [ "$computed" -lt "$share" ] && [ $((resumed + computed)) = "$share" ] ||
    fail "$1: the shard did not resume: $said_line ($2 runs were journaled)"
}
rows() { [ -f "$1" ] && wc -l <"$1" || echo 0; }
is_running_with_rows() { [ "$(state "$1")" = RUNNING ] && [ "$(rows "$2")" -ge "$3" ]; }
is_state() { [ "$(state "$1")" = "$2" ]; }

# The outputs a finished campaign folder must have, byte for byte like the reference.
same_outputs() {
  local reference=$1 other=$2 file
  for file in runs.csv summary.json summary.md; do
    [ -s "$reference/$file" ] || fail "the reference has no $file"
  done
  # figures/ is absent where matplotlib is: then in both.
  outputs() { (cd "$1" && { find runs.csv summary.json summary.md figures -type f 2>/dev/null || true; } | sort); }
  local names_ref names_other
  names_ref=$(outputs "$reference")
  names_other=$(outputs "$other")
  [ "$names_ref" = "$names_other" ] ||
    fail "$other has other outputs than the reference: '$names_other' against '$names_ref'"
  for file in $names_ref; do
    cmp -s "$reference/$file" "$other/$file" || fail "$other/$file differs from the local sweep's"
  done
  echo "  $(wc -w <<<"$names_ref") files byte-identical to the local sweep: $(tr '\n' ' ' <<<"$names_ref")"
}

# submit OUTDIR: submits the campaign; sets array_id, merge_id, and t_submit and t_submitted
# (when submit.sh started and returned).
submit() {
  t_submit=$(now)
  local said
  said=$(bash "$repo/scripts/slurm/submit.sh" --cpus-per-task 1 --time 00:10:00 \
    --merge-time 00:10:00 --eodbench "$eodbench" "$campaign" "$1" "$shards") ||
    fail "submit.sh failed: $said"
  t_submitted=$(now)
  echo "$said" | sed 's/^/  submit.sh: /'
  array_id=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' <<<"$said")
  merge_id=$(sed -n 's/^merge job \([0-9]*\):.*/\1/p' <<<"$said")
  [ -n "$array_id" ] && [ -n "$merge_id" ] || fail "no job ids in submit.sh's output"
}

# The 'start' timestamp of attempt $2 (1 = first) in log $1 (sweep.sbatch's first line).
started_at() { grep '^eodbench-slurm:' "$1" | sed -n "${2}s/.* start \([0-9.]*\)$/\1/p"; }

# ---------------------------------------------------------------------------------------------
local_slurm_start || fail "the local Slurm cluster did not start"
echo "local Slurm up: $(sinfo --noheader --format='%N %c CPUs %T')"

echo "1. local sweep --jobs 2"
t0=$(now)
timeout 300 "$eodbench" sweep --campaign "$campaign" --out "$scratch/local" --jobs 2 ||
  fail "the local sweep failed or took over 300 s"
local_wall=$(seconds "$t0" "$(now)")

echo "2. $shards shards on Slurm"
submit "$scratch/plain"
wait_for 300 "the array and the merge job to complete" finished "$array_id" "$merge_id"
slurm_wall=$(seconds "$t_submit" "$(now)")
logs=$scratch/plain.logs
same_outputs "$scratch/local" "$scratch/plain"
# Per-task overhead: how long a shard waited beyond the CPU it needed. A task that got a CPU at
# once counts from when submit.sh returned; one that waited for a CPU, from the end of the shard
# whose CPU it took (its complete.json's mtime); the merge, from the last shard's end.
ends=()
starts=()
for k in $(seq 0 $((shards - 1))); do
  starts[k]=$(started_at "$logs/sweep-${array_id}_$k.log" 1)
  ends[k]=$(stat -c %.Y "$scratch/plain/shards/$k-of-$shards/complete.json")
  [ -n "${starts[k]}" ] || fail "no start line in task $k's log"
done
overheads=$(for k in $(seq 0 $((shards - 1))); do
  # The latest end of another shard before this one started, or the submission.
  awk -v s="${starts[k]}" -v t="$t_submitted" -v ends="${ends[*]}" 'BEGIN {
    n = split(ends, e, " "); from = t
    for (i = 1; i <= n; ++i) if (e[i] < s && e[i] > from) from = e[i]
    printf "%.2f\n", s - from }'
done)
merge_start=$(grep '^eodbench-slurm: merge' "$logs/merge-$merge_id.log" | sed 's/.* start //')
last_end=$(printf '%s\n' "${ends[@]}" | sort -g | tail -n 1)
swept=$(for k in $(seq 0 $((shards - 1))); do
  grep '^sweep: ' "$logs/sweep-${array_id}_$k.log" | sed 's/.* in \([0-9.]*\) s.*/\1/'
done | tr '\n' ' ')
merged=$(grep '^merge: ' "$logs/merge-$merge_id.log" | sed 's/.* in \([0-9.]*\) s.*/\1/')
echo "  wall: local sweep --jobs 2 ${local_wall} s; Slurm, submit to merge done, ${slurm_wall} s"
echo "  inside the jobs: the shards' sweeps ${swept}s, the merge ${merged} s"
echo "  submit.sh took $(seconds "$t_submit" "$t_submitted") s"
echo "  per-task overhead, from submitted or a CPU free to the task's script running (s): $(tr '\n' ' ' <<<"$overheads")"
echo "  last shard done -> merge job starts: $(seconds "$last_end" "$merge_start") s"
echo "  scontrol, task 0: SubmitTime=$(field "${array_id}_0" SubmitTime) StartTime=$(field "${array_id}_0" StartTime)"

echo "3. $shards shards on Slurm; tasks 0 and 1 killed half-way, then rerun the two ways"
submit "$scratch/killed"
logs=$scratch/killed.logs
first_array=$array_id first_merge=$merge_id
journaled=()
for k in 0 1; do
  wait_for 120 "task $k to run and journal 2 rows" is_running_with_rows "${first_array}_$k" \
    "$scratch/killed/shards/$k-of-$shards/journal.tsv" 2
done
for k in 0 1; do
  scancel --signal=KILL "${first_array}_$k"
done
for k in 0 1; do
  wait_for 60 "task $k to be CANCELLED" is_state "${first_array}_$k" CANCELLED
  journaled[k]=$(rows "$scratch/killed/shards/$k-of-$shards/journal.tsv")
  [ "${journaled[k]}" -lt "$share" ] || fail "task $k had journaled all $share runs before the kill"
  echo "  killed task ${first_array}_$k with ${journaled[k]} of its $share runs journaled"
done
# The README's recipe. The first merge job's afterok can no longer be satisfied (checked, and
# the job cancelled, at the end).
# Task 0 keeps its id: requeued (eligible only after two minutes), and started now.
scontrol requeue "${first_array}_0" || fail "scontrol requeue ${first_array}_0 failed"
scontrol update JobId="${first_array}_0" StartTime=now || fail "scontrol update StartTime=now failed"
# Task 1 is submitted again as a new array job, with a merge job after both arrays.
said=$(bash "$repo/scripts/slurm/submit.sh" --tasks 1 --after "$first_array" --cpus-per-task 1 \
  --time 00:10:00 --merge-time 00:10:00 --eodbench "$eodbench" "$campaign" "$scratch/killed" \
  "$shards") || fail "submit.sh --tasks 1 --after $first_array failed: $said"
second_array=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' <<<"$said")
merge_id=$(sed -n 's/^merge job \([0-9]*\):.*/\1/p' <<<"$said")
[ -n "$second_array" ] && [ -n "$merge_id" ] || fail "no job ids in submit.sh's output: $said"
wait_for 300 "both arrays and the new merge job to leave the queue" \
  left_queue "$first_array" "$second_array" "$merge_id"
expect_state() { [ "$(state "$1")" = "$2" ] || fail "job $1 is $(state "$1"), expected $2"; }
expect_state "${first_array}_0" COMPLETED
expect_state "${first_array}_1" CANCELLED
expect_state "${first_array}_2" COMPLETED
expect_state "${first_array}_3" COMPLETED
expect_state "${second_array}_1" COMPLETED
expect_state "$merge_id" COMPLETED
restarts=$(field "${first_array}_0" Restarts)
[ "$restarts" = 1 ] || fail "task 0's restart count is '$restarts', expected 1"
grep -q " restart 1 " "$logs/sweep-${first_array}_0.log" ||
  fail "task 0's log has no attempt with SLURM_RESTART_COUNT=1"
never_satisfied() { [ "$(field "$first_merge" Reason)" = DependencyNeverSatisfied ]; }
wait_for 60 "the first merge job to show Reason=DependencyNeverSatisfied (README.md says so)" \
  never_satisfied
expect_state "$first_merge" PENDING
scancel "$first_merge"
check_resumed "$logs/sweep-${first_array}_0.log" "${journaled[0]}"
echo "  task 0 requeued (restart 1): $said_line"
check_resumed "$logs/sweep-${second_array}_1.log" "${journaled[1]}"
echo "  task 1 submitted again: $said_line"
same_outputs "$scratch/local" "$scratch/killed"

echo "4. a campaign with the example plugin's law in 2 shards, SBATCH_EXPORT=NONE"
t0=$(now)
timeout 300 "$eodbench" --plugin "$plugin" sweep --campaign "$plugin_campaign" \
  --out "$scratch/plugin-local" --jobs 2 >/dev/null || fail "the local sweep with the plugin failed"
echo "  local sweep --jobs 2 with the plugin: $(seconds "$t0" "$(now)") s"
# Sourced by every job (and by submit.sh's pre-flight, outside a job): its environment, to show
# what reached it.
printf '[ -z "$SLURM_JOB_ID" ] || env >"%s/env-$SLURM_JOB_ID.txt"\n' "$scratch" \
  >"$scratch/record_env.sh"
t_submit=$(now)
said=$(SBATCH_EXPORT=NONE EODBENCH_SLURM_TEST_MARKER=at-submission \
  bash "$repo/scripts/slurm/submit.sh" --plugin "$plugin" --setup "$scratch/record_env.sh" \
  --cpus-per-task 1 --time 00:10:00 --merge-time 00:10:00 --eodbench "$eodbench" \
  "$plugin_campaign" "$scratch/plugin" 2) || fail "submit.sh --plugin failed: $said"
echo "$said" | sed 's/^/  submit.sh: /'
array_id=$(sed -n 's/^array job \([0-9]*\):.*/\1/p' <<<"$said")
merge_id=$(sed -n 's/^merge job \([0-9]*\):.*/\1/p' <<<"$said")
[ -n "$array_id" ] && [ -n "$merge_id" ] || fail "no job ids in submit.sh's output"
wait_for 300 "the plugin campaign's array and merge job to complete" finished "$array_id" "$merge_id"
echo "  submit to merged: $(seconds "$t_submit" "$(now)") s"
logs=$scratch/plugin.logs
for log in "$logs/sweep-${array_id}_0.log" "$logs/sweep-${array_id}_1.log" \
  "$logs/merge-$merge_id.log"; do
  grep -q '^eodbench-slurm: .* plugins 1 (SHA-256 checked) start ' "$log" ||
    fail "$log does not say that the job checked its plugin"
done
environments=("$scratch"/env-*.txt)
[ "${#environments[@]}" = 3 ] || fail "expected 3 jobs' environments, found ${#environments[@]}"
for file in "${environments[@]}"; do
  ! grep -q '^EODBENCH_SLURM_TEST_MARKER=' "$file" ||
    fail "$file: the submitting shell's environment reached the job (SBATCH_EXPORT=NONE)"
done
grep -q ',smc-soft,' "$scratch/plugin/runs.csv" || fail "runs.csv has no run of smc-soft"
same_outputs "$scratch/plugin-local" "$scratch/plugin"
echo "PASSED"
