#!/usr/bin/env bash
# A private single-node Slurm cluster on this machine for `autopath suite run --backend slurm` and its
# test: munged, slurmctld and slurmd started by hand (Debian's slurm-wlm and munge start nothing without
# systemd), every file under one folder, the configuration ../shared/SLURM.md found to work on these
# machines. The daemons listen on all addresses with no option to bind (Slurm 22.05), so `run` confines
# them in a network namespace of their own with only loopback up (`unshare --net`, root).
#
#   scripts/slurm-local.sh run DIR -- COMMAND...  start the cluster in a new network namespace, run
#                                                 COMMAND there with SLURM_CONF set, stop it; COMMAND's
#                                                 exit status
#   scripts/slurm-local.sh check                  exit 0 when this machine can run the cluster, else
#                                                 print why not and exit 1
#   scripts/slurm-local.sh start DIR | stop DIR   the two halves, in the current network namespace
#
# Stop ends only the daemons this script started, by the pid files under DIR.
set -euo pipefail

check() {
  if [ "$(id -u)" -ne 0 ]; then echo "slurm-local: needs root (SlurmUser=root, unshare --net)"; return 1; fi
  local tool
  for tool in munged mungekey slurmctld slurmd sbatch sinfo unshare ip; do
    if ! command -v "$tool" >/dev/null; then
      echo "slurm-local: $tool not found (scripts/setup-debian.sh installs slurm-wlm, munge, iproute2)"
      return 1
    fi
  done
  if ! unshare --net true 2>/dev/null; then echo "slurm-local: unshare --net is not permitted here"; return 1; fi
}

start() {
  local home
  home=$(realpath -m "$1")
  mkdir -p "$home"/munge "$home"/slurm/{state,log,run} "$home"/slurm/spool/slurmd-localhost
  chmod 755 "$home"/munge   # munged refuses a socket folder others cannot search (SLURM.md)
  [ -f "$home"/munge/munge.key ] || mungekey --create --keyfile="$home"/munge/munge.key
  chmod 600 "$home"/munge/munge.key
  cat >"$home"/slurm/slurm.conf <<CONF
ClusterName=autopath
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$home/munge/munge.socket.2
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
StateSaveLocation=$home/slurm/state
SlurmdSpoolDir=$home/slurm/spool/slurmd-%n
SlurmctldPidFile=$home/slurm/run/slurmctld.pid
SlurmdPidFile=$home/slurm/run/slurmd-%n.pid
SlurmctldLogFile=$home/slurm/log/slurmctld.log
SlurmdLogFile=$home/slurm/log/slurmd-%n.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
MailProg=/bin/true
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
CONF
  munged --socket="$home"/munge/munge.socket.2 --key-file="$home"/munge/munge.key \
    --pid-file="$home"/munge/munged.pid --log-file="$home"/munge/munged.log --seed-file="$home"/munge/munged.seed
  export SLURM_CONF="$home"/slurm/slurm.conf
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF" -N localhost
  local i state=""
  for i in $(seq 1 50); do
    if ! kill -0 "$(cat "$home"/slurm/run/slurmctld.pid 2>/dev/null || echo 0)" 2>/dev/null && [ "$i" -gt 5 ]; then
      echo "slurm-local: slurmctld is not running; see $home/slurm/log/slurmctld.log" >&2
      return 1
    fi
    state=$(timeout 5 sinfo -h -o %T 2>/dev/null || true)
    if [ "$state" = idle ]; then return 0; fi
    sleep 0.2
  done
  echo "slurm-local: the node did not come up (state '$state'); logs in $home/slurm/log" >&2
  return 1
}

stop() {
  local home pidfile pid
  home=$(realpath -m "$1")
  for pidfile in "$home"/slurm/run/slurmd-localhost.pid "$home"/slurm/run/slurmctld.pid "$home"/munge/munged.pid; do
    [ -f "$pidfile" ] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
}

case "${1:-}" in
  check) check ;;
  start) start "${2:?DIR}"; echo "export SLURM_CONF=$(realpath -m "$2")/slurm/slurm.conf" ;;
  stop) stop "${2:?DIR}" ;;
  run)
    dir=${2:?DIR}
    [ "${3:-}" = -- ] || { echo "usage: $0 run DIR -- COMMAND..." >&2; exit 2; }
    shift 3
    check >&2 || exit 1
    exec unshare --net bash -c '
      set -u
      ip link set lo up
      # glibc'"'"'s getaddrinfo(AI_ADDRCONFIG), which Slurm binds its ports with, finds no IPv4 address
      # when 127.0.0.1 is the only one and fails "Name or service not known": a second loopback
      # address satisfies it, and traffic still never leaves the namespace.
      ip addr add 127.0.0.2/8 dev lo
      trap "bash \"$0\" stop \"$1\"" EXIT
      bash "$0" start "$1" >/dev/null
      export SLURM_CONF=$(realpath -m "$1")/slurm/slurm.conf
      shift
      "$@"
    ' "$0" "$dir" "$@"
    ;;
  *) echo "usage: $0 run DIR -- COMMAND... | check | start DIR | stop DIR" >&2; exit 2 ;;
esac
