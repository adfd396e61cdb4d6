#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# A one-node Slurm cluster on this host, for trying and testing the cluster recipe:
#   bash scripts/slurm-local.sh start DIR   # munged, slurmctld, slurmd; waits for the node
#   export SLURM_CONF=DIR/slurm.conf        # then sbatch, squeue, sinfo use it
#   bash scripts/slurm-local.sh stop DIR    # stops the daemons it started in DIR
# Everything lives under DIR: slurm.conf (this host's name, SlurmUser=root,
# proctrack/linuxproc, task/none, no accounting), the munge key and socket, state, spool,
# logs and pid files; nothing global (/etc, /run, systemd) is touched. Needs root and the
# Debian packages slurm-wlm and munge (scripts/debian-packages.txt). `start` first stops
# whatever an earlier start in DIR left running (a crashed run) and clears the old job
# state, so it can run any number of times. Ports: the first two free from
# KINOSTEER_SLURM_PORT (default 16817) upwards.
set -euo pipefail

die() { echo "slurm-local.sh: $*" >&2; exit 1; }
[ $# -eq 2 ] || die "usage: slurm-local.sh start|stop DIR"
action="$1"
mkdir -p "$2"
dir="$(cd "$2" && pwd)"

# Stops the daemon whose pid file is $1 (if it is still running), TERM then KILL.
stop_pidfile() {
  local file="$1" pid
  [ -s "$file" ] || return 0
  pid="$(cat "$file")"
  if [[ "$pid" =~ ^[0-9]+$ ]] && kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null || true
  fi
  rm -f "$file"
}

stop_all() {
  if [ -f "$dir/slurm.conf" ] && [ -s "$dir/run/slurmctld.pid" ] && command -v scancel > /dev/null; then
    # Jobs still running would outlive slurmd (their slurmstepd): cancel them first.
    SLURM_CONF="$dir/slurm.conf" timeout 10 scancel --full --quiet --user=root 2>/dev/null || true
  fi
  stop_pidfile "$dir/run/slurmd.pid"
  stop_pidfile "$dir/run/slurmctld.pid"
  stop_pidfile "$dir/munge/munged.pid"
}

port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

case "$action" in
  stop)
    stop_all
    echo "slurm-local.sh: stopped the cluster in $dir"
    ;;
  start)
    [ "$(id -u)" = 0 ] || die "needs root (the daemons run as root: SlurmUser=root)"
    for tool in munged slurmctld slurmd sinfo sbatch scancel; do
      command -v "$tool" > /dev/null || die "$tool not found: apt-get install slurm-wlm munge"
    done
    stop_all
    rm -rf "$dir/state" "$dir/spool" "$dir/log" "$dir/run"
    mkdir -p "$dir/state" "$dir/spool" "$dir/log" "$dir/run" "$dir/munge"
    chmod 0700 "$dir/munge"

    # munge: a fresh key and socket of this cluster only.
    if [ ! -s "$dir/munge/munge.key" ]; then
      dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
    fi
    chmod 0400 "$dir/munge/munge.key"
    socket="$dir/munge/munge.socket"
    rm -f "$socket" "$socket.lock"
    munged --force --socket="$socket" --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" \
           --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" \
      || die "munged did not start (see $dir/log/munged.log)"
    for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
    [ -S "$socket" ] || die "munged made no socket $socket (see $dir/log/munged.log)"

    host="$(hostname -s)"
    cpus="$(nproc)"
    port="${KINOSTEER_SLURM_PORT:-16817}"
    while ! port_free "$port"; do port=$((port + 1)); done
    port2=$((port + 1))
    while ! port_free "$port2"; do port2=$((port2 + 1)); done
    cat > "$dir/slurm.conf.tmp" << EOF
# Written by scripts/slurm-local.sh: a one-node cluster under $dir.
ClusterName=kinosteer-local
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$port2
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
Waittime=0
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
    mv "$dir/slurm.conf.tmp" "$dir/slurm.conf"
    export SLURM_CONF="$dir/slurm.conf"
    slurmctld -c -f "$SLURM_CONF" || die "slurmctld did not start (see $dir/log/slurmctld.log)"
    slurmd -f "$SLURM_CONF" || die "slurmd did not start (see $dir/log/slurmd.log)"
    state=""
    for _ in $(seq 120); do
      state="$(sinfo -h -N -n "$host" -o %t 2>/dev/null || true)"
      [ "$state" = idle ] && break
      sleep 0.5
    done
    if [ "$state" != idle ]; then
      tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
      stop_all
      die "node $host is '${state:-unreachable}', not idle, after 60 s (logs in $dir/log)"
    fi
    echo "slurm-local.sh: node $host idle ($cpus CPUs, slurmctld port $port); export SLURM_CONF=$SLURM_CONF"
    ;;
  *)
    die "usage: slurm-local.sh start|stop DIR"
    ;;
esac
