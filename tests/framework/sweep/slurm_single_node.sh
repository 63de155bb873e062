#!/bin/bash
# A real single-node Slurm on localhost runs a sweep emitted with --emit-slurm (a job
# array over the shards plus a dependent merge job); its merged results must equal a
# local run. munged runs as the munge user, slurmctld and slurmd as root, all with
# files under a temporary folder; the daemons started here are stopped by PID.
# Usage: slurm_single_node.sh <stenomap binary> <experiment.yaml>
set -uo pipefail
bin=$1
exp=$2
for tool in munged slurmctld slurmd sbatch squeue; do
  if ! command -v $tool >/dev/null; then
    echo "SKIP: $tool not installed (slurm-wlm and munge are in scripts/install-deps.sh)"
    exit 77
  fi
done
tmp=$(mktemp -d /tmp/stenomap-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  sleep 0.5
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$tmp"/*.log "$tmp"/munge/*.log; do echo "== $f"; tail -20 "$f"; done; exit 1; }

# munge: key, socket folder (mode 755) and state owned by the munge user.
mkdir -p "$tmp/munge" "$tmp/munge/run"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chown -R munge:munge "$tmp/munge"
chmod 700 "$tmp/munge"; chmod 755 "$tmp/munge/run"; chmod 400 "$tmp/munge/munge.key"
chmod 755 "$tmp/munge"
socket="$tmp/munge/run/munge.socket.2"
runuser -u munge -- munged --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge/run/munged.pid" --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/seed" --force \
  || fail "munged did not start"
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/munge/run/munged.pid")")

host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
cat > "$tmp/slurm.conf" <<CONF
ClusterName=stenomap-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
MaxArraySize=1000
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -f "$SLURM_CONF" || fail "slurmctld did not start"
for _ in $(seq 50); do [ -s "$tmp/slurmctld.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/slurmctld.pid")")
slurmd -f "$SLURM_CONF" || fail "slurmd did not start"
for _ in $(seq 50); do [ -s "$tmp/slurmd.pid" ] && break; sleep 0.1; done
pids+=("$(cat "$tmp/slurmd.pid")")
for _ in $(seq 100); do sinfo -h -o %T 2>/dev/null | grep -qE "idle|mixed|alloc" && break; sleep 0.2; done
sinfo -h -o %T | grep -qE "idle|mixed|alloc" || fail "the node did not come up: $(sinfo 2>&1)"

# Local reference run, then the cluster run of the same experiment.
"$bin" --quiet sweep "$exp" -o "$tmp/local" >/dev/null || fail "local sweep failed"
"$bin" sweep "$exp" -o "$tmp/cluster" --emit-slurm --shards 3 >/dev/null || fail "--emit-slurm failed"
ids=$(bash "$tmp/cluster/submit.sh") || fail "submit failed"
merge_id=${ids##* }
for _ in $(seq 600); do
  state=$(squeue -h -j "$merge_id" -o %T 2>/dev/null)
  [ -z "$state" ] && break
  sleep 0.5
done
[ -f "$tmp/cluster/summary.json" ] || fail "the merge job wrote no summary (jobs: $ids)"
cmp -s "$tmp/local/results.jsonl" "$tmp/cluster/results.jsonl" || fail "merged rows differ from the local run"
cmp -s "$tmp/local/table.md" "$tmp/cluster/table.md" || fail "merged table differs from the local run"
[ -f "$tmp/cluster/report.html" ] || fail "the merge job wrote no report"
echo "1 passed, 0 failed: Slurm job array of 3 shards + dependent merge equals the local run ($(wc -l < "$tmp/local/results.jsonl") rows)"
