#!/usr/bin/env bash
# ctest SlurmSweep (label slurm): a sweep through a real Slurm cluster, started and stopped here.
#   tests/slurm/test_slurm_sweep.sh GRADER_SIM SOURCE_DIR WORK_DIR
# Starts a single-node cluster (scripts/slurm/local-cluster.sh), then:
#   1. submits a 4-task sweep (scripts/slurm/sweep.sbatch); its merged sweep.csv must be the bytes
#      of `grader-sim sweep -j 1` of the same file;
#   2. requeues a finished task: merge must report the shard written twice;
#   3. submits with one task killed (SIGKILL): the merge job must be cancelled and merge must
#      refuse, naming the missing shard; re-submitting that index alone (--array=2) must complete
#      the sweep, to the same bytes;
# and stops the cluster on every exit, checking that none of its processes is left.
# Exit 77 (ctest: skipped) only when the Slurm packages are not installed.
set -euo pipefail
BIN=$(readlink -f "$1") SRC=$(readlink -f "$2") WORK=$3
PATH=$PATH:/usr/sbin
for b in munged slurmctld slurmd sbatch; do
  command -v "$b" >/dev/null || { echo "SKIPPED: $b not found; install the Debian packages slurm-wlm and munge (scripts/setup.sh)"; exit 77; }
done

# One cluster on this host at a time, whichever checkout or build runs the test: the others wait.
exec 9>/tmp/grader-sim-slurm-test.lock
flock -w 600 9 || { echo "FAIL: another Slurm test held /tmp/grader-sim-slurm-test.lock for 600 s"; exit 1; }

rm -rf "$WORK"
mkdir -p "$WORK"
WORK=$(readlink -f "$WORK")
CLUSTER=(bash "$SRC/scripts/slurm/local-cluster.sh" --dir "$WORK/cluster" --port 16917)
CONF=$WORK/cluster/slurm.conf
sl() { SLURM_CONF=$CONF "$@"; }
fail() { echo "FAIL: $*"; exit 1; }
trap 'echo "FAIL: line $LINENO: $BASH_COMMAND (exit $?)"' ERR

finish() {
  local rc=$? pids left
  pids=$(cat "$WORK"/cluster/run/*.pid 2>/dev/null | tr '\n' ' ')
  [ "$rc" -eq 0 ] || { echo "--- slurmctld log (tail)"; tail -n 20 "$WORK/cluster/log/slurmctld.log" 2>/dev/null || true; }
  "${CLUSTER[@]}" stop || rc=1
  echo "cluster stopped (at ${SECONDS} s)"
  for p in $pids; do kill -0 "$p" 2>/dev/null && { echo "FAIL: daemon $p still running after stop"; rc=1; }; done
  # The jobs' processes carry this cluster's SLURM_CONF (sbatch exports the environment).
  left=$(grep -lzxF "SLURM_CONF=$CONF" /proc/[0-9]*/environ 2>/dev/null | tr -dc '0-9\n' | tr '\n' ' ' || true)
  [ -z "$left" ] || { echo "FAIL: job processes left running: $left"; rc=1; }
  exit "$rc"
}
trap finish EXIT
"${CLUSTER[@]}" --timeout 60 start

# Four short runs (1 s of simulated time each), so the whole test costs seconds of CPU.
cat >"$WORK/base.xml" <<'XML'
<scenario name="base" duration="1" output_dt="0.1">
  <terrain type="slope" grade_percent="5" surface="dry_clay_loam"/>
  <hydraulics config="none"/>
  <schedule><at t="0" gear="1" throttle="100" awd="0"/></schedule>
</scenario>
XML
cat >"$WORK/sweep.xml" <<'XML'
<sweep name="slurm" base="base.xml">
  <vary name="schedule.throttle" values="40 60 80 100"/>
  <output column="displacement_x_m"/><output column="max_speed_kmh"/>
</sweep>
XML
"$BIN" sweep "$WORK/sweep.xml" -q -j 1 -o "$WORK/ref"

