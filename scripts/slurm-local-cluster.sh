#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine, for the suite's Slurm back end and its tests.
#
#   scripts/slurm-local-cluster.sh start [DIR]   install what is missing, start, wait until idle
#   scripts/slurm-local-cluster.sh stop [DIR]    stop the daemons started by `start`, remove DIR
#   scripts/slurm-local-cluster.sh status [DIR]
#
# `start` installs Debian's slurmctld, slurmd, slurm-client and munge with apt-get when they are
# missing (only this cluster needs them, so they are not in debian-packages.txt), writes a
# configuration under DIR (default /tmp/lookahead-slurm: slurm.conf, a munge key, state and
# logs), starts munged, slurmctld and slurmd as root, waits until the node is idle, and prints
# the line to point Slurm's commands at it:
#   export SLURM_CONF=DIR/slurm.conf
# The node's CPUs and memory are the machine's (`slurmd -C`); processes are tracked by
# proctrack/linuxproc (no cgroups needed), resources selected by select/cons_tres.
# Ports: LOOKAHEAD_SLURM_PORT (default 16817) for slurmctld and the next one for slurmd.
# Exit codes: 0 done, 1 failure (the message names the step and the log to read), 77 not root.
set -euo pipefail

command="${1:-}"
dir="${2:-${LOOKAHEAD_SLURM_DIR:-/tmp/lookahead-slurm}}"
port="${LOOKAHEAD_SLURM_PORT:-16817}"
timeout_s="${LOOKAHEAD_SLURM_TIMEOUT:-90}"

die() { echo "slurm-local-cluster: $*" >&2; exit 1; }
say() { echo "slurm-local-cluster: $*" >&2; }

require_root() {
  if [ "$(id -u)" -ne 0 ]; then
    echo "slurm-local-cluster: skipped: starting slurmctld, slurmd and munged needs root" >&2
    exit 77
  fi
}

install_packages() {
  local wanted=(slurmctld slurmd slurm-client munge) missing=() pkg status
  for pkg in "${wanted[@]}"; do
    status="$(dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null || true)"
    [ "$status" = "installed" ] || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing ${missing[*]}"
  # The packages' own services must not start: this script runs its own daemons.
  local own_policy=""
  if [ ! -e /usr/sbin/policy-rc.d ]; then
    own_policy=/usr/sbin/policy-rc.d
    printf '#!/bin/sh\nexit 101\n' >"$own_policy"
    chmod 755 "$own_policy"
  fi
  export DEBIAN_FRONTEND=noninteractive
  local ok=1
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >"/tmp/slurm-local-cluster-apt.log" 2>&1 ||
    { apt-get update -qq >>/tmp/slurm-local-cluster-apt.log 2>&1 &&
        apt-get install -y -qq --no-install-recommends "${missing[@]}" \
          >>/tmp/slurm-local-cluster-apt.log 2>&1; } || ok=0
  [ -n "$own_policy" ] && rm -f "$own_policy"
  [ "$ok" = 1 ] || die "apt-get install ${missing[*]} failed, see /tmp/slurm-local-cluster-apt.log"
}

# Runs "$@" until it succeeds or the timeout passes.
wait_for() {
  local what="$1" deadline=$((SECONDS + timeout_s))
  shift
  until "$@" >/dev/null 2>&1; do
    [ $SECONDS -lt $deadline ] || return 1
    sleep 0.5
  done
  say "$what"
}

node_idle() { [ "$(sinfo -h -N -o %T 2>/dev/null | head -n1)" = "idle" ]; }

write_config() {
  local host node_line
  host="$(hostname -s)"
  # NodeName=... CPUs=... RealMemory=...: what slurmd sees on this machine.
  node_line="$(slurmd -C | head -n1)" || die "slurmd -C failed"
  node_line="$(echo "$node_line" | sed -E "s/^NodeName=[^ ]+/NodeName=$host NodeAddr=127.0.0.1/")"
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
  chmod 700 "$dir/munge"
  cat >"$dir/slurm.conf" <<EOF
# Written by scripts/slurm-local-cluster.sh: a one-node cluster for tests.
ClusterName=lookahead
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
SlurmdTimeout=60
InactiveLimit=0
# Backfill every second, so that array tasks start soon after others end.
SchedulerParameters=bf_interval=1,sched_min_interval=200000
# `nice suite run --backend slurm` gives the tasks the same niceness (a shared machine).
PropagatePrioProcess=1
KillWait=5
$node_line State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

start_munge() {
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed" ||
    die "munged did not start, see $dir/munge/munged.log"
  wait_for "munged is up" sh -c "munge -S '$dir/munge/munge.socket' -n | unmunge -S '$dir/munge/munge.socket'" ||
    die "munged does not answer, see $dir/munge/munged.log"
}

start() {
  require_root
  install_packages
  if [ -f "$dir/slurmctld.pid" ] && kill -0 "$(cat "$dir/slurmctld.pid")" 2>/dev/null; then
    die "a cluster is already running in $dir (stop it first)"
  fi
  rm -rf "$dir"
  mkdir -p "$dir"
  write_config
  export SLURM_CONF="$dir/slurm.conf"
  start_munge
  slurmctld -f "$SLURM_CONF" -c || die "slurmctld did not start, see $dir/slurmctld.log"
  wait_for "slurmctld answers" scontrol ping || die "slurmctld does not answer, see $dir/slurmctld.log"
  slurmd -f "$SLURM_CONF" || die "slurmd did not start, see $dir/slurmd.log"
  if ! wait_for "node idle" node_idle; then
    scontrol update nodename="$(hostname -s)" state=resume >/dev/null 2>&1 || true
    wait_for "node idle" node_idle ||
      die "the node did not become idle in ${timeout_s} s ($(sinfo -h -N -o '%T %E' 2>&1)), see $dir/slurmd.log"
  fi
  echo "export SLURM_CONF=$SLURM_CONF"
}

# Stops the daemon whose pid file is given: SIGTERM, then SIGKILL after the timeout.
stop_daemon() {
  local name="$1" pid_file="$2" pid deadline
  [ -f "$pid_file" ] || return 0
  pid="$(cat "$pid_file")"
  [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null || return 0
  kill -TERM "$pid" 2>/dev/null || true
  deadline=$((SECONDS + 20))
  while kill -0 "$pid" 2>/dev/null; do
    if [ $SECONDS -ge $deadline ]; then
      say "$name ($pid) ignored SIGTERM, killing it"
      kill -KILL "$pid" 2>/dev/null || true
      break
    fi
    sleep 0.2
  done
}

stop() {
  require_root
  [ -d "$dir" ] || { say "nothing to stop in $dir"; return 0; }
  stop_daemon slurmd "$dir/slurmd.pid"
  stop_daemon slurmctld "$dir/slurmctld.pid"
  stop_daemon munged "$dir/munge/munged.pid"
  rm -rf "$dir"
  say "stopped"
}

status() {
  export SLURM_CONF="$dir/slurm.conf"
  [ -f "$SLURM_CONF" ] || die "no cluster in $dir"
  sinfo
}

case "$command" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) echo "usage: $0 start|stop|status [DIR]" >&2; exit 2 ;;
esac
