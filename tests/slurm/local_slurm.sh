# shellcheck shell=bash
# A one-node Slurm cluster for the tests, from Debian's slurm-wlm and munge, as root.
# Source it, then:
#   local_slurm_available || exit 77   # says why not on stderr: not root, packages missing
#   local_slurm_start                  # munged, slurmctld, slurmd; waits for the node to be idle
#   ...sbatch, squeue, scontrol: SLURM_CONF points at the cluster's configuration
# Everything lives in one temporary folder ($LOCAL_SLURM_DIR): the munge key and socket, the
# generated slurm.conf, the state, spool and log files. A trap on EXIT stops every daemon it
# started, by the PID it started it with, and removes the folder, whether the test passed or not
# (set LOCAL_SLURM_KEEP=1 to keep the folder for a look at the logs).
# The daemons run in the foreground (-F, -D) as children of the test's shell, so their PIDs
# are known without pid files, and they use their own ports, key and socket: nothing of a
# system Slurm or munge is touched.

LOCAL_SLURM_DIR=""
LOCAL_SLURM_PIDS=()
LOCAL_SLURM_MUNGED_PID=""
LOCAL_SLURM_CTLD_PID=""
LOCAL_SLURM_SLURMD_PID=""

local_slurm_log() { echo "local_slurm: $*" >&2; }

# Whether a local cluster can be started here; the reason on stderr when not.
local_slurm_available() {
  if [ "$(id -u)" -ne 0 ]; then
    local_slurm_log "not root: slurmd and slurmctld need root for a one-node cluster"
    return 1
  fi
  # The daemons are in /usr/sbin, which a non-login shell's PATH may lack.
  case ":$PATH:" in *:/usr/sbin:*) ;; *) PATH=$PATH:/usr/sbin ;; esac
  local tool
  for tool in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo; do
    if ! command -v "$tool" >/dev/null 2>&1; then
      local_slurm_log "$tool not found: install Debian's slurm-wlm and munge (scripts/setup.sh does)"
      return 1
    fi
  done
  return 0
}

# A TCP port nothing listens on (nothing answers a connection on 127.0.0.1).
local_slurm_free_port() {
  local port _
  for _ in $(seq 50); do
    port=$((20000 + RANDOM % 30000))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return 0
    fi
  done
  return 1
}

# PIDs of every descendant of PID $1 (children first found, then theirs).
local_slurm_descendants() {
  local child
  for child in $(pgrep -P "$1" 2>/dev/null); do
    echo "$child"
    local_slurm_descendants "$child"
  done
}

