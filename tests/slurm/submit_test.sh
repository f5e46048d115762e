#!/usr/bin/env bash
# scripts/slurm/submit.sh without a cluster: bad input refused with exit 2 and one line, and what
# it hands to sbatch (a stand-in sbatch on PATH records its arguments and answers job ids): the
# plugins with their SHA-256, --sbatch-arg, the pre-flight that refuses before any sbatch call,
# the jobs' scripts refusing a plugin that changed, and the installed bin/eodbench-slurm.
#   tests/slurm/submit_test.sh EODBENCH_BINARY PLUGIN BUILD_DIR
# PLUGIN is the example plugin (examples/my_controller) as the build made it; BUILD_DIR is
# installed (cmake --install) into a temporary prefix.
# Exit 0 passed, 1 failed.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
[ $# -eq 3 ] || { echo "usage: $0 EODBENCH_BINARY PLUGIN BUILD_DIR" >&2; exit 2; }
eodbench=$(realpath "$1")
plugin=$(realpath "$2")
build=$(realpath "$3")
plugin_sha=$(sha256sum <"$plugin" | cut -d ' ' -f 1)
plugin_campaign=$here/slurm_plugin_campaign.json
# Whatever the shell running the test has: the script must behave the same without it.
unset EODBENCH_PLUGIN_PATH EODBENCH_BIN EODBENCH_DATA_DIR EODBENCH_PYTHON
submit=$repo/scripts/slurm/submit.sh
campaign=$here/slurm_campaign.json

scratch=$(mktemp -d /tmp/eodbench_submit_test.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# A stand-in sbatch: call n writes its arguments, one per line, to calls/n and prints job id
# 40 + n, as --parsable does ("id;cluster" for the first call, to test that too).
mkdir "$scratch/bin" "$scratch/calls"
cat >"$scratch/bin/sbatch" <<EOF
#!/usr/bin/env bash
[ -n "\${SBATCH_REFUSE:-}" ] && { echo "sbatch: error: refused for the test" >&2; exit 1; }
n=\$((\$(ls "$scratch/calls" | wc -l) + 1))
printf '%s\n' "\$@" >"$scratch/calls/\$n"
[ "\$n" = 1 ] && echo "41;testcluster" || echo "\$((40 + n))"
EOF
chmod +x "$scratch/bin/sbatch"
# A PATH with the tools submit.sh uses but no sbatch.
mkdir "$scratch/nosbatch"
for tool in bash dirname realpath ls basename cat awk; do
  ln -s "$(command -v "$tool")" "$scratch/nosbatch/$tool"
done

# refused EXPECTED_TEXT ARGS...: exit 2, nothing on stdout, one line on stderr holding the text.
refused() {
  local expected=$1
  shift
  local code=0
  "$@" >"$scratch/stdout" 2>"$scratch/stderr" || code=$?
  local lines
  lines=$(wc -l <"$scratch/stderr")
  if [ "$code" != 2 ] || [ -s "$scratch/stdout" ] || [ "$lines" != 1 ] ||
    ! grep -qF -- "$expected" "$scratch/stderr"; then
    fail "'${*:2}': exit $code, $lines line(s) on stderr: $(cat "$scratch/stderr" "$scratch/stdout")"
  fi
}

out=$scratch/results
run() { PATH=$scratch/bin:$PATH bash "$submit" --eodbench "$eodbench" "$@"; }
refused "N: expected a number of shards" run "$campaign" "$out" 0
refused "N: expected a number of shards" run "$campaign" "$out" four
refused "N: expected a number of shards" run "$campaign" "$out" 04
refused "N: expected a number of shards" run "$campaign" "$out" 100001
refused "expected CAMPAIGN OUTDIR N" run "$campaign" "$out"
refused "CAMPAIGN: $scratch/none.json: no such file" run "$scratch/none.json" "$out" 4
refused "--cpus-per-task: expected 1 to 256" run --cpus-per-task 0 "$campaign" "$out" 4
refused "--tasks: '4' is not inside 0-3" run --tasks 4 "$campaign" "$out" 4
refused "--tasks: expected indices" run --tasks 1,,2 "$campaign" "$out" 4
refused "--after: expected a job id" run --after 12x "$campaign" "$out" 4
refused "--eodbench: $scratch/none: not an executable" run --eodbench "$scratch/none" "$campaign" "$out" 4
refused "unknown option --nodes" run --nodes 2 "$campaign" "$out" 4
refused "--time needs a value" run "$campaign" "$out" 4 --time
refused "--logs: $out/logs must be outside OUTDIR" run --logs "$out/logs" "$campaign" "$out" 4
refused "sbatch not found on PATH" env PATH="$scratch/nosbatch" bash "$submit" \
  --eodbench "$eodbench" "$campaign" "$out" 4
refused "--plugin: $scratch/none.so: no such file" run --plugin "$scratch/none.so" "$campaign" \
  "$out" 4
refused "--plugin: $scratch/none.so: no such file" env EODBENCH_PLUGIN_PATH="$scratch/none.so" \
  PATH="$scratch/bin:$PATH" bash "$submit" --eodbench "$eodbench" "$campaign" "$out" 4
refused "--sbatch-arg: --array=0-9: that option is this script's" run --sbatch-arg --array=0-9 \
  "$campaign" "$out" 4
refused "--sbatch-arg: -d: that option is this script's" run --sbatch-arg -d "$campaign" "$out" 4
refused "--sbatch-arg: expected an sbatch option such as --mem=4G, got 'high'" run --sbatch-arg \
  high "$campaign" "$out" 4

# The pre-flight: the binary the jobs will run refuses, here, before any sbatch call. Each of
# these passes the script's own checks and is caught by `eodbench sweep --check` alone.
printf '{"scenarios": ["../../scenarios/exp2.json"], "controllers": ["pid"], "samples": 2,' \
  >"$scratch/malformed.json"
sed "s|\\.\\./\\.\\./scenarios/|$repo/scenarios/|; s/\"samples\": 8/\"samples\": 8, \"sample\": 3/" \
  "$plugin_campaign" >"$scratch/unknown_key.json"
printf 'not a shared library\n' >"$scratch/not_a_library.so"
mkdir -p "$scratch/other_campaign"
printf '{"campaign": "/elsewhere/c.json", "hash": "0000"}\n' >"$scratch/other_campaign/campaign.json"
refused "pre-flight on this host, nothing submitted: eodbench: error: $scratch/malformed.json" \
  run "$scratch/malformed.json" "$out" 4
refused "unknown_key.json" run --plugin "$plugin" "$scratch/unknown_key.json" "$out" 4
refused "unknown controller 'smc'" run "$plugin_campaign" "$out" 4
refused "$scratch/not_a_library.so" run --plugin "$scratch/not_a_library.so" "$plugin_campaign" \
  "$out" 4
refused "$repo/scripts: --out: expected a new or empty folder" run "$campaign" "$repo/scripts" 4
refused "$scratch/other_campaign: campaign.json: this folder holds the results of" \
  run "$campaign" "$scratch/other_campaign" 4
refused "pre-flight on this host, nothing submitted" run --merge-only "$plugin_campaign" "$out" 4
refused "pre-flight on this host, nothing submitted" run --dry-run "$plugin_campaign" "$out" 4
[ ! -e "$out" ] && [ ! -e "$out.logs" ] && [ -z "$(ls "$scratch/calls")" ] ||
  fail "a refused submission created files or called sbatch"

# A submission: the array job, then the merge job after it, with the flags and environment.
said=$(EODBENCH_SLURM_PARTITION=short EODBENCH_SLURM_TIME=02:00:00 run --cpus-per-task 3 \
  --max-running 2 "$campaign" "$out" 4) || fail "the submission failed: $said"
array_call=$(cat "$scratch/calls/1")
merge_call=$(cat "$scratch/calls/2")
for flag in --parsable --partition=short --array=0-3%2 --requeue --cpus-per-task=3 --time=02:00:00 \
  "--output=$out.logs/sweep-%A_%a.log" "$repo/scripts/slurm/sweep.sbatch" "$eodbench" "$campaign" \
  "$out"; do
  grep -qxF -- "$flag" <<<"$array_call" || fail "the array job was submitted without $flag"
done
for flag in --partition=short --dependency=afterok:41 "$repo/scripts/slurm/merge.sbatch" "$out"; do
  grep -qxF -- "$flag" <<<"$merge_call" || fail "the merge job was submitted without $flag"
done
grep -q '^array job 41: ' <<<"$said" && grep -q '^merge job 42: ' <<<"$said" &&
  grep -q 'squeue -r -j 41,42' <<<"$said" && grep -q 'sacct .*-j 41,42' <<<"$said" ||
  fail "the job ids or the watch lines are missing: $said"
[ -d "$out.logs" ] || fail "the log folder $out.logs was not made"
[ ! -e "$out" ] || fail "the submission (its pre-flight) created $out"

# A rerun of shards 1 and 3 after job 7, and a merge-only submission.
rm -f "$scratch"/calls/*
run --tasks 1,3 --after 7 "$campaign" "$out" 4 >/dev/null || fail "--tasks 1,3 --after 7 failed"
grep -qxF -- --array=1,3 "$scratch/calls/1" || fail "--tasks 1,3 did not become --array=1,3"
grep -qxF -- --dependency=afterok:41,afterany:7 "$scratch/calls/2" ||
  fail "--after 7 did not become afterany:7 on the merge job"
rm -f "$scratch"/calls/*
run --merge-only --after 7 "$campaign" "$out" 4 >/dev/null || fail "--merge-only failed"
[ "$(ls "$scratch/calls")" = 1 ] && grep -qxF -- --dependency=afterany:7 "$scratch/calls/1" &&
  grep -qxF -- "$repo/scripts/slurm/merge.sbatch" "$scratch/calls/1" ||
  fail "--merge-only did not submit exactly the merge job after job 7"

# sbatch refusing: exit 1, its message passed on.
code=0
SBATCH_REFUSE=1 run "$campaign" "$out" 4 >/dev/null 2>"$scratch/stderr" || code=$?
[ "$code" = 1 ] && grep -q 'refused for the test' "$scratch/stderr" ||
  fail "a refused sbatch gave exit $code: $(cat "$scratch/stderr")"

# in_order FILE ARG...: the call recorded in FILE has the arguments ARG... one after another.
in_order() {
  local file=$1
  shift
  local call wanted
  call=$'\037'$(tr '\n' '\037' <"$file")
  wanted=$'\037'$(printf '%s\037' "$@")
  [[ $call == *"$wanted"* ]]
}
# The arguments of the script in call FILE (after the script's path $2), into script_args.
script_args_of() {
  mapfile -t script_args < <(sed -n "\|^$2\$|,\$p" "$1" | tail -n +2)
}

# Plugins, --sbatch-arg and the environment's variables, on both jobs' command lines. The plugin
# is given through a relative symbolic link: recorded as the library's absolute path.
rm -f "$scratch"/calls/*
ln -s "$plugin" "$scratch/linked.so"
said=$(cd "$scratch" && EODBENCH_DATA_DIR=$repo EODBENCH_PYTHON=/usr/bin/python3 \
  PATH=$scratch/bin:$PATH bash "$submit" --eodbench "$eodbench" --plugin linked.so \
  --sbatch-arg --mem=4G --sbatch-arg=--qos=high --sbatch-arg --time=03:00:00 "$plugin_campaign" \
  "$out" 8) || fail "the submission with a plugin failed: $said"
grep -q "^pre-flight: sweep --check: $plugin_campaign: 16 runs; --out $out: a new or empty folder" \
  <<<"$said" || fail "submit.sh did not say what the pre-flight found: $said"
for call in 1 2; do
  script=$([ "$call" = 1 ] && echo sweep || echo merge)
  in_order "$scratch/calls/$call" --time=03:00:00 "$repo/scripts/slurm/$script.sbatch" \
    --env "EODBENCH_DATA_DIR=$repo" --env EODBENCH_PYTHON=/usr/bin/python3 \
    --plugin "$plugin" "$plugin_sha" "$eodbench" ||
    fail "the $script job's call lacks the plugin, its SHA-256 or the variables, in order: $(cat "$scratch/calls/$call")"
  grep -qxF -- --mem=4G "$scratch/calls/$call" && grep -qxF -- --qos=high "$scratch/calls/$call" ||
    fail "--sbatch-arg did not reach the $script job: $(cat "$scratch/calls/$call")"
done
# After the script's own --time, so that sbatch takes it.
in_order "$scratch/calls/1" --time=01:00:00 "--output=$out.logs/sweep-%A_%a.log" --mem=4G \
  --qos=high --time=03:00:00 || fail "--sbatch-arg is not after submit.sh's options"
in_order "$scratch/calls/2" --time=00:30:00 "--output=$out.logs/merge-%j.log" --mem=4G ||
  fail "--sbatch-arg is not after submit.sh's options on the merge job"
# EODBENCH_PLUGIN_PATH at submission counts as --plugin, and is not left to the environment.
rm -f "$scratch"/calls/*
EODBENCH_PLUGIN_PATH=$plugin run "$plugin_campaign" "$out" 8 >/dev/null ||
  fail "a submission with EODBENCH_PLUGIN_PATH failed"
in_order "$scratch/calls/1" --plugin "$plugin" "$plugin_sha" "$eodbench" &&
  in_order "$scratch/calls/2" --plugin "$plugin" "$plugin_sha" "$eodbench" ||
  fail "EODBENCH_PLUGIN_PATH's library is not on the jobs' command lines"

# A job needs nothing from the environment (SBATCH_EXPORT=NONE): shard 0 of 8, run from what
# sbatch was given, with an empty environment but Slurm's variables.
script_args_of "$scratch/calls/1" "$repo/scripts/slurm/sweep.sbatch"
env -i SLURM_ARRAY_TASK_ID=0 SLURM_ARRAY_JOB_ID=41 SLURM_CPUS_PER_TASK=1 \
  bash "$repo/scripts/slurm/sweep.sbatch" "${script_args[@]}" >"$scratch/stdout" 2>"$scratch/stderr" ||
  fail "shard 0 with an empty environment failed: $(cat "$scratch/stderr" "$scratch/stdout")"
grep -q "^eodbench-slurm: shard 0/8 job 41_0 .* plugins 1 (SHA-256 checked) start " \
  "$scratch/stdout" && grep -q "^sweep: $out: 2 runs (0 already done, 2 run now" "$scratch/stdout" &&
  [ -f "$out/shards/0-of-8/complete.json" ] ||
  fail "shard 0 did not run its 2 runs: $(cat "$scratch/stdout" "$scratch/stderr")"
# Submitted again, the pre-flight finds the campaign's folder, and another plugin's refused.
said=$(run --plugin "$plugin" "$plugin_campaign" "$out" 8) || fail "a second submission failed"
grep -q "^pre-flight: sweep --check: .*: 16 runs; --out $out: this campaign's folder" <<<"$said" ||
  fail "the pre-flight did not see the campaign's folder: $said"
cp "$plugin" "$scratch/rebuilt.so"
echo >>"$scratch/rebuilt.so"
rm -f "$scratch"/calls/*
other_inputs="slurm_plugin_campaign.json with other inputs: plugin $scratch/rebuilt.so"
refused "$out: campaign.json: this folder holds the results of $other_inputs" \
  run --plugin "$scratch/rebuilt.so" "$plugin_campaign" "$out" 8
[ -z "$(ls "$scratch/calls")" ] || fail "a refused resubmission called sbatch"

# The plugin changed after submission: every job refuses it before eodbench runs (exit 2, one
# line), and a missing one too.
rm -rf "$out" "$out.logs" "$scratch"/calls/*
cp "$plugin" "$scratch/changed.so"
run --plugin "$scratch/changed.so" "$plugin_campaign" "$out" 8 >/dev/null ||
  fail "the submission with a copy of the plugin failed"
echo >>"$scratch/changed.so"
changed_sha=$(sha256sum <"$scratch/changed.so" | cut -d ' ' -f 1)
script_args_of "$scratch/calls/1" "$repo/scripts/slurm/sweep.sbatch"
sweep_args=("${script_args[@]}")
script_args_of "$scratch/calls/2" "$repo/scripts/slurm/merge.sbatch"
merge_args=("${script_args[@]}")
refused "--plugin $scratch/changed.so: its SHA-256 on $(hostname -s) is $changed_sha, not $plugin_sha as at submission" \
  env -i SLURM_ARRAY_TASK_ID=0 bash "$repo/scripts/slurm/sweep.sbatch" "${sweep_args[@]}"
refused "--plugin $scratch/changed.so: its SHA-256 on $(hostname -s) is $changed_sha" \
  env -i SLURM_JOB_ID=42 bash "$repo/scripts/slurm/merge.sbatch" "${merge_args[@]}"
rm "$scratch/changed.so"
refused "--plugin $scratch/changed.so: no such file on $(hostname -s)" \
  env -i SLURM_ARRAY_TASK_ID=0 bash "$repo/scripts/slurm/sweep.sbatch" "${sweep_args[@]}"
[ ! -e "$out" ] || fail "a job with a changed plugin created $out"

# The default binary: this checkout's build from scripts/slurm/submit.sh (named whether or not it
# is built), and the installed one from an install's bin/eodbench-slurm, run from elsewhere.
said=$(PATH=$scratch/bin:$PATH bash "$submit" --dry-run "$campaign" "$out" 4 2>&1) || true
grep -qF -- "$repo/build/bench/eodbench" <<<"$said" ||
  fail "scripts/slurm/submit.sh's default binary is not $repo/build/bench/eodbench: $said"
cmake --install "$build" --prefix "$scratch/installed" >"$scratch/install.log" 2>&1 ||
  fail "cmake --install failed: $(tail -n 5 "$scratch/install.log")"
installed=$scratch/installed
for file in bin/eodbench bin/eodbench-slurm share/eodbench/slurm/submit.sh \
  share/eodbench/slurm/sweep.sbatch share/eodbench/slurm/merge.sbatch; do
  [ -x "$installed/$file" ] || fail "the install has no executable $file"
done
"$installed/bin/eodbench-slurm" --help | grep -qF -- "default: $installed/bin/eodbench" ||
  fail "eodbench-slurm --help does not name the installed binary as the default"
rm -rf "$out" "$out.logs" "$scratch"/calls/*
said=$(cd / && PATH=$scratch/bin:$PATH "$installed/bin/eodbench-slurm" --plugin "$plugin" \
  "$plugin_campaign" "$out" 8) || fail "the installed eodbench-slurm failed: $said"
in_order "$scratch/calls/1" "$installed/share/eodbench/slurm/sweep.sbatch" --plugin "$plugin" \
  "$plugin_sha" "$installed/bin/eodbench" "$plugin_campaign" "$out" 8 &&
  in_order "$scratch/calls/2" "$installed/share/eodbench/slurm/merge.sbatch" --plugin "$plugin" \
    "$plugin_sha" "$installed/bin/eodbench" "$out" ||
  fail "the installed eodbench-slurm did not submit the installed scripts and binary: $(cat "$scratch"/calls/*)"
grep -q "eodbench-slurm --tasks K --after 41" <<<"$said" ||
  fail "the installed eodbench-slurm's rerun line does not name eodbench-slurm: $said"

[ "$failures" = 0 ] || exit 1
echo "PASSED"
