#!/bin/bash
# A one-node Slurm on this machine for tests, in its own folder: munged with its own key and
# socket, slurmctld and slurmd on 127.0.0.1 with a configuration written here. Source it, then
#   slurm_start DIR    (returns 1 with the reason in SLURM_START_ERROR when it cannot start)
#   slurm_stop         (stops what slurm_start started, also after a failed start)
# Commands then need SLURM_CONF, which slurm_start exports. Not in a subshell: both keep state
# in variables.

slurm_missing() {
  local tool
  for tool in munged mungekey slurmctld slurmd sbatch sinfo; do
    command -v "$tool" >/dev/null 2>&1 || PATH=$PATH:/usr/sbin command -v "$tool" >/dev/null 2>&1 ||
      { echo "$tool is not installed (Debian: slurm-wlm, munge)"; return 0; }
  done
  return 1
}

slurm_start() {
  local reason
  SLURM_TEST_DIR=$1
  export SLURM_CONF=$1/slurm.conf
  reason=$(slurm_start_daemons "$1") && return 0
  SLURM_START_ERROR=$reason
  return 1
}

# The daemons start in the background, so the subshell slurm_start runs this in may end.
slurm_start_daemons() {
  local dir=$1 host port
  PATH=$PATH:/usr/sbin
  host=$(hostname -s)
  port=$((20000 + RANDOM % 20000))
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 700 "$dir"/munge
  mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1 ||
    { echo "mungekey could not make a key"; return 1; }
  SLURM_TEST_MUNGE_SOCKET=$dir/munge/munge.socket
  munged --force --key-file="$dir/munge/munge.key" --socket="$SLURM_TEST_MUNGE_SOCKET" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
    --seed-file="$dir/munge/munged.seed" >/dev/null 2>"$dir/log/munged.err" ||
    { echo "munged did not start: $(tail -n 1 "$dir/log/munged.err" "$dir/log/munged.log" 2>/dev/null | tr '\n' ' ')"; return 1; }
  cat >"$dir/slurm.conf" <<CONF
ClusterName=dockringtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$SLURM_TEST_MUNGE_SOCKET
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  slurmctld -i -f "$SLURM_CONF" >/dev/null 2>"$dir/log/slurmctld.err" ||
    { echo "slurmctld did not start: $(tail -n 2 "$dir/log/slurmctld.err" "$dir/log/slurmctld.log" 2>/dev/null | tr '\n' ' ')"; return 1; }
  slurmd -f "$SLURM_CONF" >/dev/null 2>"$dir/log/slurmd.err" ||
    { echo "slurmd did not start: $(tail -n 2 "$dir/log/slurmd.err" "$dir/log/slurmd.log" 2>/dev/null | tr '\n' ' ')"; return 1; }
  local i
  for i in $(seq 1 60); do
    sinfo -h -o %t 2>/dev/null | grep -q '^idle' && return 0
    sleep 1
  done
  echo "the node did not come up in 60 s: $(tail -n 2 "$dir/log/slurmd.log" "$dir/log/slurmctld.log" 2>/dev/null | tr '\n' ' ')"
  return 1
}

slurm_stop() {
  local dir=${SLURM_TEST_DIR:-} f
  [ -n "$dir" ] || return 0
  for f in slurmd.pid slurmctld.pid munge/munged.pid; do
    [ -f "$dir/$f" ] && kill "$(cat "$dir/$f")" 2>/dev/null
  done
  # Each daemon is gone before its folder is removed.
  for f in slurmd.pid slurmctld.pid munge/munged.pid; do
    if [ -f "$dir/$f" ]; then
      local pid i
      pid=$(cat "$dir/$f")
      for i in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null
    fi
  done
  return 0
}