# Stops what local_slurm_start started: first the jobs (scancel, and a bounded wait for them
# to leave the queue), then anything left under slurmd (a job step that did not end), then the
# daemons newest first by PID: SIGTERM, and SIGKILL after 10 s. Removes the folder.
local_slurm_stop() {
  local pid k left
  if [ -n "$LOCAL_SLURM_CTLD_PID" ] && kill -0 "$LOCAL_SLURM_CTLD_PID" 2>/dev/null; then
    left=$(squeue --noheader --format=%A 2>/dev/null | sort -u)
    if [ -n "$left" ]; then
      # shellcheck disable=SC2086
      scancel $left 2>/dev/null || true
      for k in $(seq 100); do
        [ -z "$(squeue --noheader --format=%A 2>/dev/null)" ] && break
        sleep 0.2
      done
    fi
  fi
  if [ -n "$LOCAL_SLURM_SLURMD_PID" ]; then
    for pid in $(local_slurm_descendants "$LOCAL_SLURM_SLURMD_PID"); do
      local_slurm_log "killing PID $pid, left under slurmd: $(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null)"
      kill -KILL "$pid" 2>/dev/null || true
    done
  fi
  for ((k = ${#LOCAL_SLURM_PIDS[@]} - 1; k >= 0; k--)); do
    pid=${LOCAL_SLURM_PIDS[k]}
    kill -TERM "$pid" 2>/dev/null || continue
    for left in $(seq 100); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
      local_slurm_log "PID $pid did not stop on SIGTERM: SIGKILL"
      kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true
  done
  LOCAL_SLURM_PIDS=()
  # A daemon that forked away from the PID it was started with would still name the folder.
  if [ -n "$LOCAL_SLURM_DIR" ]; then
    for pid in $(pgrep -f -- "$LOCAL_SLURM_DIR/" 2>/dev/null); do
      local_slurm_log "killing PID $pid, still running: $(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null)"
      kill -KILL "$pid" 2>/dev/null || true
    done
  fi
  LOCAL_SLURM_CTLD_PID=""
  LOCAL_SLURM_SLURMD_PID=""
  if [ -n "$LOCAL_SLURM_DIR" ] && [ -d "$LOCAL_SLURM_DIR" ]; then
    if [ "${LOCAL_SLURM_KEEP:-0}" = 1 ]; then
      local_slurm_log "kept $LOCAL_SLURM_DIR"
    else
      rm -rf "$LOCAL_SLURM_DIR"
    fi
  fi
  LOCAL_SLURM_DIR=""
}

# Redefine to clean up after the test too; the EXIT trap runs it after local_slurm_stop.
local_slurm_exit_hook() { :; }

# Starts a daemon in the background and records its PID in LOCAL_SLURM_PIDS and in $1.
local_slurm_spawn() {
  local var=$1
  shift
  "$@" >>"$LOCAL_SLURM_DIR/$1.out" 2>&1 </dev/null &
  LOCAL_SLURM_PIDS+=($!)
  printf -v "$var" '%s' "$!"
}

# Prints the tail of every log of the cluster (for a test that failed).
local_slurm_dump_logs() {
  local log
  for log in "$LOCAL_SLURM_DIR"/*.log "$LOCAL_SLURM_DIR"/*.out; do
    [ -f "$log" ] || continue
    echo "----- $log (last 20 lines)" >&2
    tail -n 20 "$log" >&2
  done
}

# Starts munged, slurmctld and slurmd with a generated configuration, and waits (bounded, 60 s)
# until sinfo shows the node idle. Exports SLURM_CONF. Returns 1 (logs on stderr) on failure.
local_slurm_start() {
  LOCAL_SLURM_DIR=$(mktemp -d /tmp/eodbench_local_slurm.XXXXXX)
  chmod 700 "$LOCAL_SLURM_DIR"
  trap 'local_slurm_stop; local_slurm_exit_hook' EXIT
  trap 'exit 130' INT
  trap 'exit 143' TERM
  local dir=$LOCAL_SLURM_DIR
  local node cpus ctld_port slurmd_port
  node=$(hostname -s)
  cpus=$(nproc)
  ctld_port=$(local_slurm_free_port) || { local_slurm_log "no free port"; return 1; }
  slurmd_port=$(local_slurm_free_port) || { local_slurm_log "no free port"; return 1; }
  while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(local_slurm_free_port); done
  mkdir -p "$dir/state" "$dir/spool"

  # munge: its own key and socket, so a system munged (if any) is neither used nor disturbed.
  dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge.key"
  local_slurm_spawn LOCAL_SLURM_MUNGED_PID munged --foreground --force --socket="$dir/munge.socket" \
    --key-file="$dir/munge.key" --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" \
    --seed-file="$dir/munged.seed"

  cat >"$dir/slurm.conf" <<EOF
# Generated by tests/slurm/local_slurm.sh: a one-node cluster in $dir.
ClusterName=eodbench-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
JobRequeue=1
ReturnToService=2
MinJobAge=3600
# Schedule on every 1 s tick of slurmctld after an event (a job ending frees its CPU, satisfies a
# dependency), not at most every 3 s (the default): the tests' jobs take seconds.
SchedulerParameters=batch_sched_delay=0
MailProg=/bin/true
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$dir/slurm.conf"

  local k
  for k in $(seq 100); do
    [ -S "$dir/munge.socket" ] || ! kill -0 "$LOCAL_SLURM_MUNGED_PID" 2>/dev/null && break
    sleep 0.1
  done
  if [ ! -S "$dir/munge.socket" ]; then
    local_slurm_log "munged did not create its socket in 10 s, or exited"
    local_slurm_dump_logs
    return 1
  fi
  local_slurm_spawn LOCAL_SLURM_CTLD_PID slurmctld -D -f "$SLURM_CONF"
  local_slurm_spawn LOCAL_SLURM_SLURMD_PID slurmd -D -f "$SLURM_CONF" -N "$node"

  local state=""
  for k in $(seq 600); do
    state=$(sinfo --noheader --nodes="$node" --format=%T 2>/dev/null | head -n 1)
    [ "$state" = idle ] && return 0
    sleep 0.1
  done
  local_slurm_log "the node is not idle after 60 s (sinfo: '${state:-no answer}')"
  local_slurm_dump_logs
  return 1
}
