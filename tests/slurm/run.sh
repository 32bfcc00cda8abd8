#!/usr/bin/env bash
# The Slurm launcher against a real one-node Slurm cluster (Debian's slurm-wlm and munge), started
# here on localhost with two CPUs and stopped at the end:
#   1. a 4-case tiny sweep through --launcher slurm gives the local launcher's angles bit for bit;
#   2. a task cancelled while queued is reported by case, and a rerun submits that case alone;
#   3. --no-submit writes the script only; submitted by hand, a rerun follows and collects it.
# Usage: tests/slurm/run.sh path/to/repose. The cluster's daemons need root: not root, the script
# runs itself again through sudo when sudo needs no password. Missing packages are installed as
# toolchain/install-deps.sh installs (apt-get update, then install). Exit 0 passed, 1 failed, 77
# skipped (no root, or the packages cannot be installed here; the message says which, and
# run-tests.sh reports it as a skip, not a pass). Under CI (CI=true) a stage that cannot run fails
# (exit 1) with a line saying why.
set -euo pipefail

repose="$(realpath "$1")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
failures=0

say() { echo "slurm-test: $*"; }
fail() { say "FAILED: $*"; failures=$((failures + 1)); }

# The stage cannot run here: a skip (77), or under CI a failure.
cannot_run() {
  if [ "${CI:-}" = true ]; then
    say "FAILED: $1 (CI=true: a stage that cannot run fails)"
    exit 1
  fi
  say "SKIPPED: $1"
  exit 77
}

# --- root -------------------------------------------------------------------------------------
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    say "not root: running again through sudo"
    exec sudo -n env CI="${CI:-}" PATH="$PATH" "$0" "$repose"
  fi
  cannot_run "the one-node cluster (munge, slurmctld, slurmd) needs root, and sudo is not available without a password"
fi

scratch="$(mktemp -d /tmp/repose-slurm-XXXXXX)"

# --- the packages -----------------------------------------------------------------------------
if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  if ! "$root/toolchain/apt-install.sh" "$scratch/apt.log" slurm-wlm munge; then
    cp "$scratch/apt.log" /tmp/repose-slurm-apt.log 2>/dev/null || true
    rm -rf "$scratch"
    cannot_run "slurm-wlm and munge are not installed and cannot be installed here (apt output: /tmp/repose-slurm-apt.log)"
  fi
  if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    rm -rf "$scratch"
    cannot_run "slurm-wlm and munge are installed but slurmctld or munged is not on PATH"
  fi
fi

# --- the cluster ------------------------------------------------------------------------------
started_munge=0
cleanup() {
  for pidfile in "$scratch/slurmd.pid" "$scratch/slurmctld.pid"; do
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  if [ "$started_munge" -eq 1 ] && [ -f /run/munge/munged.pid ]; then kill "$(cat /run/munge/munged.pid)" 2>/dev/null || true; fi
  sleep 1
  rm -rf "$scratch"
}
trap cleanup EXIT

mkdir -p /run/munge && chown munge:munge /run/munge
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  su -s /bin/sh munge -c /usr/sbin/munged
  started_munge=1
  sleep 1
fi
munge -n | unmunge | grep -q 'STATUS: *Success' || { say "FAILED: munge does not work"; exit 1; }

mkdir -p "$scratch/spool/ctld" "$scratch/spool/d"
cat >"$scratch/slurm.conf" <<CONF
ClusterName=repose-test
SlurmctldHost=localhost
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SlurmUser=root
SlurmdUser=root
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
StateSaveLocation=$scratch/spool/ctld
SlurmdSpoolDir=$scratch/spool/d
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
NodeName=localhost CPUs=2 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$scratch/slurm.conf"
slurmctld -f "$SLURM_CONF" -i
slurmd -f "$SLURM_CONF"
for _ in $(seq 1 30); do
  sinfo -h -o '%T' 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o '%T' | grep -q idle || { say "FAILED: the node never became idle"; cat "$scratch"/slurm*.log; exit 1; }
say "cluster up: $(sinfo -h -o '%N %c CPUs %T')"

