#!/usr/bin/env bash
# Submits a campaign to Slurm as a job array of N shards and a merge job that runs once every
# shard has succeeded (README.md, "Running on a cluster (Slurm)").
#   scripts/slurm/submit.sh [options] CAMPAIGN OUTDIR N     (from a checkout)
#   eodbench-slurm [options] CAMPAIGN OUTDIR N              (installed: bin/eodbench-slurm)
# Array task K runs `eodbench [--plugin LIB]... sweep --campaign CAMPAIGN --out OUTDIR --shard K/N
# --jobs C` (sweep.sbatch, C = the task's CPUs); the merge job runs `eodbench [--plugin LIB]...
# merge --out OUTDIR` (merge.sbatch). Everything the jobs need is on their command lines: the
# absolute paths, each plugin with the SHA-256 it had here (checked on the node before it runs),
# and EODBENCH_DATA_DIR and EODBENCH_PYTHON if set here, so SBATCH_EXPORT=NONE works.
# Before any sbatch call, a pre-flight runs sweep.sbatch --check on this host: the binary the
# jobs will run loads the plugins and the campaign and checks OUTDIR (`eodbench sweep --check`);
# if it refuses, nothing is submitted and this exits 2 with its message.
# A task killed, requeued or submitted again resumes its shard.
# Slurm marks the merge job's afterok dependency failed for good once any task has failed, even
# if the task is rerun: after a failure, cancel that merge job and submit another (--tasks with
# --after, or --merge-only; README.md says how).
# Exit codes: 0 submitted, 1 sbatch refused, 2 bad input (one line saying what).
# bin/eodbench-slurm runs this with a first argument `--installed BIN`: the default --eodbench
# is then the installed binary BIN, and the messages say eodbench-slurm.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
prog=scripts/slurm/submit.sh
default_eodbench=$repo/build/bench/eodbench
if [ "${1:-}" = --installed ] && [ $# -ge 2 ]; then
  prog=eodbench-slurm default_eodbench=$2
  shift 2
fi

usage() {
  cat <<EOF
usage: $prog [options] CAMPAIGN OUTDIR N
  CAMPAIGN               campaign JSON (campaigns/README.md)
  OUTDIR                 results folder, on a file system every node sees
  N                      number of shards = array tasks, 1 ... 100000
options (each with the environment variable that sets it when the flag is not given):
  --partition P          EODBENCH_SLURM_PARTITION   default: the cluster's default partition
  --time T               EODBENCH_SLURM_TIME        per shard task, default 01:00:00
  --cpus-per-task C      EODBENCH_SLURM_CPUS        threads per shard, default 4
  --merge-time T         EODBENCH_SLURM_MERGE_TIME  default 00:30:00
  --account A            EODBENCH_SLURM_ACCOUNT     default: none given
  --max-running M        EODBENCH_SLURM_MAX_RUNNING at most M shards at once (--array=...%M)
  --tasks LIST           which shards to (re)submit, e.g. 3,7-9; default 0-(N-1)
  --after JOB            the merge job also waits for job JOB (e.g. the first array) to end
  --merge-only           submit only the merge job (after --after's job, if given)
  --eodbench PATH        EODBENCH_BIN               default: $default_eodbench
  --plugin LIB           EODBENCH_PLUGIN_PATH       a controller plugin every job loads, its
                                                    SHA-256 checked on the node; repeatable
                                                    (the variable's, a:b, come first)
  --sbatch-arg ARG       an option for every sbatch call, e.g. --mem=4G, --qos=high,
                         --constraint=avx2, --export=NONE; repeatable; given after this
                         script's own, so it wins over them (sbatch takes the last)
  --setup FILE           EODBENCH_SLURM_SETUP       sourced by every job first (module load ...)
  --logs DIR             EODBENCH_SLURM_LOGS        default: OUTDIR.logs
  --dry-run              print the sbatch commands instead of running them
Before any sbatch call (and with --dry-run), the jobs' binary loads the plugins and the campaign
and checks OUTDIR here (sweep.sbatch --check: eodbench sweep --check); if it refuses, nothing is
submitted (exit 2, its message).
EOF
}

fail() {
  echo "$prog: $*" >&2
  exit 2
}

partition=${EODBENCH_SLURM_PARTITION:-}
time_limit=${EODBENCH_SLURM_TIME:-01:00:00}
cpus=${EODBENCH_SLURM_CPUS:-4}
merge_time=${EODBENCH_SLURM_MERGE_TIME:-00:30:00}
account=${EODBENCH_SLURM_ACCOUNT:-}
max_running=${EODBENCH_SLURM_MAX_RUNNING:-}
eodbench=${EODBENCH_BIN:-$default_eodbench}
setup=${EODBENCH_SLURM_SETUP:-}
logs=${EODBENCH_SLURM_LOGS:-}
plugins=()
IFS=: read -r -a plugins <<<"${EODBENCH_PLUGIN_PATH:-}"
sbatch_args=()
tasks=""
after=""
merge_only=0
dry_run=0
positional=()
while [ $# -gt 0 ]; do
  case $1 in
    -h | --help) usage; exit 0 ;;
    --dry-run) dry_run=1; shift ;;
    --merge-only) merge_only=1; shift ;;
    --partition | --time | --cpus-per-task | --merge-time | --account | --max-running | --tasks | \
      --after | --eodbench | --setup | --logs | --plugin | --sbatch-arg)
      [ $# -ge 2 ] || fail "$1 needs a value"
      case $1 in
        --partition) partition=$2 ;;
        --time) time_limit=$2 ;;
        --cpus-per-task) cpus=$2 ;;
        --merge-time) merge_time=$2 ;;
        --account) account=$2 ;;
        --max-running) max_running=$2 ;;
        --tasks) tasks=$2 ;;
        --after) after=$2 ;;
        --eodbench) eodbench=$2 ;;
        --setup) setup=$2 ;;
        --logs) logs=$2 ;;
        --plugin) plugins+=("$2") ;;
        --sbatch-arg) sbatch_args+=("$2") ;;
      esac
      shift 2 ;;
    --*=*) set -- "${1%%=*}" "${1#*=}" "${@:2}" ;;
    -*) fail "unknown option $1 (--help lists them)" ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -eq 3 ] ||
  fail "expected CAMPAIGN OUTDIR N, got ${#positional[@]} arguments (--help for usage)"
