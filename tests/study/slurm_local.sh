#!/usr/bin/env bash
# A private single-node Slurm on this machine, for tests (docs/study.md, "A Slurm cluster"):
#   source slurm_local.sh; slurm_start SCRATCH; ... sbatch ...; slurm_stop
# slurm_start writes SCRATCH/slurm.conf (every state, spool, pid and log file inside SCRATCH,
# no cgroups), starts munged if none runs, slurmctld and slurmd, and waits until the node is
# idle; it exports SLURM_CONF. slurm_stop stops what slurm_start started, by PID.
# Returns 77 from slurm_start when Slurm is not installed or cannot run here (not root).

slurm_start() {
  SLURM_SCRATCH=$1
  mkdir -p "$SLURM_SCRATCH"/{state,spool,log}
  for program in slurmctld slurmd munged sbatch sinfo; do
    command -v "$program" >/dev/null || PATH=$PATH:/usr/sbin
    command -v "$program" >/dev/null || { echo "slurm_local: $program is not installed"; return 77; }
  done
  [ "$(id -u)" = 0 ] || { echo "slurm_local: needs root (slurmd runs jobs as their user)"; return 77; }
  local host cpus port
  host=$(hostname -s)
  cpus=$(nproc)
  # Ports of our own, away from a system Slurm's defaults (6817/6818).
  port=$((20000 + $$ % 20000))
  cat > "$SLURM_SCRATCH/slurm.conf" <<CONF
ClusterName=cfeartest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$SLURM_SCRATCH/state
SlurmdSpoolDir=$SLURM_SCRATCH/spool
SlurmctldPidFile=$SLURM_SCRATCH/slurmctld.pid
SlurmdPidFile=$SLURM_SCRATCH/slurmd.pid
SlurmctldLogFile=$SLURM_SCRATCH/log/slurmctld.log
SlurmdLogFile=$SLURM_SCRATCH/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$cpus RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$SLURM_SCRATCH/slurm.conf
  SLURM_MUNGE_PID=""
  if ! munge -n >/dev/null 2>&1; then  # no munged answering: start one, stop it afterwards
    mkdir -p /run/munge
    munged --force 2>/dev/null || { echo "slurm_local: munged did not start"; return 77; }
    SLURM_MUNGE_PID=$(cat /run/munge/munged.pid 2>/dev/null)
    munge -n >/dev/null 2>&1 || { echo "slurm_local: munged does not answer"; return 77; }
  fi
  slurmctld -f "$SLURM_CONF" || { echo "slurm_local: slurmctld did not start"; return 1; }
  slurmd -f "$SLURM_CONF" || { echo "slurm_local: slurmd did not start"; return 1; }
  local i
  for i in $(seq 1 60); do
    if sinfo -h -o %t 2>/dev/null | grep -q idle; then return 0; fi
    sleep 0.5
  done
  echo "slurm_local: the node did not become idle in 30 s:"
  sinfo 2>&1 | head -5
  tail -n 5 "$SLURM_SCRATCH"/log/*.log
  return 1
}

# The pid a daemon wrote, if it is a real one: never 0 or negative (kill 0 would signal this
# whole process group, ctest included), never an empty or damaged file.
daemon_pid() {
  local pid
  pid=$(cat "$SLURM_SCRATCH/$1.pid" 2>/dev/null) || return 1
  [[ "$pid" =~ ^[1-9][0-9]*$ ]] && echo "$pid"
}

slurm_stop() {
  local f pid
  for f in slurmd slurmctld; do
    pid=$(daemon_pid "$f") && kill "$pid" 2>/dev/null
  done
  [[ "${SLURM_MUNGE_PID:-}" =~ ^[1-9][0-9]*$ ]] && kill "$SLURM_MUNGE_PID" 2>/dev/null
  for f in slurmd slurmctld; do  # wait, so a next test can reuse the ports
    for _ in $(seq 1 40); do
      pid=$(daemon_pid "$f") && kill -0 "$pid" 2>/dev/null || break
      sleep 0.25
    done
  done
  return 0
}
