#!/usr/bin/env bash
# A one-node Slurm cluster on localhost, for trying hexbench's job arrays on one machine (and for
# the Slurm test). Needs Debian's slurm-wlm and munge, and root (munged runs as user munge,
# slurmctld and slurmd as root).
#
#   tests/slurm/cluster.sh start DIR   config, state, logs and pid files in DIR; waits (at most
#                                      60 s) until the node is idle, then prints the line to
#                                      export SLURM_CONF for sbatch, squeue and sinfo
#   tests/slurm/cluster.sh stop DIR    stops the three daemons by their pid files (SIGTERM, then
#                                      SIGKILL after 10 s)
#
# Nothing outside DIR is touched except /etc/munge/munge.key, made (owned by munge, mode 400)
# only when it does not exist; munged's socket and pid go to DIR too. Stopping checks that each
# pid is still the daemon's (/proc/PID/comm) before signalling it.
set -euo pipefail

command=${1:-}
dir=${2:-}
if [ -z "$command" ] || [ -z "$dir" ]; then
  sed -n '2,14p' "$0" >&2
  exit 2
fi
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

# The pid in FILE when that process is alive and is the daemon NAME (a stale file's pid may have
# been given to another process since), else nothing.
live_pid() {  # live_pid FILE NAME
  local file=$1 name=$2 pid
  [ -f "$file" ] || return 0
  pid=$(cat "$file" 2>/dev/null || true)
  case "$pid" in '' | *[!0-9]*) return 0 ;; esac
  [ "$(cat "/proc/$pid/comm" 2>/dev/null || true)" = "$name" ] && echo "$pid"
  return 0
}

stop_pid_file() {  # stop_pid_file FILE NAME
  local file=$1 name=$2
  [ -f "$file" ] || return 0
  local pid
  pid=$(live_pid "$file" "$name")
  if [ -n "$pid" ]; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 1 100); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    if kill -0 "$pid" 2>/dev/null; then
      echo "cluster.sh: $name ($pid) did not stop in 10 s; killing it" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  fi
  rm -f "$file"
}

case "$command" in
  start)
    if [ "$(id -u)" -ne 0 ]; then
      echo "cluster.sh: the one-node cluster runs its daemons as root; run this as root" >&2
      exit 2
    fi
    for program in munged slurmctld slurmd sinfo; do
      command -v "$program" >/dev/null || { echo "cluster.sh: $program not found: install slurm-wlm and munge" >&2; exit 2; }
    done
    for daemon in munged slurmctld slurmd; do
      file="$dir/$daemon.pid"
      [ "$daemon" = munged ] && file="$dir/munge/munged.pid"
      if [ -n "$(live_pid "$file" "$daemon")" ]; then
        echo "cluster.sh: a cluster from $dir is running already ($daemon); stop it first: $0 stop $dir" >&2
        exit 2
      fi
    done
    # Slurm's ports must be free: a daemon that cannot bind them fails in the background, and
    # sinfo might then see another cluster's node.
    if command -v ss >/dev/null && ss -ltn 2>/dev/null | grep -qE ':(6817|6818)\b'; then
      echo "cluster.sh: Slurm's ports 6817 and 6818 are in use (another cluster?); stop it first" >&2
      exit 2
    fi
    # Whatever fails from here stops what was started.
    trap '"$0" stop "$dir" >/dev/null 2>&1 || true' ERR
    mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/munge"
    # munge: a key if there is none (made unreadable to others from the start), then munged as
    # user munge with its socket in DIR. An existing key is left as it is.
    if [ ! -f /etc/munge/munge.key ]; then
      mkdir -p /etc/munge
      (umask 077 && dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none)
      chown munge:munge /etc/munge /etc/munge/munge.key
      chmod 700 /etc/munge
      chmod 400 /etc/munge/munge.key
    fi
    chown munge:munge "$dir/munge"
    chmod 700 "$dir/munge"
    if ! runuser -u munge -- test -w "$dir/munge"; then
      echo "cluster.sh: user munge cannot reach $dir/munge: make $dir and every folder above it searchable (chmod o+x)" >&2
      exit 2
    fi
    socket="$dir/munge/munge.socket"
    runuser -u munge -- munged --socket="$socket" --pid-file="$dir/munge/munged.pid" \
      --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" --force
    cpus=$(nproc)
    cat > "$dir/slurm.conf" <<EOF
ClusterName=hexbench
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CryptoType=crypto/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
SchedulerType=sched/backfill
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
    export SLURM_CONF="$dir/slurm.conf"
    slurmctld -f "$SLURM_CONF"
    slurmd -f "$SLURM_CONF" -N localhost
    # Bounded wait for the node to come up idle.
    for _ in $(seq 1 120); do
      state=$(sinfo -h -N -o '%t' 2>/dev/null | head -n 1 || true)
      if [ "$state" = "idle" ]; then
        echo "export SLURM_CONF=$SLURM_CONF"
        exit 0
      fi
      sleep 0.5
    done
    trap - ERR
    echo "cluster.sh: the node did not become idle in 60 s (state: '${state:-none}'); logs in $dir/log" >&2
    "$0" stop "$dir" || true
    exit 1
    ;;
  stop)
    stop_pid_file "$dir/slurmd.pid" slurmd
    stop_pid_file "$dir/slurmctld.pid" slurmctld
    stop_pid_file "$dir/munge/munged.pid" munged
    ;;
  *)
    sed -n '2,14p' "$0" >&2
    exit 2
    ;;
esac
