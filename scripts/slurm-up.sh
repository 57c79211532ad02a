#!/usr/bin/env bash
# Brings up a private one-node Slurm cluster for the sweep tests: its own munged, slurmctld and
# slurmd, with every key, socket, pid file, log and state file under one state directory
# ($ECOWALKER_SLURM_DIR, default /tmp/ecowalker-slurm-$UID) and ports of its own
# ($ECOWALKER_SLURM_PORT and the next one, default 16817). It never writes /etc, never talks to the
# machine's own munge socket or Slurm ports, and never stops a process it did not start: a
# workstation or cluster node with its own Slurm keeps it. Idempotent: a private cluster that
# answers is left as it is. Prints the SLURM_CONF to export.
#   scripts/slurm-up.sh           bring it up (or find it up) and print its slurm.conf
#   scripts/slurm-up.sh --down    stop the daemons this script started (by their pid files)
set -euo pipefail

dir=${ECOWALKER_SLURM_DIR:-/tmp/ecowalker-slurm-$(id -u)}
port=${ECOWALKER_SLURM_PORT:-16817}
conf=$dir/slurm.conf
socket=$dir/munge/munge.socket
export SLURM_CONF=$conf

# Stops one daemon by the pid its own pid file holds, only if that pid is still the daemon we
# started (its command line names our state directory): a stale pid reused by another process is
# left alone.
stop() {
  local pidfile=$1 pid
  [[ -f $pidfile ]] || return 0
  pid=$(<"$pidfile")
  if [[ $pid =~ ^[0-9]+$ ]] && tr '\0' ' ' < "/proc/$pid/cmdline" 2>/dev/null | grep -qF -- "$dir"; then
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  fi
  rm -f "$pidfile"
}

if [[ ${1:-} == --down ]]; then
  stop "$dir/slurmd.pid"
  stop "$dir/slurmctld.pid"
  stop "$dir/munge/munged.pid"
  exit 0
fi

answers() { [[ -f $conf ]] && timeout 5 sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; }
if answers; then
  echo "$conf"
  exit 0
fi

for tool in munged slurmctld slurmd sinfo; do
  command -v "$tool" >/dev/null || {
    echo "slurm-up: $tool is missing (Debian/Ubuntu: apt-get install slurm-wlm munge)" >&2
    exit 1
  }
done

# Only our own daemons, if an earlier run left them half up.
stop "$dir/slurmd.pid"
stop "$dir/slurmctld.pid"
stop "$dir/munge/munged.pid"

mkdir -p "$dir"/state "$dir"/spool "$dir"/log "$dir"/munge
# munged wants the socket's folder searchable by all, and guards the key by its own mode.
chmod 711 "$dir" "$dir"/munge
if [[ ! -s $dir/munge/munge.key ]]; then
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
fi
# --force: munged refuses a key and socket outside its system directories otherwise.
munged --force --key-file="$dir/munge/munge.key" --socket="$socket" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
  --seed-file="$dir/munge/munged.seed"

host=$(hostname -s)
user=$(id -un)
cat > "$conf" <<CONF
ClusterName=ecowalker-test
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

slurmctld -f "$conf"
slurmd -f "$conf"
for _ in $(seq 1 60); do
  if answers; then
    echo "$conf"
    exit 0
  fi
  sleep 0.5
done
echo "slurm-up: the private cluster did not come up; logs in $dir/log and $dir/munge" >&2
tail -n 20 "$dir"/log/*.log "$dir"/munge/munged.log >&2 || true
exit 1
