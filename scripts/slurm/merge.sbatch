#!/usr/bin/env bash
# Combines a campaign's shards into runs.csv, the summary and the figures once every array task
# has succeeded. scripts/slurm/submit.sh submits it with --dependency=afterok:<array job>; by
# hand:
#   sbatch --dependency=afterok:ARRAY_JOB scripts/slurm/merge.sbatch [OPTIONS] EODBENCH OUTDIR
# OPTIONS are sweep.sbatch's (--env, --setup, --plugin LIB SHA256), with the same plugins as the
# shards: the merge reads the campaign again, and its controllers must be known.
# Refuses (exit 2, naming the shard) if a shard is missing or partial: rerun that task first.
#SBATCH --job-name=eodbench-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=00:30:00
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

script=merge.sbatch array="" check_flag="" check=0
operands="EODBENCH OUTDIR" operand_count=2
job_setup "$@"
out=${operands_given[1]}
echo "eodbench-slurm: merge job ${SLURM_JOB_ID:-?} node $(hostname -s)" \
  "plugins $(((${#eodbench_command[@]} - 1) / 2)) (SHA-256 checked) start $(date +%s.%N)"
exec "${eodbench_command[@]}" merge --out "$out"
