#!/usr/bin/env bash
# The docs/mpi.md Slurm path on a real Slurm: starts a one-node cluster on this machine (munge
# with its own key, slurmctld and slurmd with a config in a scratch directory; Debian's
# slurm-wlm and munge, as root), submits the docs' batch script for a 2-rank campaign with
# `sbatch --wait`, and checks that its summary.json is byte-identical to a one-process run of
# the same campaign. Exits 77 (skipped) with a message when Slurm cannot run here: not root,
# the packages missing, or the daemons not coming up. Usage: slurm_campaign_test.sh <handover>
# <configs dir> [trials]
set -uo pipefail
handover="$(realpath "$1")" configs="$(realpath "$2")" trials="${3:-40}"
skip() { echo "SKIPPED: $*" >&2; exit 77; }
[ "$(id -u)" = 0 ] || skip "starting slurmctld, slurmd and munged needs root"
for tool in munged slurmctld slurmd sbatch; do
  command -v "$tool" > /dev/null || skip "$tool missing (apt-get install slurm-wlm munge)"
done

work="$(mktemp -d /tmp/handover-slurm.XXXXXX)"
chmod 755 "$work"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2> /dev/null; done
  wait 2> /dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# munge, with a key and a socket of its own, so a system munged (if any) is left alone.
mkdir -p "$work/munge"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 700 "$work/munge" && chmod 400 "$work/munge/munge.key"
munged --key-file="$work/munge/munge.key" --socket="$work/munge/socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/seed" --force || skip "munged did not start"
pids+=("$(cat "$work/munge/munged.pid")")

host="$(hostname -s)"
cpus="$(nproc)"
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<EOF
ClusterName=handover-test
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SlurmctldPort=16817
SlurmdPort=16818
JobCompType=jobcomp/none
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES
EOF
export SLURM_CONF="$work/slurm.conf"
slurmctld -D > /dev/null 2>&1 &
pids+=("$!")
slurmd -D > /dev/null 2>&1 &
pids+=("$!")
for _ in $(seq 60); do
  sinfo -h -o %T 2> /dev/null | grep -qE '^idle' && break
  sleep 0.5
done
sinfo -h -o %T 2> /dev/null | grep -qE '^idle' ||
  skip "the one-node cluster did not come up: $(tail -n 3 "$work/slurmctld.log" "$work/slurmd.log" 2> /dev/null)"
echo "one-node Slurm cluster up: $(sinfo -h -o '%P %D %C %T')"

sed -e "s|\.\./|$configs/|g" -e "s/^trials: 200/trials: $trials/" -e 's/^shrink: true/shrink: false/' \
  "$configs/campaigns/default.yaml" > "$work/campaign.yaml"
# The docs' batch script with this machine's layout: one node, 2 ranks of one thread.
cat > "$work/campaign.sbatch" <<EOF
#!/bin/bash
#SBATCH --job-name=handover-campaign
#SBATCH --nodes=1
#SBATCH --ntasks=2
#SBATCH --cpus-per-task=1
#SBATCH --output=$work/campaign-%j.log
export OMPI_MCA_btl_vader_single_copy_mechanism=none
srun --mpi=pmix $handover campaign $work/campaign.yaml -o $work/slurm_out --threads "\$SLURM_CPUS_PER_TASK"
EOF
status=0
timeout 300 sbatch --wait "$work/campaign.sbatch" > "$work/sbatch.out" 2>&1 || status=$?
cat "$work/sbatch.out"
if [ "$status" = 124 ]; then
  echo "FAIL: the job did not finish in 300 s:"; squeue; tail -n 20 "$work/slurmctld.log"; exit 1
fi
echo "--- job log (sbatch exit $status; the campaign's own exit 3 means undecided requirements) ---"
head -n 4 "$work"/campaign-*.log
echo "..."
tail -n 2 "$work"/campaign-*.log
"$handover" campaign "$work/campaign.yaml" -o "$work/one" --threads 1 > /dev/null 2>&1
grep -q "over 2 MPI processes" "$work"/campaign-*.log ||
  { echo "FAIL: the job did not run the campaign over 2 MPI processes"; exit 1; }
cmp "$work/slurm_out/summary.json" "$work/one/summary.json" ||
  { echo "FAIL: the Slurm job's summary.json differs from one process's"; exit 1; }
echo "PASS: summary.json of the 2-rank Slurm job is byte-identical to one process's"
