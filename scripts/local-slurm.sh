#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, for development and tests (docs/cluster.md):
# munged, slurmctld and slurmd from Debian's slurm-wlm and munge packages, no cgroups
# (proctrack/linuxproc), every CPU of the machine in one partition `local`. Needs root.
# Its configuration, state, logs and pid files live in $GSR_SLURM_DIR (default
# /tmp/gsr-slurm); slurm.conf is found there through SLURM_CONF, which `env` prints.
# usage: scripts/local-slurm.sh start|stop|status|env
#   start   installs the packages if missing, starts what is not running, waits until the
#           node accepts jobs (exit 0), or fails naming the daemon and its log
#   stop    stops the daemons by their pid files (also munged, if this script started it)
#   status  exit 0 if the node accepts jobs
#   env     prints `export SLURM_CONF=...` for the shell that submits jobs
set -euo pipefail
dir=${GSR_SLURM_DIR:-/tmp/gsr-slurm}
conf=$dir/slurm.conf
export SLURM_CONF=$conf
here=$(cd "$(dirname "$0")" && pwd)

die() { echo "local-slurm: $*" >&2; exit 1; }
running() { [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null; }
ready() { [ -f "$conf" ] && sinfo -h -N -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed|allocated)'; }

write_conf() {
  local host cpus mem
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) * 9 / 10 ))
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  cat > "$conf" <<EOF
# Written by scripts/local-slurm.sh: one node, no cgroups, no accounting database.
ClusterName=gsr-local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
KillWait=5
InactiveLimit=0
MinJobAge=60
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && return 0
  install -d -o munge -g munge -m 0755 /run/munge
  chown -R munge:munge /etc/munge /var/lib/munge /var/log/munge 2>/dev/null || true
  runuser -u munge -- /usr/sbin/munged || die "munged did not start (see /var/log/munge/munged.log)"
  touch "$dir/started-munge"
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && return 0; sleep 0.1; done
  die "munged does not answer (munge -n | unmunge)"
}

start() {
  [ "$(id -u)" = 0 ] || die "must run as root (it starts daemons)"
  command -v slurmctld >/dev/null && command -v munged >/dev/null || "$here/install-deps.sh" slurm-wlm munge
  mkdir -p "$dir"
  ready && { echo "local-slurm: already running ($conf)"; return 0; }
  [ -f "$conf" ] || write_conf
  start_munge
  running "$dir/slurmctld.pid" || slurmctld || die "slurmctld did not start (see $dir/log/slurmctld.log)"
  for _ in $(seq 100); do scontrol ping 2>/dev/null | grep -q UP && break; sleep 0.1; done
  running "$dir/slurmd.pid" || slurmd || die "slurmd did not start (see $dir/log/slurmd.log)"
  for _ in $(seq 300); do
    if ready; then echo "local-slurm: node $(hostname -s) ready, $(nproc) CPUs, partition local ($conf)"; return 0; fi
    # a node left down by an earlier run is brought back
    scontrol update nodename="$(hostname -s)" state=resume >/dev/null 2>&1 || true
    sleep 0.2
  done
  tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
  die "the node did not become ready within 60 s"
}

stop() {
  local d pid
  for d in slurmd slurmctld; do
    running "$dir/$d.pid" || continue
    pid=$(cat "$dir/$d.pid")
    kill "$pid"
    # by its pid, not its pid file: the daemon removes that before it has exited
    for _ in $(seq 200); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  if [ -f "$dir/started-munge" ]; then
    pkill -u munge -x munged 2>/dev/null || true
    for _ in $(seq 100); do pgrep -u munge -x munged >/dev/null || break; sleep 0.1; done
    rm -f "$dir/started-munge"
  fi
  echo "local-slurm: stopped"
}

case ${1:-} in
  start) start ;;
  stop) stop ;;
  status) ready ;;
  env) echo "export SLURM_CONF=$conf" ;;
  *) echo "usage: scripts/local-slurm.sh start|stop|status|env" >&2; exit 2 ;;
esac