campaign=${positional[0]} out=${positional[1]} shards=${positional[2]}

# Numbers: plain decimal integers in range (no signs, no leading zeros to be read as octal).
is_count() { [[ $1 =~ ^[1-9][0-9]*$ ]] && [ ${#1} -le 6 ]; }
is_count "$shards" && [ "$shards" -le 100000 ] ||
  fail "N: expected a number of shards from 1 to 100000, got '$shards'"
is_count "$cpus" && [ "$cpus" -le 256 ] ||
  fail "--cpus-per-task: expected 1 to 256, got '$cpus'"
[ -z "$max_running" ] || is_count "$max_running" ||
  fail "--max-running: expected a positive number, got '$max_running'"
[ -z "$after" ] || [[ $after =~ ^[1-9][0-9]*$ ]] ||
  fail "--after: expected a job id (the array job's number), got '$after'"
[ -f "$campaign" ] || fail "CAMPAIGN: $campaign: no such file"
[ -x "$eodbench" ] && [ -f "$eodbench" ] ||
  fail "--eodbench: $eodbench: not an executable file (build it, or give its path)"
[ -z "$setup" ] || [ -f "$setup" ] || fail "--setup: $setup: no such file"
for library in "${plugins[@]}"; do
  [ -z "$library" ] || [ -f "$library" ] || fail "--plugin: $library: no such file"
done
# What sbatch must take from this script alone: the array, the dependency, the logs, the job id.
for arg in "${sbatch_args[@]}"; do
  case $arg in
    --array* | -a* | --dependency* | -d* | --output* | -o* | --open-mode* | --parsable* | \
      --wrap*)
      fail "--sbatch-arg: $arg: that option is this script's to set (--tasks, --max-running," \
        "--after and --logs choose it)" ;;
    -?*) ;;
    *) fail "--sbatch-arg: expected an sbatch option such as --mem=4G, got '$arg'" ;;
  esac
done
[ "$dry_run" = 1 ] || command -v sbatch >/dev/null 2>&1 ||
  fail "sbatch not found on PATH: run this on a Slurm login node"

# --tasks: comma-separated indices and ranges, each inside 0 ... N-1.
if [ -z "$tasks" ]; then
  tasks="0-$((shards - 1))"
