#!/usr/bin/env bash
# A real one-node Slurm on localhost (issue 12): install slurm-wlm and munge from Debian if needed,
# start munged, slurmctld and slurmd on private paths and ports, submit a 4-shard array of a small
# Fig. 6 and of a small sweep with sbatch (deploy/slurm/windup-array.sbatch, as a user would), the
# shards and the merge running the bundled CLI (built here, node alone), wait (bounded), merge, and
# compare byte for byte with single-process runs of the TypeScript sources under tsx. The daemons started
# here are stopped by their pids on exit. When the scheduler cannot start on this machine the script
# says so in one line and exits 0, or 1 with WINDUP_STRICT_SLURM=1. A wrong merge always fails.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
STRICT=${WINDUP_STRICT_SLURM:-0}
WAIT_SECONDS=${WINDUP_SLURM_WAIT:-150}
cannot() {
  echo "slurm-ci: Slurm cannot start on this machine ($1); skipped"
  [ "$STRICT" = 1 ] && exit 1
  exit 0
}

if ! command -v slurmctld >/dev/null 2>&1 || ! command -v munged >/dev/null 2>&1; then
  [ "$(id -u)" = 0 ] || cannot "slurm-wlm and munge are not installed and this is not root"
  { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge; } >/dev/null 2>&1 \
    || cannot "apt-get install slurm-wlm munge failed"
fi
[ "$(id -u)" = 0 ] || cannot "the daemons run as root here and this is not root"

S=$(mktemp -d /tmp/windup-slurm.XXXXXX)
PIDS=()
cleanup() {
  for p in "${PIDS[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${PIDS[@]}"; do wait "$p" 2>/dev/null || true; done
  rm -rf "$S"
}
trap cleanup EXIT
mkdir -p "$S/ctld" "$S/spool" "$S/log" "$S/out"
dd if=/dev/urandom of="$S/munge.key" bs=1024 count=1 2>/dev/null
chmod 600 "$S/munge.key"
munged -F -f -S "$S/munge.sock" --key-file="$S/munge.key" --log-file="$S/log/munged.log" --pid-file="$S/munged.pid" \
  --seed-file="$S/munged.seed" >"$S/log/munged.out" 2>&1 &
PIDS+=($!)

HOST=$(hostname -s)
export SLURM_CONF="$S/slurm.conf"
cat >"$SLURM_CONF" <<CONF
ClusterName=windupci
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$S/munge.sock
StateSaveLocation=$S/ctld
SlurmdSpoolDir=$S/spool
SlurmctldPidFile=$S/slurmctld.pid
SlurmdPidFile=$S/slurmd.pid
SlurmctldLogFile=$S/log/slurmctld.log
SlurmdLogFile=$S/log/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobCompType=jobcomp/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=2 RealMemory=4000 State=UNKNOWN
PartitionName=ci Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
for _ in $(seq 20); do [ -S "$S/munge.sock" ] && break; sleep 0.25; done
[ -S "$S/munge.sock" ] || cannot "munged did not start: $(tail -n 1 "$S/log/munged.out" 2>/dev/null)"
slurmctld -D -f "$SLURM_CONF" >"$S/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -f "$SLURM_CONF" -N "$HOST" >"$S/log/slurmd.out" 2>&1 &
PIDS+=($!)
up=0
for _ in $(seq 40); do
  if [ "$(sinfo -h -N -o %t 2>/dev/null)" = idle ]; then up=1; break; fi
  sleep 0.5
done
[ "$up" = 1 ] || cannot "the node did not come up idle: $(grep -h error "$S"/log/slurm*.log 2>/dev/null | grep -v pmix | tail -n 1)"
echo "slurm-ci: one-node Slurm $(sinfo -V | cut -d' ' -f2) up on $HOST (munged, slurmctld, slurmd: pids ${PIDS[*]})"

