#!/usr/bin/env bash
# A sweep as a Slurm job array on a one-node Slurm started here (Debian's slurm-wlm and munge,
# as root, in a scratch folder with its own slurm.conf and ports; stopped at the end): three
# shards with `--shard slurm --shards 3`, one task cancelled, its merge refused with the missing
# runs named, the task resubmitted alone (`sbatch --array=1`), and the merge byte-identical to
# the sweep run locally.
# usage: test_slurm_array.sh TANDEM_BINARY SOURCE_DIR SCRATCH_FOLDER
set -uo pipefail
tandem=$1 source=$2 scratch=$3
for tool in munged slurmctld slurmd sbatch scancel squeue; do
  command -v "$tool" >/dev/null || { echo "$tool not found (Debian's slurm-wlm, munge)"; exit 1; }
done
[ "$(id -u)" -eq 0 ] || { echo "the Slurm test starts slurmctld and slurmd: run it as root"; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch"/{spool,state,log,munge,work} || exit 1
state=$scratch
export SLURM_CONF=$state/slurm.conf
stop() {
  [ -f "$state/slurmd.pid" ] && kill "$(cat "$state/slurmd.pid")" 2>/dev/null
  [ -f "$state/slurmctld.pid" ] && kill "$(cat "$state/slurmctld.pid")" 2>/dev/null
  [ -f "$state/munge/pid" ] && kill "$(cat "$state/munge/pid")" 2>/dev/null
  sleep 0.5
}
trap stop EXIT
failures=0
check() {
  local what=$1; shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; failures=$((failures + 1)); fi
}

# munge and a one-node cluster on ports of its own.
head -c 1024 /dev/urandom > "$state/munge/munge.key" && chmod 400 "$state/munge/munge.key"
munged --key-file="$state/munge/munge.key" --socket="$state/munge/socket" \
  --pid-file="$state/munge/pid" --log-file="$state/munge/log" --seed-file="$state/munge/seed" -f ||
  { echo "munged did not start"; exit 1; }
host=$(hostname -s)
cat > "$SLURM_CONF" <<CONF
ClusterName=tandemtest
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$state/munge/socket
CredType=cred/munge
StateSaveLocation=$state/state
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
SlurmctldPort=16917
SlurmdPort=16918
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF" -i || { cat "$state/log/slurmctld.log"; exit 1; }
slurmd -f "$SLURM_CONF" || { cat "$state/log/slurmd.log"; exit 1; }
for _ in $(seq 50); do sinfo -h -o %T 2>/dev/null | grep -q idle && break; sleep 0.2; done
check "the one-node cluster is up" bash -c "sinfo -h -o %T | grep -q idle"

# The sweep: six runs of the example, three shards.
cd "$state/work" || exit 1
cp "$source/diagrams/examples/mass_spring_damper.yaml" msd.yaml
printf 'diagram: msd.yaml\ngrid:\n  k: [20, 50, 80]\n  c: [0.5, 2.0]\n' > sweep.yaml
"$tandem" sweep sweep.yaml --out local.csv --jobs 1 >/dev/null || { echo "local sweep failed"; exit 1; }
wait_for() {  # wait_for JOB: until none of its tasks is queued or running
  for _ in $(seq 300); do [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0; sleep 0.2; done
  return 1
}
task_script='exec '"$tandem"' sweep sweep.yaml --shard slurm --shards 3 --jobs 1 --out "shard_$SLURM_ARRAY_TASK_ID.csv"'
# Held, so that task 1 can be cancelled before it runs; then the others are released.
job=$(sbatch --parsable --hold --array=0-2 -o "task_%a.out" --wrap "$task_script") || exit 1
scancel "${job}_1"
scontrol release "$job" >/dev/null 2>&1
check "array $job: tasks 0 and 2 ran" wait_for "$job"
check "task 0 wrote its shard" test -s shard_0.csv
check "task 2 wrote its shard" test -s shard_2.csv
check "the cancelled task wrote nothing" test ! -e shard_1.csv
"$tandem" sweep --merge shard_0.csv shard_2.csv --out merged.csv >merge.out 2>&1; code=$?
check "merge without the cancelled shard: exit 2 (got $code)" test "$code" -eq 2
check "merge without the cancelled shard: names the missing runs" grep -q "is missing (shard 2/3)" merge.out
# The cancelled task alone: Slurm then sets the array's count to 1; --shards 3 keeps N.
again=$(sbatch --parsable --array=1 -o "task_%a.out" --wrap "$task_script") || exit 1
check "resubmitted task 1 ran" wait_for "$again"
check "task 1 wrote its shard" test -s shard_1.csv
"$tandem" sweep --merge shard_0.csv shard_1.csv shard_2.csv --out merged.csv >merge.out 2>&1; code=$?
check "merge of the three shards: exit 0 (got $code)" test "$code" -eq 0
check "the merge equals the local sweep byte for byte" cmp -s merged.csv local.csv

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; cat task_*.out merge.out 2>/dev/null; exit 1; }
