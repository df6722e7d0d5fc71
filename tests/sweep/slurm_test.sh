#!/usr/bin/env bash
# The Slurm path for real: start a single-node Slurm (munge + slurmctld + slurmd, everything in a
# temporary folder, nothing installed), emit a small sweep as a job array, submit it, wait,
# collect, and check the summary and the report. Stops the daemons it started (by pid file).
# Skipped (exit 77) where Slurm or munge is not installed (./inhand setup installs both).
#
#   tests/sweep/slurm_test.sh path/to/inhand [source-dir]
set -euo pipefail
bin="$(realpath "${1:?usage: slurm_test.sh path/to/inhand [source-dir]}")"
src="$(realpath "${2:-$(dirname "$0")/../..}")"
for tool in sbatch squeue slurmctld slurmd munged; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not found (install slurm-wlm and munge)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "SKIP: a private Slurm needs root here (SlurmUser=root)"; exit 77; }

work="$(mktemp -d /tmp/inhand-slurm.XXXXXX)"
chmod 0755 "$work"
munge_dir="$work/munge"
mkdir -p "$munge_dir" "$work/state" "$work/spool" "$work/log"
chmod 0700 "$munge_dir"

stop() {
  local rc=$?
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$munge_dir/munged.pid"; do
    if [ -s "$pidfile" ]; then
      local pid; pid="$(cat "$pidfile")"
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$pid" 2>/dev/null || true
    fi
  done
  if [ $rc -ne 0 ]; then
    echo "--- logs (test failed, rc $rc) ---"
    tail -n 30 "$work"/log/* "$munge_dir"/munged.log 2>/dev/null || true
  fi
  rm -rf "$work"
  exit $rc
}
trap stop EXIT

# munge: a private key and socket (no /etc/munge, no /run/munge)
dd if=/dev/urandom of="$munge_dir/munge.key" bs=1024 count=1 status=none
chmod 0400 "$munge_dir/munge.key"
munged --force --key-file="$munge_dir/munge.key" --socket="$munge_dir/munge.socket" \
  --pid-file="$munge_dir/munged.pid" --log-file="$munge_dir/munged.log" \
  --seed-file="$munge_dir/munged.seed"
for _ in $(seq 50); do [ -S "$munge_dir/munge.socket" ] && break; sleep 0.1; done

# Two free TCP ports for slurmctld and slurmd: fixed ports collide with a Slurm already running
# here, or with the daemons of an earlier run of this test that was killed (ctest's timeout kills
# the script, not the daemons it started), and the test then waits for a node that never comes up
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
pick_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 40000))
    [ "$p" != "${ctld_port:-}" ] && port_free "$p" && { echo "$p"; return; }
  done
  echo "FAIL: no free TCP port found for Slurm" >&2
  return 1
}
ctld_port="$(pick_port)"
slurmd_port="$(pick_port)"

cpus="$(nproc)"
cat >"$work/slurm.conf" <<EOF
ClusterName=inhandtest
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$munge_dir/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=localhost CPUs=$cpus RealMemory=4000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF" -N localhost
node_up=0
for _ in $(seq 150); do
  sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)' && { node_up=1; break; }
  sleep 0.2
done
sinfo || true
[ "$node_up" -eq 1 ] || { echo "FAIL: the Slurm node did not come up within 30 s (ports $ctld_port, $slurmd_port)"; exit 1; }

# a small sweep: 2 masses x 2 seeds, short runs, no figures
sweep="$work/shared/sweep"
"$bin" sweep "$src/scenarios/paper/hold_sphere.yaml" --grid object.mass=0.03,0.06 --seeds 1-2 \
  --set duration=1.6 --set outputs.figures=false --out "$sweep" --emit slurm -j 2
script="$sweep/sweep.sbatch"
grep -q '^#SBATCH --array=0-3%2$' "$script"
job="$(sbatch --parsable "$script")"
echo "submitted job array $job"
for _ in $(seq 600); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.5
done
[ -z "$(squeue -h -j "$job")" ] || { echo "FAIL: job $job still queued after 300 s"; squeue; exit 1; }

"$bin" sweep --collect "$sweep"
rows="$(tail -n +2 "$sweep/summary.csv" | grep -c ',complete,')"
[ "$rows" -eq 4 ] || { echo "FAIL: $rows of 4 cases complete"; cat "$sweep/summary.csv"; ls "$sweep/logs"; exit 1; }
ls "$sweep"/logs/slurm-"${job}"_*.out >/dev/null
grep -q '<table id="cases">' "$sweep/report.html"
grep -q 'mass-0.06_seed-2' "$sweep/report.html"
grep -q 'data:image/png;base64,' "$sweep/report.html"
echo "PASS: Slurm job array $job ran 4 cases; summary and report collected"
