#!/bin/bash
# A one-node Slurm cluster in a temporary folder: munge with its own key and
# socket, slurmctld and slurmd with their own slurm.conf, spool and state
# folders.  Submits the `mpteb experiment --slurm` script of a small grid
# as a 4-task array, waits, merges the shards and compares them with the
# unsharded run (runs.csv in every non-timing column, summary.csv in every
# non-timing column).  Stops its daemons and removes the folder also when
# it fails.  Exit 77 (ctest's skip) when not root.
#   tests/slurm/slurm_array_test.sh MPTEB_BINARY SOURCE_DIR
set -euo pipefail
mpteb=${1:?usage: slurm_array_test.sh MPTEB_BINARY SOURCE_DIR}
src=${2:?usage}
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIP: the Slurm test starts slurmctld, slurmd and munged as root"
  exit 77
fi
for tool in munged slurmctld slurmd sbatch squeue; do
  command -v "$tool" >/dev/null ||
    { echo "FAIL: $tool not installed (scripts/install_deps.sh)"; exit 1; }
done
start=$(date +%s)
tmp=$(mktemp -d /tmp/mpteb-slurm.XXXXXX)
chmod 700 "$tmp"
pids=()
cleanup() {
  local rc=$?
  if [ -f "$tmp/slurm.conf" ]; then
    SLURM_CONF="$tmp/slurm.conf" scancel --quiet --name=slurm_small 2>/dev/null || true
  fi
  for f in slurmd slurmctld munged; do
    if [ -f "$tmp/$f.pid" ]; then kill "$(cat "$tmp/$f.pid")" 2>/dev/null || true; fi
  done
  sleep 1
  for f in slurmd slurmctld munged; do
    if [ -f "$tmp/$f.pid" ]; then kill -9 "$(cat "$tmp/$f.pid")" 2>/dev/null || true; fi
  done
  if [ "$rc" -ne 0 ]; then
    for log in munged.log slurmctld.log slurmd.log; do
      [ -f "$tmp/$log" ] && { echo "--- $log (last lines)"; tail -n 15 "$tmp/$log"; }
    done
    ls "$tmp"/out/logs/ 2>/dev/null && tail -n 5 "$tmp"/out/logs/* 2>/dev/null
  fi
  rm -rf "$tmp"
  echo "slurm test: $(( $(date +%s) - start )) s, exit $rc"
}
trap cleanup EXIT

# munge: its own key and socket.
mkdir -p "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" \
  --socket="$tmp/munge/munge.sock" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/munged.log" --seed-file="$tmp/munge/munge.seed"

# Free TCP ports for the two daemons.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
node=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool"
cat > "$tmp/slurm.conf" <<CONF
ClusterName=mpteb_test
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -i
slurmd
for _ in $(seq 60); do
  if sinfo -h -o '%T' 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then break; fi
  sleep 1
done
sinfo -h -o '%T' | grep -qE '^(idle|mixed|allocated)' ||
  { echo "FAIL: the node did not come up"; sinfo || true; exit 1; }

# The grid: 2 planners x 4 seeds of reverse_direction.
cat > "$tmp/small.yaml" <<YAML
name: slurm_small
scenarios: [reverse_direction]
planners: [dwa, teb]
seeds: {first: 1, count: 4}
params: $src/experiments/table1_params.yaml
YAML
count=$("$mpteb" experiment "$tmp/small.yaml" --count)
[ "$count" = 8 ] || { echo "FAIL: --count printed '$count', expected 8"; exit 1; }
"$mpteb" experiment "$tmp/small.yaml" --slurm --array-size 4 \
  --cpus-per-task 1 --out "$tmp/out"
timeout 600 sbatch --wait "$tmp/out/slurm_small.sbatch"
"$mpteb" merge "$tmp"/out/shard_* --out "$tmp/merged"
"$mpteb" experiment "$tmp/small.yaml" --jobs 2 --out "$tmp/full" >/dev/null 2>&1

python3 - "$tmp/full" "$tmp/merged" <<'PY'
import csv, sys
full, merged = sys.argv[1], sys.argv[2]
def rows(path):
    return list(csv.reader(open(path)))
for name in ("runs.csv", "summary.csv"):
    a, b = rows(f"{full}/{name}"), rows(f"{merged}/{name}")
    assert a[0] == b[0], f"{name}: columns differ"
    assert len(a) == len(b), f"{name}: {len(a)} rows against {len(b)}"
    keep = [i for i, c in enumerate(a[0]) if not (c.endswith("_ms") or "_ms_" in c)]
    bad = [(r, a[0][i]) for r, (x, y) in enumerate(zip(a, b)) for i in keep if x[i] != y[i]]
    assert not bad, f"{name}: differs at {bad[:5]}"
    print(f"{name}: {len(a) - 1} rows equal in {len(keep)} non-timing columns")
PY
echo "PASS: 4-task Slurm array merged equals the unsharded run"