else
  IFS=, read -r -a items <<<"$tasks"
  [ ${#items[@]} -gt 0 ] || fail "--tasks: expected indices like 3,7-9, got '$tasks'"
  for item in "${items[@]}"; do
    [[ $item =~ ^(0|[1-9][0-9]{0,5})(-(0|[1-9][0-9]{0,5}))?$ ]] ||
      fail "--tasks: expected indices like 3,7-9, got '$item'"
    first=${BASH_REMATCH[1]} last=${BASH_REMATCH[3]:-${BASH_REMATCH[1]}}
    [ "$first" -le "$last" ] && [ "$last" -lt "$shards" ] ||
      fail "--tasks: '$item' is not inside 0-$((shards - 1))"
  done
fi

# Array indices must stay below the cluster's MaxArraySize (1001 unless the admins raised it).
max_array=$(scontrol show config 2>/dev/null | awk '$1 == "MaxArraySize" { print $3 }') || true
if [[ $max_array =~ ^[0-9]+$ ]] && [ "$shards" -gt "$max_array" ]; then
  fail "N: $shards shards need array indices up to $((shards - 1)); this cluster's MaxArraySize is $max_array"
fi

# Absolute paths: the jobs start in other folders, on other nodes.
campaign=$(realpath "$campaign")
eodbench=$(realpath "$eodbench")
[ -z "$setup" ] || setup=$(realpath "$setup")
out=$(realpath -m "$out")
logs=$(realpath -m "${logs:-$out.logs}")
[ "$logs" != "$out" ] && [[ $logs != "$out"/* ]] ||
  fail "--logs: $logs must be outside OUTDIR (the sweep keeps OUTDIR to itself)"

# The jobs' options (sweep.sbatch's and merge.sbatch's): what they would otherwise take from this
# shell's environment, the setup file, and each plugin with its SHA-256 now.
job_options=()
[ -z "${EODBENCH_DATA_DIR:-}" ] ||
  job_options+=(--env "EODBENCH_DATA_DIR=$(realpath -m "$EODBENCH_DATA_DIR")")
[ -z "${EODBENCH_PYTHON:-}" ] || job_options+=(--env "EODBENCH_PYTHON=$EODBENCH_PYTHON")
[ -z "$setup" ] || job_options+=(--setup "$setup")
for library in "${plugins[@]}"; do
  [ -n "$library" ] || continue
  library=$(realpath "$library")
  job_options+=(--plugin "$library" "$(sha256sum <"$library" | cut -d ' ' -f 1)")
done

# The pre-flight: the array task's script in check mode, here, with the jobs' options.
# It refusing (a campaign that does not load, a plugin missing or not loadable, a law the
# campaign needs that no plugin gives, an OUTDIR that is another campaign's) is the end: nothing
# is submitted, and its message is this script's.
checked=$(bash "$here/sweep.sbatch" --check "${job_options[@]}" "$eodbench" "$campaign" "$out" \
  "$shards" 2>&1) || fail "pre-flight on this host, nothing submitted: ${checked:-no message}"

common=()
[ -z "$partition" ] || common+=(--partition="$partition")
[ -z "$account" ] || common+=(--account="$account")
name=$(basename "$campaign" .json)
array_spec="$tasks${max_running:+%$max_running}"
# --sbatch-arg options last: sbatch takes the last of an option given twice.
sweep_command=(sbatch --parsable "${common[@]}" --job-name="eodbench-$name" --array="$array_spec"
  --requeue --open-mode=append --ntasks=1 --cpus-per-task="$cpus" --time="$time_limit"
  --output="$logs/sweep-%A_%a.log" "${sbatch_args[@]}" "$here/sweep.sbatch" "${job_options[@]}"
  "$eodbench" "$campaign" "$out" "$shards")
merge_command=(sbatch --parsable "${common[@]}" --job-name="eodbench-$name-merge" --ntasks=1
  --cpus-per-task=1 --time="$merge_time" --output="$logs/merge-%j.log" "${sbatch_args[@]}"
  "$here/merge.sbatch" "${job_options[@]}" "$eodbench" "$out")

# The merge command, after the array job $1 (none with --merge-only) and --after's job.
merge_after() {
  local dependency=${1:+afterok:$1}
  [ -z "$after" ] || dependency=${dependency:+$dependency,}afterany:$after
  merge=("${merge_command[@]:0:2}" ${dependency:+"--dependency=$dependency"} "${merge_command[@]:2}")
}
if [ "$dry_run" = 1 ]; then
  sed 's/^/# pre-flight: /' <<<"$checked"
  if [ "$merge_only" = 1 ]; then
    merge_after ""
  else
    printf '%q ' "${sweep_command[@]}"
    echo
    merge_after ARRAY_JOB
  fi
  printf '%q ' "${merge[@]}"
  echo
  exit 0
fi

mkdir -p "$logs"
if [ "$merge_only" = 1 ]; then
  array_id=""
else
  array_id=$("${sweep_command[@]}") || { echo "$prog: sbatch refused the array job" >&2; exit 1; }
  array_id=${array_id%%;*}  # --parsable prints "id" or "id;cluster"
fi
merge_after "$array_id"
merge_id=$("${merge[@]}") || {
  echo "$prog: sbatch refused the merge job${array_id:+; the array job $array_id is queued}" >&2
  exit 1
}
merge_id=${merge_id%%;*}

options_again=$(printf ' %q' "$campaign" "$out" "$shards")
sed 's/^/pre-flight: /' <<<"$checked"
if [ -n "$array_id" ]; then
  echo "array job $array_id: shards $tasks of $shards of $name into $out"
  echo "merge job $merge_id: runs when every task of $array_id has succeeded${after:+ and job $after has ended}"
  echo "logs:  $logs/sweep-${array_id}_K.log (one per shard), $logs/merge-$merge_id.log"
  echo "watch: squeue -r -j $array_id,$merge_id"
  echo "       sacct -X -D -j $array_id,$merge_id --format=JobID,JobName%24,State,ExitCode,Submit,Start,Elapsed"
  echo "if task K fails: scancel $merge_id; $prog --tasks K --after $array_id [same options]$options_again"
else
  echo "merge job $merge_id: merges $out${after:+ when job $after has ended}"
  echo "logs:  $logs/merge-$merge_id.log"
  echo "watch: squeue -j $merge_id"
fi
