#!/usr/bin/env bash
# A real single-node Slurm for `finerl grid --backend slurm` (ctest: slurm_grid; docs/cluster.md, "Testing").
#
#   tests/slurm/slurm-test.sh FINERL_EXE [SOURCE_DIR]
#
# Starts munged, slurmctld and slurmd (Debian's munge and slurm-wlm) on localhost from a slurm.conf generated in a
# temp dir (its own munge key and socket, its own ports: nothing of a system Slurm or munge is touched), then:
#   1. submits tests/slurm/plan.yaml (4 cells) with --backend slurm --requeue;
#   2. cancels cell 1 mid-run (scancel: SIGTERM) and sends cell 3 the ahead-of-the-limit SIGUSR1 that the
#      script's --signal asks Slurm for (scancel --batch --signal=USR1): cell 3 checkpoints and the script
#      requeues it; cell 1 stays stopped;
#   3. checks --status (3 done, 1 stopped by SIGTERM), resubmits with --resubmit (cell 1 only), waits;
#   4. checks that cells 1 and 3 have the metrics of uninterrupted local runs (wall-clock columns aside).
# The daemons are stopped on exit. Exit 77 (ctest: skipped) only where the daemons cannot be started: not root,
# or the packages missing (scripts/install-deps.sh installs them), or FINERL_SLURM_TEST=skip. Where they can
# (CI: root on Debian 12 with the deps installed), every failure is a failure.
set -uo pipefail

exe=${1:?usage: slurm-test.sh FINERL_EXE [SOURCE_DIR]}
src=${2:-$(cd "$(dirname "$0")/../.." && pwd)}
plan=$src/tests/slurm/plan.yaml
start_s=$(date +%s)

skip() {
  echo "slurm-test: SKIPPED: $*"
  exit 77
}
fail() {
  echo "slurm-test: FAILED: $*" >&2
  exit 1
}
log() { echo "[slurm-test +$(($(date +%s) - start_s))s] $*"; }

[ "${FINERL_SLURM_TEST:-}" = skip ] && skip "FINERL_SLURM_TEST=skip"
for c in munged munge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$c" >/dev/null 2>&1 ||
    skip "'$c' is not installed (Debian packages slurm-wlm and munge; scripts/install-deps.sh installs them)"
done
[ "$(id -u)" -eq 0 ] || skip "starting slurmd needs root (it runs each job as its user)"
[ -x "$exe" ] || fail "no finerl binary at $exe"

tmp=$(mktemp -d /tmp/finerl-slurm-test.XXXXXX) || fail "mktemp"
chmod 755 "$tmp"  # munged wants the socket's folder searchable by all
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/work"
chmod 755 "$tmp/munge"
pids=()

