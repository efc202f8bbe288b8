#!/usr/bin/env bash
# Usage: slurm_recipe_test.sh OPTILINE SOURCE_DIR WORK_DIR
# Starts munged, slurmctld and slurmd from a minimal configuration in WORK_DIR (ports and files
# of its own, so it can run beside other Slurm instances), submits examples/cluster/
# score-season.sbatch as a 3-task array over a small season with a broken file, merges the
# shards and compares the merged summary byte for byte with a one-process batch; then the same
# with the GNU parallel recipe. Exit 0: pass, 1: fail, 77: skipped (the reason on stdout).
set -uo pipefail
bin="$1"
src="$2"
work="$3"
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }

echo "$(date +%T) start"
for tool in munged munge slurmctld slurmd sbatch scontrol sinfo; do
  command -v "$tool" >/dev/null || skip "$tool is not installed (Debian: slurm-wlm munge)"
done
rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,season/anna,season/ben}
work="$(cd "$work" && pwd)"
cd "$work" || exit 1

cleanup() {
  if [ -f slurm.conf ]; then SLURM_CONF="$work/slurm.conf" scontrol shutdown >/dev/null 2>&1; fi
  sleep 1
  for pidfile in slurmctld.pid slurmd.pid munge/munged.pid; do
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null
  done
}
trap 'cleanup; echo "$(date +%T) stopped"' EXIT

# munge: a fresh key, its own socket.
dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 2>/dev/null
chmod 400 munge/munge.key
chmod 755 munge
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.sock" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed" || skip "munged does not start: $(tail -n 3 munge/munged.log)"
echo probe | munge --socket="$work/munge/munge.sock" | unmunge --socket="$work/munge/munge.sock" \
  >/dev/null 2>&1 || skip "munge credentials do not round-trip"

# Slurm: one node (this host), ports from the process id so parallel runs do not collide.
host="$(hostname -s)"
port=$((20000 + ($$ % 20000) * 2))
cat > slurm.conf <<CONF
ClusterName=optilinetest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF" || skip "slurmctld does not start: $(tail -n 3 slurmctld.log 2>/dev/null)"
slurmd -f "$SLURM_CONF" || skip "slurmd does not start: $(tail -n 3 slurmd.log 2>/dev/null)"
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -qx idle && break
  sleep 0.5
done
sinfo -h -o %T 2>/dev/null | grep -qx idle ||
  skip "the Slurm node never became idle: $(tail -n 3 slurmctld.log slurmd.log 2>/dev/null)"

# The season: four example flights in two pilot folders and one broken file.
cp "$src/examples/sim-free-distance-seed5.igc" season/anna/free.igc
cp "$src/examples/sim-fai-triangle-seed7.igc" season/anna/fai.igc
cp "$src/examples/sim-flat-triangle-seed3.igc" season/ben/flat.igc
cp "$src/examples/sim-out-and-return-seed11.igc" season/ben/oar.igc
echo "not a flight" > season/ben/broken.igc

# The reference: one process.
"$bin" batch xc season -o whole --no-timings >whole.log 2>&1
[ $? -eq 1 ] || fail "one-process batch: expected exit 1 (one broken file): $(cat whole.log)"

echo "$(date +%T) slurm up, one-process batch done"
# The Slurm recipe, as the README gives it (one CPU per task so two run at once here).
# (Polling squeue: sbatch --wait sleeps up to 10 s between its own polls.)
job=$(sbatch --parsable --array=1-3 --cpus-per-task=1 --chdir="$work" \
  --export="ALL,OPTILINE=$bin" "$src/examples/cluster/score-season.sbatch" season slurm \
  --no-timings 2>sbatch.log) || fail "sbatch: $(cat sbatch.log)"
for _ in $(seq 1200); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.25
done
[ -z "$(squeue -h -j "$job" 2>/dev/null)" ] || fail "the array did not finish in 300 s"
grep -q "" score-season-*.log 2>/dev/null && cat score-season-*.log
[ "$(ls -d slurm/shard-*-of-3 | wc -l)" -eq 3 ] || fail "expected 3 shard folders: $(ls slurm)"
"$bin" batch merge slurm/shard-*-of-3 -o slurm/season >merge.log 2>&1
[ $? -eq 1 ] || fail "merge of the Slurm shards: expected exit 1: $(cat merge.log)"
for f in summary.csv summary.json; do
  cmp -s whole/$f slurm/season/$f || fail "Slurm shards merged: $f differs from one process"
done
echo "$(date +%T) slurm: 3 array tasks merged = one-process summary ($(wc -l < whole/summary.csv) lines)"

# The GNU parallel recipe (one machine; several with -S host1,host2).
if command -v parallel >/dev/null; then
  parallel --will-cite -j2 "$bin" batch xc season -o par/shard-{}-of-2 --shard {}/2 --jobs 1 \
    --no-timings ::: 1 2 >parallel.log 2>&1
  "$bin" batch merge par/shard-*-of-2 -o par/season >>parallel.log 2>&1
  for f in summary.csv summary.json; do
    cmp -s whole/$f par/season/$f || fail "GNU parallel shards merged: $f differs: $(cat parallel.log)"
  done
  echo "$(date +%T) parallel: 2 shards merged = one-process summary"
else
  echo "parallel is not installed: its recipe was not run"
fi
exit 0
