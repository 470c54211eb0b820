#!/usr/bin/env bash
# Runs `objr paper --trials 1` as a Slurm array job of 4 shards on a single-node Slurm started
# on this host (slurmctld + slurmd, munge for authentication), merges the shards with
# `objr merge`, runs the same paper plan in one process, and checks that the merged trials are
# the unsharded ones (`objr check`: every column but the timings). docs/cluster.md says more.
#
#   scripts/slurm-local.sh [WORKDIR]      (default: a new directory under /tmp)
#
# Needs Debian's slurm-wlm and munge (`apt-get install -y slurm-wlm munge`; with
# OBJR_SLURM_INSTALL=1 the script installs them) and runs as root (slurmd starts jobs as their
# user). Exit 0: the merged shards equal the single run; 1: they differ or a step failed;
# 2: a prerequisite is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
SHARDS=4
WORK=${1:-$(mktemp -d /tmp/objr-slurm.XXXXXX)}
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)

need() { command -v "$1" >/dev/null 2>&1; }
if ! need slurmctld || ! need slurmd || ! need sbatch || ! need munged; then
  if [ "${OBJR_SLURM_INSTALL:-0}" = 1 ]; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >/dev/null
  else
    echo "slurm-local: slurmctld, slurmd, sbatch and munged are needed: apt-get install -y slurm-wlm munge (or OBJR_SLURM_INSTALL=1)" >&2
    exit 2
  fi
fi
if [ "$(id -u)" != 0 ]; then
  echo "slurm-local: run as root (slurmd runs the jobs)" >&2
  exit 2
fi

echo "slurm-local: building objr (release)"
cargo build --release -q
OBJR="$ROOT/target/release/objr"

# A single-node cluster: this host, all its cores, no cgroups.
HOST=$(hostname -s)
CPUS=$(nproc)
S="$WORK/slurm"
mkdir -p "$S/state" "$S/spool" "$S/log"
export SLURM_CONF="$S/slurm.conf"
cat > "$SLURM_CONF" <<CONF
ClusterName=objr-local
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
StateSaveLocation=$S/state
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
NodeName=$HOST CPUs=$CPUS State=UNKNOWN
PartitionName=local Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF

# munge: a key if there is none, and the daemon.
if [ ! -s /etc/munge/munge.key ]; then
  mkdir -p /etc/munge
  dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
  chown munge:munge /etc/munge/munge.key 2>/dev/null || true
  chmod 400 /etc/munge/munge.key
fi
mkdir -p /run/munge && chown munge:munge /run/munge 2>/dev/null || true
if ! pgrep -x munged >/dev/null; then
  if id munge >/dev/null 2>&1; then su -s /bin/sh munge -c munged; else munged --force; fi
fi

cleanup() {
  [ -s "$S/slurmd.pid" ] && kill "$(cat "$S/slurmd.pid")" 2>/dev/null || true
  [ -s "$S/slurmctld.pid" ] && kill "$(cat "$S/slurmctld.pid")" 2>/dev/null || true
}
trap cleanup EXIT
slurmctld -i
slurmd
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o "%P %N %T %c" || { echo "slurm-local: the node did not come up (logs in $S/log)" >&2; exit 1; }

# The array job: shard i of 4 from SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT, one core each.
echo "slurm-local: submitting objr paper --trials 1 as an array of $SHARDS shards"
sbatch --wait --array=0-$((SHARDS - 1)) --cpus-per-task=1 --job-name=objr-paper \
  --output="$WORK/shard-%a.log" \
  --wrap="'$OBJR' paper --trials 1 --threads 1 --out '$WORK/shard-'\$SLURM_ARRAY_TASK_ID"
for i in $(seq 0 $((SHARDS - 1))); do
  [ -s "$WORK/shard-$i/trials.csv" ] || { echo "slurm-local: shard $i wrote no trials.csv (see $WORK/shard-$i.log)" >&2; exit 1; }
done
"$OBJR" merge $(for i in $(seq 0 $((SHARDS - 1))); do echo "$WORK/shard-$i"; done) --out "$WORK/merged"

echo "slurm-local: the same plan in one process"
env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT \
  "$OBJR" paper --trials 1 --threads "$CPUS" --out "$WORK/single" >/dev/null
"$OBJR" check --reference "$WORK/single" --run "$WORK/merged"
echo "slurm-local: the merged shards equal the single run ($WORK)"
