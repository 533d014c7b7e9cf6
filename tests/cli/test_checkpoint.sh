#!/usr/bin/env bash
# Checkpoints and resume (ctest Checkpoint; issue 26 item 4, README "Using it", docs/design.md 4):
# a run killed at any time and resumed with `run --resume DIR` gives the same bytes of
# timeseries.csv and events.csv, and the same summary.json but for its wall times, as the run
# never stopped. Each case is checked with cmp against an uninterrupted run:
#   single pump with divider (sim1), dual pump (sim1 with hydraulics.config=dual_pump_pto), a
#   hill start on a slope (slope_base), creep with events: killed by SIGKILL after steps 500 (the
#   step a checkpoint is written at), 777 and 1999 (the last but one), via the test-only
#   GRADER_SIM_TEST_KILL_AT_STEP; a real kill -9 from outside at a random time; SIGTERM (exit
#   143, a checkpoint at that step); a resume that is killed again and resumed; a resume from
#   another working directory;
#   refused with exit 2 and one line: no checkpoint yet, an edited scenario, a foreign file, a
#   timeseries.csv cut short, an interval that is not a multiple of output_dt;
#   a sweep killed in its first run and started again: the same sweep.csv and rows.
# Usage: test_checkpoint.sh GRADER_SIM SOURCE_DIR
set -u
bin=$(readlink -f "$1")
src=$(readlink -f "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
seed=${CHECKPOINT_SEED:-$$}
RANDOM=$seed

# The same outputs, summary.json but for the wall time and what follows from it.
same() {  # REF DIR WHAT
  local f
  for f in timeseries.csv events.csv; do
    cmp -s "$1/$f" "$2/$f" || fail "$3: $f differs from the uninterrupted run's"
  done
  cmp -s <(grep -v '"wall_time_s"\|"real_time_factor"' "$1/summary.json") \
         <(grep -v '"wall_time_s"\|"real_time_factor"' "$2/summary.json") ||
    fail "$3: summary.json differs from the uninterrupted run's"
  [ -e "$2/checkpoint.gsck" ] && fail "$3: the checkpoint is left beside a complete run"
  return 0
}
# Exit 2 with exactly one line on stderr that contains TEXT.
refused() {  # WHAT TEXT CMD...
  local what=$1 text=$2
  shift 2
  "$@" > /dev/null 2> "$work/err"
  local rc=$?
  [ $rc -eq 2 ] || fail "$what: exit $rc (expected 2): $(cat "$work/err")"
  [ "$(wc -l < "$work/err")" -eq 1 ] || fail "$what: not one line on stderr: $(cat "$work/err")"
  grep -q -- "$text" "$work/err" || fail "$what: the message does not say \"$text\": $(cat "$work/err")"
}

# A command the test kills (SIGKILL): in a subshell, so the shell's "Killed" report goes with
# its stderr; returns the command's exit status.
killed() { ( "$@"; exit $? ) 2> /dev/null; }

cp "$src/scenarios/sim1.xml" "$src/scenarios/creep.xml" "$work/"
cp "$src/scenarios/experiments/slope_base.xml" "$work/slope.xml"
# name | scenario | settings. 4 s at 2 ms: 2000 steps, a checkpoint every 500.
cases=(
  "single|$work/sim1.xml|"
  "dual|$work/sim1.xml|--set hydraulics.config=dual_pump_pto"
  "hill_start|$work/slope.xml|"
  "creep|$work/creep.xml|"
)
for c in "${cases[@]}"; do
  IFS='|' read -r name sc sets <<< "$c"
  # shellcheck disable=SC2086
  "$bin" run "$sc" $sets --duration 4 -q -o "$work/$name/ref" || { fail "$name: the uninterrupted run failed"; continue; }
  for k in 500 777 1999; do
    d=$work/$name/k$k
    # shellcheck disable=SC2086
    killed env GRADER_SIM_TEST_KILL_AT_STEP=$k "$bin" run "$sc" $sets --duration 4 -q -o "$d" --checkpoint-every 1
    rc=$?
    [ $rc -eq 137 ] || fail "$name: killed at step $k: exit $rc (expected 137, SIGKILL)"
    [ -s "$d/checkpoint.gsck" ] || fail "$name: killed at step $k: no checkpoint"
    "$bin" run --resume "$d" -q 2> "$work/err" || fail "$name: resume after step $k: $(cat "$work/err")"
    same "$work/$name/ref" "$d" "$name killed after step $k"
  done
done
echo "kill points: 4 scenarios x steps 500, 777, 1999 resumed to the same bytes ($failures failures so far)"

# A resumed run killed again, then resumed: still the same bytes.
d=$work/single/twice
killed env GRADER_SIM_TEST_KILL_AT_STEP=600 "$bin" run "$work/sim1.xml" --duration 4 -q -o "$d" --checkpoint-every 1
killed env GRADER_SIM_TEST_KILL_AT_STEP=1300 "$bin" run --resume "$d" -q
[ $? -eq 137 ] || fail "twice: the resumed run was not killed"
"$bin" run --resume "$d" -q || fail "twice: second resume failed"
same "$work/single/ref" "$d" "killed twice"

# Started with a relative scenario path, resumed from another directory: the checkpoint's absolute
# path finds the scenario, and summary.json's "file" is still what the run was given.
(cd "$work" && "$bin" run sim1.xml --duration 4 -q -o rel_ref) || fail "relative: the uninterrupted run failed"
(cd "$work" && killed env GRADER_SIM_TEST_KILL_AT_STEP=900 "$bin" run sim1.xml --duration 4 -q -o rel --checkpoint-every 1)
(cd / && "$bin" run --resume "$work/rel" -q) || fail "relative: resume from / failed"
same "$work/rel_ref" "$work/rel" "resumed from another directory"

# A real kill -9 from outside, at a random time after the first checkpoint, of a longer run.
"$bin" run "$work/sim1.xml" -q -o "$work/long_ref" || fail "long uninterrupted run failed"
for k in 1 2; do
  d=$work/kill9_$k
  "$bin" run "$work/sim1.xml" -q -o "$d" --checkpoint-every 0.5 &
  pid=$!
  for _ in $(seq 300); do [ -s "$d/checkpoint.gsck" ] && break; sleep 0.01; done
  sleep "0.0$((RANDOM % 9 + 1))"
  kill -9 $pid 2> /dev/null
  wait $pid 2> /dev/null
  "$bin" run --resume "$d" -q 2> "$work/err" || fail "kill -9 $k: resume: $(cat "$work/err")"
  same "$work/long_ref" "$d" "kill -9 $k"
done

# SIGTERM: exit 143, a checkpoint at the step it stopped, and the resume gives the same bytes.
d=$work/term
"$bin" run "$work/sim1.xml" -q -o "$d" --checkpoint-every 0.5 2> /dev/null &
pid=$!
for _ in $(seq 300); do [ -s "$d/timeseries.csv" ] && break; sleep 0.01; done
sleep "0.0$((RANDOM % 9 + 1))"
kill -TERM $pid
wait $pid
rc=$?
if [ $rc -eq 143 ]; then
  grep -q '"terminated": "SIGTERM"' "$d/summary.json" || fail "SIGTERM: summary does not say terminated"
  "$bin" run --resume "$d" -q 2> "$work/err" || fail "SIGTERM: resume: $(cat "$work/err")"
  same "$work/long_ref" "$d" "SIGTERM"
elif [ $rc -ne 0 ]; then
  fail "SIGTERM: exit $rc (expected 143, or 0 when the run ended first)"
fi
echo "kill -9 from outside (x2), SIGTERM, killed twice: resumed ($failures failures so far; seed $seed: CHECKPOINT_SEED reproduces)"

# Refusals: exit 2, one line, before anything is written.
d=$work/refuse
killed env GRADER_SIM_TEST_KILL_AT_STEP=300 "$bin" run "$work/sim1.xml" --duration 4 -q -o "$d/none" --checkpoint-every 1
refused "no checkpoint yet" "no checkpoint to resume from" "$bin" run --resume "$d/none"
cp "$work/sim1.xml" "$work/edited.xml"
killed env GRADER_SIM_TEST_KILL_AT_STEP=700 "$bin" run "$work/edited.xml" --duration 4 -q -o "$d/edited" --checkpoint-every 1
echo "<!-- edited after the checkpoint -->" >> "$work/edited.xml"
before=$(md5sum < "$d/edited/timeseries.csv")
refused "an edited scenario" "checkpoint of other inputs" "$bin" run --resume "$d/edited"
[ "$(md5sum < "$d/edited/timeseries.csv")" = "$before" ] || fail "an edited scenario: timeseries.csv was touched"
mkdir -p "$d/foreign" && head -c 4096 /dev/urandom > "$d/foreign/checkpoint.gsck"
refused "a foreign file" "not a grader-sim checkpoint" "$bin" run --resume "$d/foreign"
killed env GRADER_SIM_TEST_KILL_AT_STEP=1200 "$bin" run "$work/sim1.xml" --duration 4 -q -o "$d/cut" --checkpoint-every 1
head -c 5000 "$d/cut/timeseries.csv" > "$work/t" && cat "$work/t" > "$d/cut/timeseries.csv"
refused "a cut timeseries.csv" "shorter than the checkpoint says" "$bin" run --resume "$d/cut"
head -c 100000 "$d/cut/checkpoint.gsck" > "$work/t" && cat "$work/t" > "$d/cut/checkpoint.gsck"
refused "a truncated checkpoint" "damaged checkpoint" "$bin" run --resume "$d/cut"
refused "not a multiple of output_dt" "not a whole multiple of the output interval" \
  "$bin" run "$work/sim1.xml" --duration 1 -q -o "$d/odd" --checkpoint-every 0.015
[ -e "$d/odd" ] && fail "not a multiple of output_dt: $d/odd was made"
"$bin" run "$work/sim1.xml" --resume "$d/edited" > /dev/null 2> "$work/err"
[ $? -eq 2 ] && grep -q "excludes --resume" "$work/err" || fail "resume with a scenario: not refused: $(cat "$work/err")"
echo "refusals checked ($failures failures so far)"

# A sweep killed in its first run and started again: the same sweep.csv and rows; a third start
# takes every run from its folder.
cat > "$work/sweep.xml" <<'EOF'
<sweep name="ck" base="sim1.xml" timeseries="1">
  <vary name="param:vehicle.mass_kg" values="15000 17000 19000"/>
  <output column="distance_m"/><output column="mean_speed_kmh"/>
</sweep>
EOF
"$bin" sweep "$work/sweep.xml" --set duration=3 -j 1 -q -o "$work/sw_ref" || fail "sweep: the uninterrupted sweep failed"
killed env GRADER_SIM_TEST_KILL_AT_STEP=1200 "$bin" sweep "$work/sweep.xml" --set duration=3 -j 1 -q -o "$work/sw" --checkpoint-every 1
[ $? -eq 137 ] || fail "sweep: not killed"
[ -s "$work/sw/runs/ck_0000/checkpoint.gsck" ] || fail "sweep: the first run left no checkpoint"
"$bin" sweep "$work/sweep.xml" --set duration=3 -j 1 -q -o "$work/sw" --checkpoint-every 1 || fail "sweep: restart failed"
cmp -s "$work/sw_ref/sweep.csv" "$work/sw/sweep.csv" || fail "sweep: sweep.csv differs after a resume"
for r in ck_0000 ck_0001 ck_0002; do
  cmp -s "$work/sw_ref/runs/$r/timeseries.csv" "$work/sw/runs/$r/timeseries.csv" || fail "sweep: $r/timeseries.csv differs"
done
mtime=$(stat -c %Y.%N "$work/sw/runs/ck_0001/timeseries.csv")
"$bin" sweep "$work/sweep.xml" --set duration=3 -j 1 -q -o "$work/sw" --checkpoint-every 1 || fail "sweep: third start failed"
cmp -s "$work/sw_ref/sweep.csv" "$work/sw/sweep.csv" || fail "sweep: sweep.csv differs after the third start"
[ "$(stat -c %Y.%N "$work/sw/runs/ck_0001/timeseries.csv")" = "$mtime" ] || fail "sweep: a finished run was run again"
refused "sweep: not a multiple of output_dt" "not a whole multiple" "$bin" sweep "$work/sweep.xml" --checkpoint-every 0.015 -q -o "$work/sw2"
echo "sweep: killed, resumed, finished runs taken from their folders ($failures failures)"

[ $failures -eq 0 ] && echo "all checkpoint cases passed" || exit 1