show_logs() {
  for f in "$tmp"/*.log "$tmp"/munge/munged.log "$tmp"/*.stdout; do
    [ -s "$f" ] && { echo "---- $f (last 30 lines)"; tail -n 30 "$f"; }
  done
  for f in "$tmp"/work/*/.grid/slurm/*.out; do
    [ -s "$f" ] && { echo "---- $f"; tail -n 20 "$f"; }
  done
}

cleanup() {
  local rc=$?
  if [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ]; then
    scancel --user="$(id -un)" >/dev/null 2>&1 || true
    sleep 1
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null || true; done
  [ -f "$tmp/munge/munged.pid" ] && kill "$(cat "$tmp/munge/munged.pid")" 2>/dev/null
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 77 ]; then show_logs; fi
  rm -rf "$tmp"
  log "daemons stopped; exit $rc"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# Two free TCP ports next to each other (a system Slurm keeps 6817/6818).
port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
for _ in $(seq 1 50); do
  ctld_port=$((20000 + RANDOM % 20000))
  port_free "$ctld_port" && port_free $((ctld_port + 1)) && break
done
d_port=$((ctld_port + 1))

dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/munged.seed" --log-file="$tmp/munge/munged.log" ||
  fail "munged did not start (log: $(tail -n 3 "$tmp/munge/munged.log" 2>/dev/null))"

cpus=$(nproc)
mem_mb=$(awk '/MemTotal/ { print int($2 / 1024 * 0.9) }' /proc/meminfo)
cat >"$tmp/slurm.conf" <<EOF
ClusterName=finerltest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/munge.socket,cred_expire=10
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
DefMemPerCPU=500
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
KillWait=30
MinJobAge=600
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -D -c >"$tmp/slurmctld.stdout" 2>&1 &
pids+=($!)
slurmd -D -N localhost >"$tmp/slurmd.stdout" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 1 60); do
  state=$(sinfo -h -o %t 2>/dev/null | head -n 1)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || fail "the test Slurm did not come up (node state '$state')"
log "Slurm up: slurmctld :$ctld_port, slurmd :$d_port, node localhost with $cpus CPUs, ${mem_mb} MB"

out=$tmp/work/runs
ref=$tmp/work/ref
g() { "$exe" grid --plan "$plan" --out "$out" "$@"; }
cell_dir() { "$exe" grid --plan "$plan" --out "$out" --list --cell "$1" | awk -F'\t' '/^[0-9]/ { print $2 }'; }
rows() { [ -f "$out/$1/metrics.csv" ] && wc -l <"$out/$1/metrics.csv" || echo 0; }
# Waits (up to $2 s) until squeue lists no task of job $1 that is pending or running.
wait_job() {
  local t=0
  while [ $t -lt $(($2 * 5)) ]; do
    if ! squeue -h -r -j "$1" -t PENDING,RUNNING,CONFIGURING,COMPLETING,REQUEUED 2>/dev/null | grep -q .; then
      return 0
    fi
    sleep 0.2
    t=$((t + 1))
  done
  squeue -r -j "$1"
  fail "job $1 did not end within $2 s"
}
# Waits (up to 60 s) until cell folder $1 has at least $2 metrics lines (header + rows): it runs.
wait_rows() {
  for _ in $(seq 1 600); do
    [ "$(rows "$1")" -ge "$2" ] && return 0
    sleep 0.1
  done
  fail "cell $1 never reached $2 metrics lines"
}

c1=$(cell_dir 1)
c3=$(cell_dir 3)
[ -n "$c1" ] && [ -n "$c3" ] || fail "cannot list the plan's cells"

# 1. Submit the whole plan.
sub=$(g --backend slurm --time 0:10:00 --mem 500M --requeue --sbatch-arg=--comment=finerl-test 2>&1) ||
  fail "submission failed: $sub"
echo "$sub"
job=$(sed -n 's/^\[grid\] submitted job \([0-9]*\):.*/\1/p' <<<"$sub")
[ -n "$job" ] || fail "no job id in the submission's output"
grep -q "\"job_id\": \"$job\"" "$out/.grid/slurm.json" || fail "job $job not recorded in .grid/slurm.json"
script=$out/.grid/slurm/submit-1.sbatch
grep -q -- "--array=0-3$" "$script" && grep -q -- "--signal=B:USR1@150" "$script" &&
  grep -q -- "--comment=finerl-test" "$script" || fail "unexpected script $script: $(cat "$script")"
log "submitted job $job (4 cells)"

# 2. Cell 1 cancelled mid-run (SIGTERM); cell 3 told to stop ahead of its limit (SIGUSR1), requeued by the script.
wait_rows "$c1" 4
scancel "${job}_1" || fail "scancel ${job}_1"
log "cancelled ${job}_1 at $(($(rows "$c1") - 1)) evaluations"
wait_rows "$c3" 4
scancel --batch --signal=USR1 "${job}_3" || fail "scancel --signal=USR1 ${job}_3"
log "sent SIGUSR1 to ${job}_3 at $(($(rows "$c3") - 1)) evaluations"
# The script requeues it; a requeued batch job waits for its old credential to expire (cred_expire above: 10 s
# here, 120 s by default) and then for a pass of the scheduler (sched_interval: 2 s here, 60 s by default).
st=""
for _ in $(seq 1 100); do
  st=$(squeue -h -r -j "${job}_3" -o %T 2>/dev/null)
  [ "$st" = PENDING ] && break
  sleep 0.2
done
[ "$st" = PENDING ] || fail "cell 3 was not requeued after SIGUSR1 (squeue state '$st')"
log "${job}_3 requeued"
wait_job "$job" 120
log "job $job ended"

grep -q "interrupted by SIGTERM" "$out/$c1/log.txt" || fail "cell 1 was not stopped by SIGTERM: $(cat "$out/$c1/log.txt")"
grep -q '"signal": "SIGTERM"' "$out/$c1/status.json" || fail "cell 1 status: $(cat "$out/$c1/status.json")"
grep -q "interrupted by SIGUSR1" "$out/$c3/log.txt" || fail "cell 3 was not stopped by SIGUSR1: $(cat "$out/$c3/log.txt")"
grep -q '"state": "finished"' "$out/$c3/status.json" || fail "requeued cell 3 did not finish: $(cat "$out/$c3/status.json")"
grep -q "requeueing ${job}_3" "$out/.grid/slurm/${job}_3.out" || fail "the script did not requeue cell 3"

# 3. Status, then resubmit: only cell 1.
status=$(g --status) || fail "--status failed: $status"
echo "$status"
grep -q "^# 3 done, 0 running, 0 pending, 1 stopped, 0 failed, 0 new" <<<"$status" || fail "unexpected --status counts"
grep -E "^1 +$c1 +stopped .*stopped by SIGTERM" <<<"$status" >/dev/null || fail "cell 1 not reported as stopped by SIGTERM"
grep -q "sacct is unavailable" <<<"$status" || fail "--status did not say that sacct is unavailable"
resub=$(g --resubmit 2>&1) || fail "--resubmit failed: $resub"
echo "$resub"
job2=$(sed -n 's/^\[grid\] submitted job \([0-9]*\):.*/\1/p' <<<"$resub")
[ -n "$job2" ] && grep -q "1 cells (array 1)" <<<"$resub" || fail "--resubmit did not submit exactly cell 1"
grep -q -- "--time=0:10:00" "$out/.grid/slurm/submit-2.sbatch" || fail "--resubmit did not reuse --time"
wait_job "$job2" 120
grep -q '"state": "finished"' "$out/$c1/status.json" || fail "resubmitted cell 1 did not finish: $(cat "$out/$c1/status.json")"
status=$(g --status) || fail "--status failed: $status"
echo "$status"
grep -q "^# 4 done, 0 running, 0 pending, 0 stopped, 0 failed, 0 new" <<<"$status" || fail "not all cells done"
again=$(g --resubmit 2>&1) || fail "second --resubmit failed: $again"
grep -q "nothing to submit" <<<"$again" || fail "finished cells were submitted again: $again"
log "resubmitted cell 1 as job $job2; all 4 cells done"

# 4. The interrupted cells against uninterrupted local runs.
"$exe" grid --plan "$plan" --out "$ref" --cell 1 --cell 3 --jobs 2 >"$tmp/ref.log" 2>&1 || fail "local reference run: $(cat "$tmp/ref.log")"
strip() { awk -F, -v OFS=, '{ NF -= 2; print }' "$1"; }  # without steps_per_s, wall_time_s (the last two)
for c in "$c1" "$c3"; do
  head -n 1 "$out/$c/metrics.csv" | grep -q ',steps_per_s,wall_time_s$' || fail "metrics.csv columns changed"
  if ! diff <(strip "$out/$c/metrics.csv") <(strip "$ref/$c/metrics.csv") >"$tmp/diff.txt"; then
    cat "$tmp/diff.txt"
    fail "$c: the interrupted and resumed run's metrics differ from the uninterrupted run's"
  fi
  log "$c: $(($(wc -l <"$out/$c/metrics.csv") - 1)) metrics rows equal to the uninterrupted run's"
done
log "PASSED"
