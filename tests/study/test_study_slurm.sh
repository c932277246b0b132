#!/bin/bash
# scripts/slurm/study.sbatch on a single-node Slurm cluster started here (munged,
# slurmctld, slurmd from Debian's munge and slurm-wlm, all in a temporary folder, on
# ports of their own): a 4-shard study through the script must merge into the trials,
# every field, of one unsharded run. Exit 77 (ctest: skipped) with the reason
# when the cluster cannot start; every daemon it started is stopped by its PID. Uses
# the domains TWEEZERS_TEST_DOMAIN .. +3 (one per shard).
set -uo pipefail

src=${TWEEZERS_SOURCE_DIR:?}
bin=${TWEEZERS_BIN_DIR:?}
domain=${TWEEZERS_TEST_DOMAIN:-20}
skip() { echo "SKIPPED: $*" >&2; exit 77; }

for t in munged mungekey slurmctld slurmd sbatch sinfo; do
  command -v "$t" >/dev/null || [[ -x /usr/sbin/$t ]] || skip "$t not installed (Debian: munge, slurm-wlm)"
done
export PATH=$PATH:/usr/sbin
[[ -x $bin/tweezers-study ]] || skip "no $bin/tweezers-study"

dir=$(mktemp -d /tmp/tweezers-slurm.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  sleep 1
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  fastdds shm clean >/dev/null 2>&1
  rm -rf "$dir"
}
trap cleanup EXIT

mkdir -p "$dir"/{munge,state,spool,log}
chmod 700 "$dir/munge"
mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 600 "$dir/munge/munge.key"
munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munge/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munge/seed" --force 2>"$dir/log/munged.err" ||
  skip "munged did not start: $(cat "$dir/log/munged.err")"
sleep 0.5
[[ -s $dir/munge/munged.pid ]] && pids+=("$(cat "$dir/munge/munged.pid")")

host=$(hostname -s)
port=$((17000 + domain * 4))
cat >"$dir/slurm.conf" <<CONF
ClusterName=tweezers-test
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
slurmctld -f "$SLURM_CONF" 2>"$dir/log/slurmctld.err" || skip "slurmctld did not start: $(tail -3 "$dir/log/slurmctld.err")"
sleep 1
[[ -s $dir/slurmctld.pid ]] && pids+=("$(cat "$dir/slurmctld.pid")")
slurmd -f "$SLURM_CONF" 2>"$dir/log/slurmd.err" || skip "slurmd did not start: $(tail -3 "$dir/log/slurmd.err")"
sleep 1
[[ -s $dir/slurmd.pid ]] && pids+=("$(cat "$dir/slurmd.pid")")
up=0
for _ in $(seq 30); do
  if sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then up=1; break; fi
  sleep 1
done
((up)) || skip "the node never came up: $(sinfo 2>&1 | tail -2); $(tail -3 "$dir/log/slurmctld.log" 2>/dev/null)"

cat >"$dir/study.yaml" <<YAML
name: slurm
scenarios: [plane_slide]
seed: 4711
variants:
  - name: shipped
  - name: eq10_off
    set: {servo.plane.a: 0}
YAML
cd "$src" || exit 1
export TWEEZERS_BIN_DIR=$bin TWEEZERS_STUDY_DOMAIN=$domain
ids=$(scripts/slurm/study.sbatch submit "$dir/study.yaml" "$dir/out" 4 --trials 4) || {
  echo "FAIL: submit" >&2; exit 1; }
echo "submitted: $ids"
merge=${ids##* }
for _ in $(seq 600); do
  state=$(squeue -h -j "$merge" -o %T 2>/dev/null)
  [[ -z $state ]] && break
  sleep 1
done
[[ -s $dir/out/merged/report.json ]] || {
  echo "FAIL: no merged report" >&2
  tail -5 "$dir"/out/slurm-*.log >&2
  exit 1
}
"$bin/tweezers-study" run "$dir/study.yaml" --trials 4 --domain "$domain" \
  --out "$dir/whole" >/dev/null || { echo "FAIL: the unsharded run" >&2; exit 1; }
if /usr/bin/python3 - "$dir/out/merged/report.json" "$dir/whole/report.json" <<'PY'
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
# Every field of every trial (outcome, times, trace metrics): lockstep repeats per seed.
key = lambda r: [(c["variant"], c["scenario"], t) for c in r["cells"] for t in c["trials"]]
sys.exit(0 if key(a) == key(b) and a["trials"] == b["trials"] else 1)
PY
then
  echo "PASS: 4 Slurm shards merged == the unsharded run, trial by trial, every field"
  exit 0
fi
echo "FAIL: the merged report's trials differ from the unsharded run's" >&2
exit 1
