#!/usr/bin/env bash
# A real Slurm run of `uavnav sweep --slurm` (DESIGN §11): a single-node cluster on localhost
# (munged, slurmctld and slurmd with a config, keys, state and sockets in a temporary folder,
# own ports), started and stopped here. It submits the sweep's scripts as written (a 2-task
# training array of a tiny config, 2 evaluation shards, the merge, afterok dependencies), waits,
# and checks that the merged bench equals `uavnav sweep --local 2` of the same sweep.
# Needs root (SlurmUser=root) and slurmctld, slurmd, slurm-client and munge, which scripts/test
# installs; without them it exits 77 (ctest: skipped). Usage: sweep_on_slurm_test.sh UAVNAV SOURCE_DIR
set -euo pipefail
uavnav="$1"
source_dir="$2"
for tool in munged slurmctld slurmd sbatch squeue scontrol scancel python3; do
  command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed (scripts/test installs it)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "skipped: a root-run test cluster needs root"; exit 77; }

work="$(mktemp -d /tmp/uavnav_slurm.XXXXXX)"
jobs=""
stop() {  # stop the daemon of a pid file, politely, then for sure
  local pidfile="$1" pid
  [ -f "$pidfile" ] || return 0
  pid="$(cat "$pidfile")"
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null || true
}
cleanup() {
  local status=$?
  set +e
  [ -n "$jobs" ] && scancel $jobs 2>/dev/null
  stop "$work/slurmd.pid"
  stop "$work/slurmctld.pid"
  stop "$work/munged.pid"
  if [ "$status" -ne 0 ]; then
    for log in "$work"/*.log "$work"/slurm_out/logs/*.log; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT

# munge with its own key and socket (no /etc/munge, no system daemon needed).
dd if=/dev/urandom of="$work/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge.key"
munged --force --key-file="$work/munge.key" --socket="$work/munge.sock" --pid-file="$work/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munge.seed"

host="$(hostname -s)"
port=$((20000 + ($$ % 5000) * 2))
mkdir -p "$work/state" "$work/spool"
cat > "$work/slurm.conf" <<CONF
ClusterName=uavnavtest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge.sock
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SwitchType=switch/none
MpiDefault=none
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && break
  sleep 0.2
done
sinfo -h -o %T | grep -qE '^(idle|mixed|allocated)' || { echo "FAIL: the node did not come up"; exit 1; }

# The tiny sweep: 1 config x 2 seeds (a 2-task training array), 2 evaluation shards, a merge.
cat > "$work/sweep.yaml" <<YAML
name: uavnav-test
train: {configs: [$source_dir/configs/train/tiny_sac.yaml], seeds: [1, 2]}
eval: {scenario: $source_dir/configs/scenarios/paper_test.yaml, episodes: 6, shards: 2}
slurm:
  train: {cpus_per_task: 1, time: "00:05:00", max_parallel: 2}
  eval: {cpus_per_task: 1, time: "00:05:00"}
  merge: {cpus_per_task: 1, time: "00:05:00"}
YAML
"$uavnav" sweep --config "$work/sweep.yaml" --out "$work/slurm_out" --slurm > "$work/submit_line.txt"
grep -q -- '--dependency=afterok:' "$work/submit_line.txt"
grep -q -- '#SBATCH --array=0-1%2' "$work/slurm_out/slurm/train.sbatch"
ids="$(bash "$work/slurm_out/slurm/submit.sh")"
jobs="$ids"
echo "submitted: $ids"
merge_id="${ids##* }"
state=""
for _ in $(seq 600); do
  state="$(scontrol show job "$merge_id" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | cut -d= -f2)"
  case "$state" in COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY) break ;; esac
  if scontrol show job "$merge_id" 2>/dev/null | grep -q 'Reason=DependencyNeverSatisfied'; then
    state="DependencyNeverSatisfied"; break
  fi
  sleep 0.2
done
[ "$state" = COMPLETED ] || { echo "FAIL: merge job $merge_id ended as '$state'"; exit 1; }
for id in $ids; do
  scontrol show job "$id" | grep -o 'JobState=[A-Z_]*' | grep -vq 'JobState=COMPLETED' &&
    { echo "FAIL: job $id did not complete"; scontrol show job "$id"; exit 1; }
done
jobs=""

# The same sweep on this machine gives the same merged bench (timing aside).
"$uavnav" sweep --config "$work/sweep.yaml" --out "$work/local_out" --local 2 > /dev/null
cmp "$work/slurm_out/bench/episodes.csv" "$work/local_out/bench/episodes.csv"
python3 - "$work/slurm_out/bench/summary.json" "$work/local_out/bench/summary.json" <<'PY'
import json, sys
def untimed(x):  # without timing, and without the checkpoint paths (two output folders)
    if isinstance(x, dict):
        return {k: untimed(v) for k, v in x.items() if k not in ("ms_per_step", "checkpoint")}
    if isinstance(x, list):
        return [untimed(v) for v in x]
    return x
a, b = (untimed(json.load(open(p))) for p in sys.argv[1:3])
assert a == b, "slurm and local summaries differ"
m = a["methods"]["tiny_sac"]
assert [s["seed"] for s in m["seeds"]] == [1, 2], m["seeds"]
assert m["episodes"] == 12 and len(m["success_rate_ci95"]) == 2
PY
echo "PASS: the Slurm sweep ($ids) equals the local one"
