#!/usr/bin/env bash
# One shard of a campaign: array task K runs `eodbench sweep --shard K/N` into the shared
# results folder, on as many threads as the task has CPUs. scripts/slurm/submit.sh submits it
# (its flags override the #SBATCH defaults below); by hand:
#   sbatch --array=0-(N-1) scripts/slurm/sweep.sbatch [OPTIONS] EODBENCH CAMPAIGN OUTDIR N
# EODBENCH, CAMPAIGN and OUTDIR are absolute paths on a file system every node sees. OPTIONS,
# the same for merge.sbatch:
#   --env NAME=VALUE     exported first (submit.sh passes EODBENCH_DATA_DIR and EODBENCH_PYTHON
#                        as they were when it ran); repeatable
#   --setup FILE         a shell file sourced next (module load ..., a venv for the figures)
#   --plugin LIB SHA256  a controller plugin (absolute path) that eodbench loads, once its bytes
#                        are checked to have this SHA-256 (submit.sh's, at submission): another
#                        one is exit 2 before anything runs; repeatable, loaded in order
#   --check              instead of the shard: `eodbench sweep --check` (any host, no Slurm):
#                        submit.sh's pre-flight, before it submits anything
# The job needs nothing from the environment it starts in (SBATCH_EXPORT=NONE works):
# EODBENCH_PLUGIN_PATH, if the setup file or the environment has it, is ignored; plugins are
# the --plugin ones.
# A task that is killed, requeued or submitted again resumes its shard from its journal
# (campaigns/README.md); a shard already complete returns at once.
#SBATCH --job-name=eodbench-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=01:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
PATH=${PATH:-/usr/local/bin:/usr/bin:/bin}

# ---- The same in sweep.sbatch and merge.sbatch (Slurm runs a copy of the script, which
# cannot source a file beside it).
usage() {
  echo "$script: usage: sbatch${array:+ $array} $script [--env NAME=VALUE]... [--setup FILE]" \
    "[--plugin LIB SHA256]...${check_flag:+ [--check]} $operands" >&2
  exit 2
}
# Exports, sources, checks the plugins, and leaves `eodbench --plugin ...` in eodbench_command
# and the operands in operands_given.
job_setup() {
  local setup="" plugins=()
  while [ $# -gt 0 ]; do
    case $1 in
      --env)
        [ $# -ge 2 ] && [[ $2 =~ ^[A-Za-z_][A-Za-z0-9_]*= ]] || usage
        export "${2?}"
        shift 2 ;;
      --setup) [ $# -ge 2 ] || usage; setup=$2; shift 2 ;;
      --plugin) [ $# -ge 3 ] || usage; plugins+=("$2" "$3"); shift 3 ;;
      --check) [ -n "$check_flag" ] || usage; check=1; shift ;;
      --) shift; break ;;
      -*) usage ;;
      *) break ;;
    esac
  done
  operands_given=("$@")
  [ "${#operands_given[@]}" = "$operand_count" ] || usage
  if [ -n "$setup" ]; then
    # Module systems' shell functions do not all survive -e and -u.
    set +eu
    # shellcheck disable=SC1090
    source "$setup"
    set -eu
  fi
  unset EODBENCH_PLUGIN_PATH
  local host k library expected actual
  host=$(hostname -s 2>/dev/null || uname -n)
  eodbench_command=("${operands_given[0]}")
  for ((k = 0; k < ${#plugins[@]}; k += 2)); do
    library=${plugins[k]} expected=${plugins[k + 1]}
    if [ ! -f "$library" ]; then
      echo "$script: --plugin $library: no such file on $host (every node must see the path" \
        "submit.sh recorded)" >&2
      exit 2
    fi
    actual=$(sha256sum <"$library" | cut -d ' ' -f 1)
    if [ "$actual" != "$expected" ]; then
      echo "$script: --plugin $library: its SHA-256 on $host is $actual, not $expected as at" \
        "submission: the library changed since (rebuilt?); put it back, or submit again" >&2
      exit 2
    fi
    eodbench_command+=(--plugin "$library")
  done
}
# ----

script=sweep.sbatch array="--array=0-(N-1)" check_flag=1 check=0
operands="EODBENCH CAMPAIGN OUTDIR N" operand_count=4
job_setup "$@"
campaign=${operands_given[1]} out=${operands_given[2]} shards=${operands_given[3]}
if [ "$check" = 1 ]; then
  exec "${eodbench_command[@]}" sweep --check --campaign "$campaign" --out "$out"
fi
[ -n "${SLURM_ARRAY_TASK_ID:-}" ] || usage
# One line per attempt (the log is appended to across requeues): which shard, where, when.
echo "eodbench-slurm: shard ${SLURM_ARRAY_TASK_ID}/${shards} job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}" \
  "restart ${SLURM_RESTART_COUNT:-0} node $(hostname -s) cpus ${SLURM_CPUS_PER_TASK:-1}" \
  "plugins $(((${#eodbench_command[@]} - 1) / 2)) (SHA-256 checked) start $(date +%s.%N)"
exec "${eodbench_command[@]}" sweep --campaign "$campaign" --out "$out" \
  --shard "${SLURM_ARRAY_TASK_ID}/${shards}" --jobs "${SLURM_CPUS_PER_TASK:-1}"