reduced=(--set repose.scale=0.15 --set repose.cylinder_height=1.0 --set repose.settle_time=0.1
         --set simulation.duration=0.25)
cd "$scratch"

# --- 1. the same angles as the local launcher --------------------------------------------------
"$repose" sweep --d 0,7.6 --seeds 1,2 "${reduced[@]}" --jobs 2 --out local >local.txt
if "$repose" sweep --d 0,7.6 --seeds 1,2 "${reduced[@]}" --launcher slurm --out cluster >cluster.txt; then
  grep -q 'slurm: submitted job [0-9]* (4 tasks)' cluster.txt || fail "no 4-task array was submitted"
  python3 "$here/same_angles.py" local/cases cluster/cases || fail "the Slurm sweep's angles differ from the local one's"
  [ -f cluster/slurm/array_1.sh ] || fail "no array script in DIR/slurm"
else
  fail "the Slurm sweep failed: $(tail -3 cluster.txt)"
fi

# --- 2. a cancelled task: reported by case; a rerun submits it alone -------------------------------
long=(--set repose.scale=0.15 --set repose.cylinder_height=1.0 --set repose.settle_time=0.1
      --set simulation.duration=4)
"$repose" sweep --d 0,7.6 --seeds 1,2 "${long[@]}" --launcher slurm --out cancel >cancel.txt 2>&1 &
sweep_pid=$!
job=""
for _ in $(seq 1 60); do
  job="$(squeue -h -o '%F' -n "$(grep -o 'repose-sweep-[0-9a-f]*-1' cancel/slurm/array_1.sh 2>/dev/null || echo none)" | head -1)"
  [ -n "$job" ] && break
  sleep 0.5
done
if [ -z "$job" ]; then
  fail "the cancel sweep's job never appeared in squeue"
else
  scancel "${job}_3"
  status=0
  wait "$sweep_pid" || status=$?
  [ "$status" -eq 3 ] || fail "the sweep with a cancelled task exited $status, expected 3"
  grep -q 'seed 2: FAILED (task [0-9_]* left the queue without running (cancelled)' cancel.txt ||
    grep -q 'seed 2: FAILED (task [0-9_]* ended without an exit status' cancel.txt ||
    fail "the cancelled task was not reported by case: $(grep -c FAILED cancel.txt) FAILED lines"
  "$repose" sweep --d 0,7.6 --seeds 1,2 "${long[@]}" --launcher slurm --out cancel >rerun.txt 2>&1 ||
    fail "the rerun failed: $(tail -3 rerun.txt)"
  grep -q '3 cases done, 1 to run' rerun.txt || fail "the rerun did not find 3 cases done and 1 to run"
  grep -q 'slurm: submitted job [0-9]* (1 tasks)' rerun.txt || fail "the rerun did not submit the one case alone"
  [ "$(wc -l <cancel/slurm/array_2.cases)" -eq 1 ] || fail "array_2.cases does not hold one case"
  grep -q '4 of 4 cases done' rerun.txt || fail "the rerun did not finish the sweep"
fi

# --- 3. --no-submit, then by hand -----------------------------------------------------------------
"$repose" sweep --d 0 --seeds 1 "${reduced[@]}" --launcher slurm --no-submit --out byhand >byhand.txt
grep -q 'slurm: wrote .*array_1.sh (1 tasks); submit it with' byhand.txt || fail "--no-submit did not say what it wrote"
[ -z "$(squeue -h -o '%j' | grep repose-sweep || true)" ] || fail "--no-submit submitted a job"
sbatch --parsable byhand/slurm/array_1.sh >/dev/null
"$repose" sweep --d 0 --seeds 1 "${reduced[@]}" --launcher slurm --out byhand >byhand2.txt ||
  fail "collecting the hand-submitted array failed: $(tail -3 byhand2.txt)"
grep -q '1 of 1 case done' byhand2.txt || fail "the hand-submitted case was not collected"
grep -q 'slurm: submitted job' byhand2.txt && fail "the rerun submitted the hand-submitted case again"

if [ "$failures" -ne 0 ]; then
  say "$failures check(s) failed"
  exit 1
fi
say "passed (Slurm $(sinfo --version | cut -d' ' -f2))"