SUBMIT=(sl bash "$SRC/scripts/slurm/sweep.sbatch" --shards 4 --time 0:05:00 --merge-time 0:05:00 --cpus-per-task 1)
# Job ids from sweep.sbatch's line "... array job J (...), merge job M (...)".
submit() {
  local line
  line=$("${SUBMIT[@]}" "$@")
  echo "$line"
  JOB=$(sed -n 's/.*array job \([0-9]*\) .*/\1/p' <<<"$line")
  MERGE=$(sed -n 's/.*merge job \([0-9]*\) .*/\1/p' <<<"$line")
  [ -n "$JOB" ] && [ -n "$MERGE" ] || fail "no job ids in: $line"
}
# Waits (at most 180 s: four 1-s runs on two CPUs take seconds) until the jobs left the queue.
wait_jobs() {
  local t0=$SECONDS
  while [ -n "$(sl squeue -h -j "$1" 2>/dev/null)" ]; do
    [ $((SECONDS - t0)) -lt 180 ] || { sl squeue; fail "jobs $1 still queued after 180 s"; }
    sleep 0.5
  done
}
state() { sl scontrol show job -o "$1" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' ' | sed 's/ $//'; }
expect_state() { [ "$(state "$1")" = "$2" ] || fail "job $1: state $(state "$1"), expected $2"; }

echo "== 1. a 4-task array and its merge job (at ${SECONDS} s)"
submit -o "$WORK/ok" "$WORK/sweep.xml"
wait_jobs "$JOB,$MERGE"
expect_state "$JOB" COMPLETED
expect_state "$MERGE" COMPLETED
cmp "$WORK/ok/sweep.csv" "$WORK/ref/sweep.csv" || fail "merged sweep.csv differs from sweep -j 1"
[ "$(wc -l <"$WORK/ok/sweep.csv")" -eq 5 ] || fail "expected a header and 4 rows in $WORK/ok/sweep.csv"

echo "== 2. a finished task requeued: its shard is written twice (at ${SECONDS} s)"
sl scontrol requeue "${JOB}_1"
sl scontrol update jobid="${JOB}_1" StartTime=now  # a requeued job otherwise waits ~2 min
wait_jobs "${JOB}_1"
expect_state "${JOB}_1" COMPLETED
"$BIN" merge "$WORK/ok/shards" -o "$WORK/ok2" 2>"$WORK/merge2.err" || fail "merge after a requeue: $(cat "$WORK/merge2.err")"
cat "$WORK/merge2.err"
grep -q "shard 1 written 2 times (job ${JOB}_1 on .*, then job ${JOB}_1 restart 1 on " "$WORK/merge2.err" ||
  fail "merge did not report shard 1 written twice"
cmp "$WORK/ok2/sweep.csv" "$WORK/ref/sweep.csv" || fail "sweep.csv after a requeue differs from sweep -j 1"

echo "== 3. task 2 killed: merge refuses and names it; --array=2 completes the sweep (at ${SECONDS} s)"
cat >"$WORK/killed-at-2" <<SH
#!/bin/sh
# grader-sim, except that array task 2 is killed (SIGKILL) before it writes anything.
[ "\${SLURM_ARRAY_TASK_ID:-}" = 2 ] && kill -KILL \$\$
exec "$BIN" "\$@"
SH
chmod +x "$WORK/killed-at-2"
submit -o "$WORK/fail" --bin "$WORK/killed-at-2" "$WORK/sweep.xml"
wait_jobs "$JOB,$MERGE"
expect_state "${JOB}_2" FAILED
for i in 0 1 3; do expect_state "${JOB}_$i" COMPLETED; done
expect_state "$MERGE" CANCELLED  # afterok can never be satisfied: --kill-on-invalid-dep
if "$BIN" merge "$WORK/fail/shards" -o "$WORK/fail" 2>"$WORK/merge3.err"; then fail "merge accepted a sweep with shard 2 missing"; fi
cat "$WORK/merge3.err"
grep -q "incomplete merge (got 3 runs, expected 4; missing shards 2)" "$WORK/merge3.err" || fail "merge did not name shard 2"
[ ! -e "$WORK/fail/sweep.csv" ] || fail "a refused merge wrote sweep.csv"
submit -o "$WORK/fail" --array=2 "$WORK/sweep.xml"
wait_jobs "$JOB,$MERGE"
expect_state "$JOB" COMPLETED
expect_state "$MERGE" COMPLETED
cmp "$WORK/fail/sweep.csv" "$WORK/ref/sweep.csv" || fail "sweep.csv after re-submitting shard 2 differs from sweep -j 1"
echo "PASS (${SECONDS} s)"