WINDUP=("$ROOT/node_modules/.bin/tsx" "$ROOT/src/cli/windup.ts")
# The shards (through the sbatch script's WINDUP_CLI, passed to the tasks by --export) and the
# merges run the bundle: a fresh one, so no stale dist-cli/ is tested.
"$ROOT/node_modules/.bin/tsx" "$ROOT/src/cli/bundle.ts" "$S/dist" >/dev/null
export WINDUP_CLI="$S/dist/windup.mjs"
BUNDLE=(node "$WINDUP_CLI")
FIG6=(experiment fig6 --runs 4 --trials 3 --extras off --dt 0.0004 --workers 1)
SWEEP=(sweep --creature public/creatures/luxo.json --gait public/gaits/luxo-hop.json --param joints.A2.actuator.kp --from 0.02 --to 0.2
  --steps 8 --duration 1 --workers 1)
# Both arrays at once (the node runs two tasks at a time); the single-process runs meanwhile.
j1=$(sbatch --parsable --array=0-3 --export=ALL,WINDUP_CLI="$WINDUP_CLI" -o "$S/log/fig6-%a.out" deploy/slurm/windup-array.sbatch "${FIG6[@]}" --out "$S/out/fig6-shards")
j2=$(sbatch --parsable --array=0-3 --export=ALL,WINDUP_CLI="$WINDUP_CLI" -o "$S/log/sweep-%a.out" deploy/slurm/windup-array.sbatch "${SWEEP[@]}" --out "$S/out/sweep-shards")
"${WINDUP[@]}" "${FIG6[@]}" --out "$S/out/fig6-one" >"$S/out/fig6-one.json" 2>/dev/null
"${WINDUP[@]}" "${SWEEP[@]}" --out "$S/out/sweep-one" >"$S/out/sweep-one.json" 2>/dev/null
t=0
while [ -n "$(squeue -h -j "$j1,$j2" 2>/dev/null)" ]; do
  [ "$t" -lt "$WAIT_SECONDS" ] || { echo "slurm-ci: the arrays $j1, $j2 did not finish within $WAIT_SECONDS s"; squeue; exit 1; }
  sleep 1; t=$((t + 1))
done
for job in fig6 sweep; do
  missing=$("${BUNDLE[@]}" merge "$S/out/$job-shards" --list-missing)
  if [ -n "$missing" ]; then echo "slurm-ci: $job shards missing: $missing"; cat "$S"/log/"$job"-*.out; exit 1; fi
  "${BUNDLE[@]}" merge "$S/out/$job-shards" --out "$S/out/$job-merged" >"$S/out/$job-merged.json"
done
# Byte for byte; fig6.json and the experiment's summary differ only in their wall time (and the workers that ran it).
cmp "$S/out/fig6-one/fig6.csv" "$S/out/fig6-merged/fig6.csv"
cmp "$S/out/fig6-one/fig6.svg" "$S/out/fig6-merged/fig6.svg"
cmp <(grep -v '"seconds"' "$S/out/fig6-one/fig6.json") <(grep -v '"seconds"' "$S/out/fig6-merged/fig6.json")
strip='const j=JSON.parse(require("fs").readFileSync(0,"utf8"));for(const k of ["seconds","trialsPerSecond","workers","files"])delete j[k];console.log(JSON.stringify(j))'
cmp <(node -e "$strip" <"$S/out/fig6-one.json") <(node -e "$strip" <"$S/out/fig6-merged.json")
cmp "$S/out/sweep-one/sweep.csv" "$S/out/sweep-merged/sweep.csv"
cmp "$S/out/sweep-one/sweep.svg" "$S/out/sweep-merged/sweep.svg"
cmp <(node -e "$strip" <"$S/out/sweep-one.json") <(node -e "$strip" <"$S/out/sweep-merged.json")
echo "slurm-ci: 4-shard sbatch arrays of fig6 and sweep (bundled CLI) merged byte-identical to the single-process tsx runs (jobs $j1, $j2, ${t}s waited)"
