#!/bin/bash
# CTest operability.slurm: a one-node Slurm cluster on localhost (Debian's slurm-wlm and munge,
# no systemd or cgroups: docs/operability.md), the study of tools/slurm/operability.sbatch
# submitted to it as a job array of 4 shards and a dependent merge, and the merged tables
# compared byte for byte with a single-process run of the same study. Every daemon it starts is
# stopped on the way out (trap), whatever happens.
#
#   tests/planner/operability/operability_slurm.sh LIFTPLAN SOURCE_DIR
#
# Exit 77 (CTest SKIP_RETURN_CODE) with the reason when Slurm cannot run here: not root, the
# packages are missing (.ci/setup installs them), or a daemon does not come up.
set -euo pipefail

liftplan=$1
source_dir=$2
skip() {
  echo "SKIP: $*"
  exit 77
}

[ "$(id -u)" -eq 0 ] || skip "a one-node Slurm needs root to start slurmd (run as root, as the CI does)"
for tool in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (Debian slurm-wlm and munge; .ci/setup installs them)"
done
id munge >/dev/null 2>&1 || skip "no user 'munge' (Debian's munge package creates it)"

tmp=$(mktemp -d /tmp/liftplan-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
cleanup() {
  local code=$?
  for pid_file in "$tmp/slurmd.pid" "$tmp/slurmctld.pid" "$tmp/munge-run/munged.pid"; do
    if [ -s "$pid_file" ]; then
      pid=$(cat "$pid_file")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
  done
  for pid in "${pids[@]}"; do kill -9 "$pid" 2>/dev/null || true; done
  if [ "$code" -ne 0 ] && [ "$code" -ne 77 ]; then
    for log in "$tmp"/*.log "$tmp"/munge/munged.log "$tmp"/out/slurm-*.out; do
      [ -f "$log" ] && { echo "--- $log"; tail -n 30 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit "$code"
}
trap cleanup EXIT INT TERM

# munge: a fresh key and a daemon of our own on its own socket.
# The key (mode 400) in a folder of munge's own; the socket in one everybody may enter.
mkdir -p "$tmp/munge" "$tmp/munge-run"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1 count=128 status=none
chown -R munge: "$tmp/munge" "$tmp/munge-run"
chmod 700 "$tmp/munge"
chmod 755 "$tmp/munge-run"
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge-run/munge.sock
runuser -u munge -- munged --key-file="$tmp/munge/munge.key" --socket="$socket" \
  --pid-file="$tmp/munge-run/munged.pid" --log-file="$tmp/munge/munged.log" \
  --seed-file="$tmp/munge/munged.seed" || skip "munged does not start: $(tail -n 3 "$tmp/munge/munged.log" 2>/dev/null)"

# Two free ports for slurmctld and slurmd.
read -r port_ctld port_d < <(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=liftplan-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port_ctld
SlurmdPort=$port_d
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SchedulerParameters=sched_interval=1
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc)
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -i || skip "slurmctld does not start: $(tail -n 3 "$tmp/slurmctld.log" 2>/dev/null)"
slurmd || skip "slurmd does not start: $(tail -n 3 "$tmp/slurmd.log" 2>/dev/null)"
up=0
for _ in $(seq 100); do
  if [ "$(sinfo -h -o %T 2>/dev/null)" = "idle" ]; then up=1; break; fi
  sleep 0.2
done
[ "$up" -eq 1 ] || skip "the node did not come up idle: $(sinfo 2>&1 | tail -n 2)"
echo "slurm: node $host idle"

# The study: 8 cases of the hold step, 20 s each at 0.01 s, in 4 shards.
scene=$source_dir/scenes/fpso_lift_in_waves.yaml
study=(--step hold --hs 1m:2m:1m --tp 8s:10s:2s --heading 90deg:180deg:90deg --duration 20s --dt 0.01s)
ids=$(LIFTPLAN=$liftplan "$source_dir/tools/slurm/operability.sbatch" submit 4 "$scene" "$tmp/out" "${study[@]}")
echo "$ids"
array=$(echo "$ids" | awk '/^array/ {print $2}')
merge=$(echo "$ids" | awk '/^merge/ {print $2}')
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$array,$merge" 2>/dev/null)" ] || { echo "FAIL: the jobs did not end within 120 s"; squeue; exit 1; }
state=$(scontrol show job "$merge" | grep -o 'JobState=[A-Z_]*')
[ "$state" = "JobState=COMPLETED" ] || { echo "FAIL: the merge job ended with $state"; exit 1; }
for k in 1 2 3 4; do
  [ -f "$tmp/out/shard-$k/study.json" ] || { echo "FAIL: shard $k wrote no study"; exit 1; }
done

"$liftplan" operability "$scene" "${study[@]}" --out "$tmp/single" 2>"$tmp/single.log"
for f in operability.json operability.csv operability.html; do
  cmp "$tmp/out/$f" "$tmp/single/$f" || { echo "FAIL: $f of the Slurm run differs from the single run's"; exit 1; }
done
echo "slurm: 4 array tasks and the merge give the single run's tables byte for byte"
