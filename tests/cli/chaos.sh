#!/usr/bin/env bash
# Chaos test (ctest Chaos, label chaos; issue 26): outputs are whole and say so, or say what they
# lack, whatever happens to the process or its disk. Each case asserts the contract in README
# "Exit codes" / tests/README.md "Chaos":
#   disk full during a run (tmpfs, root only) -> exit 5, one line naming timeseries.csv and the
#       reason, the CSV ends on a whole row, no summary.json says "complete": true
#   disk full during a sweep (tmpfs)          -> exit 5, no shard.json
#   SIGTERM at random times                   -> exit 143, whole rows, summary "complete": false,
#       "terminated": "SIGTERM"; in a sweep: no shard.json
#   kill -9 over an older complete run        -> the old "complete": true is gone
#   kill -9 / SIGTERM at random times of a run with --checkpoint-every, then run --resume -> the
#       same timeseries.csv, events.csv and summary.json (but wall times) as a run never stopped
#   two writers into one folder               -> the second exits 2 naming the first's pid
#   planted symlinks                          -> their targets are never written
#   compare over those folders                -> a warning for each run that is not complete
#   a symlink planted as runs/ or a run folder of a sweep -> refused (exit 2 / 5), nothing written through it
#   corrupted and foreign shards, merge -o into a shard -> exit 2, one line, the shard untouched
# Usage: chaos.sh GRADER_SIM. Without root the tmpfs cases are skipped with a message.
set -u
bin=$1
work=$(mktemp -d)
mnt=$work/full
cleanup() {
  mountpoint -q "$mnt" 2>/dev/null && umount "$mnt"
  rm -rf "$work"
}
trap cleanup EXIT
failures=0 seen=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# "ok" only for a case that added no failure since the last one.
ok() { [ $failures -eq $seen ] && echo "ok: $*"; seen=$failures; }
seed=${CHAOS_SEED:-$$}
RANDOM=$seed
echo "seed $seed (CHAOS_SEED=$seed reproduces the kill times)"

# A run long enough to be killed at any time, a short one, and a sweep of short runs.
cat > "$work/long.xml" <<'EOF'
<scenario name="long" duration="600">
  <terrain type="flat" surface="dry_clay_loam"/><hydraulics config="single_pump_divider"/>
  <schedule><at t="0" gear="3" awd="1" throttle="60" mode="work"/></schedule>
</scenario>
EOF
sed 's/duration="600"/duration="2"/; s/name="long"/name="short"/' "$work/long.xml" > "$work/short.xml"
cat > "$work/sweep.xml" <<EOF
<sweep name="chaos" base="short.xml" timeseries="1">
  <vary name="param:vehicle.mass_kg" values="15000 16000 17000 18000"/>
</sweep>
EOF

# Every row of a CSV has the header's field count and the file ends in a newline.
wholeRows() {
  local f=$1
  [ -s "$f" ] || return 0
  [ "$(tail -c 1 "$f" | od -An -c | tr -d ' ')" = '\n' ] || return 1
  awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$f"
}
notComplete() { ! grep -q '"complete": true' "$1"; }
# Waits (up to 30 s) until a file has bytes, so a kill lands inside the run, not before it.
waitFor() { for _ in $(seq 300); do [ -s "$1" ] && return 0; sleep 0.1; done; return 1; }
# Sends signal $1 to process $2 0.1-0.9 s from now (seeded), waits for it; returns its exit code.
stopLater() { sleep "0.$((RANDOM % 9 + 1))"; kill -"$1" "$2"; wait "$2" 2> /dev/null; }

# ---- SIGTERM at random times, twice
for k in 1 2; do
  d=$work/term$k
  "$bin" run "$work/long.xml" -q -o "$d" 2> "$work/err" &
  pid=$!
  waitFor "$d/timeseries.csv"
  stopLater TERM $pid
  rc=$?
  [ $rc -eq 143 ] || fail "SIGTERM run $k: exit $rc (expected 143): $(cat "$work/err")"
  grep -q '"terminated": "SIGTERM"' "$d/summary.json" && notComplete "$d/summary.json" ||
    fail "SIGTERM run $k: summary.json does not say terminated / incomplete"
  wholeRows "$d/timeseries.csv" || fail "SIGTERM run $k: torn timeseries.csv"
  [ $(wc -l < "$work/err") -eq 1 ] || fail "SIGTERM run $k: not one line on stderr"
done
ok "SIGTERM: exit 143, whole rows, summary terminated"

# ---- kill -9 into a folder that holds an older complete run
d=$work/kill9
"$bin" run "$work/short.xml" -q -o "$d" || fail "short run failed"
grep -q '"complete": true' "$d/summary.json" || fail "short run not complete"
"$bin" run "$work/long.xml" -q -o "$d" &
pid=$!
for _ in $(seq 300); do [ "$(head -1 "$d/timeseries.csv" 2>/dev/null | cut -c1-3)" = t_s ] && \
  [ $(wc -l < "$d/timeseries.csv") -gt 500 ] && break; sleep 0.1; done
stopLater KILL $pid
notComplete "$d/summary.json" || fail "kill -9: an older complete summary.json sits beside the new rows"
grep -q '"in_progress": true' "$d/summary.json" || fail "kill -9: summary.json does not say in progress"
ok "kill -9: the folder says in progress, not complete"

# ---- kill -9 and SIGTERM at random times with checkpoints, then resume: the same bytes
sed 's/duration="2"/duration="8"/; s/name="short"/name="mid"/' "$work/short.xml" > "$work/mid.xml"
"$bin" run "$work/mid.xml" -q -o "$work/mid_ref" || fail "mid run failed"
noWall() { grep -v '"wall_time_s"\|"real_time_factor"' "$1"; }
for sig in KILL TERM KILL; do
  d=$work/resume_$sig$RANDOM
  "$bin" run "$work/mid.xml" -q -o "$d" --checkpoint-every 0.5 2> /dev/null &
  pid=$!
  for _ in $(seq 300); do [ -s "$d/checkpoint.gsck" ] && break; sleep 0.01; done
  sleep "0.$((RANDOM % 3))$((RANDOM % 10))"
  kill -$sig $pid 2> /dev/null
  wait $pid 2> /dev/null
  rc=$?
  if [ $rc -ne 0 ]; then  # 0: it ended before the signal; nothing to resume
    "$bin" run --resume "$d" -q 2> "$work/err" || fail "resume after SIG$sig (exit $rc): $(cat "$work/err")"
  fi
  for f in timeseries.csv events.csv; do cmp -s "$work/mid_ref/$f" "$d/$f" || fail "resume after SIG$sig: $f differs"; done
  cmp -s <(noWall "$work/mid_ref/summary.json") <(noWall "$d/summary.json") || fail "resume after SIG$sig: summary.json differs"
done
ok "kill -9 / SIGTERM at random times, then run --resume: the same bytes as a run never stopped"

# ---- two writers into one folder
d=$work/two
"$bin" run "$work/long.xml" -q -o "$d" 2> /dev/null &
pid=$!
waitFor "$d/timeseries.csv"
"$bin" run "$work/short.xml" -q -o "$d" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] || fail "second writer: exit $rc (expected 2)"
grep -q "pid $pid" "$work/err" || fail "second writer: the holder is not named: $(cat "$work/err")"
"$bin" sweep "$work/sweep.xml" -q -j 1 -o "$d" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] && grep -q "pid $pid" "$work/err" || fail "sweep into a held folder: exit $rc: $(cat "$work/err")"
kill -TERM $pid
wait $pid 2> /dev/null
wholeRows "$d/timeseries.csv" || fail "two writers: torn timeseries.csv"
ok "two writers: the second refused with exit 2 naming pid $pid"

# ---- planted symlinks
d=$work/links
mkdir -p "$d"
echo precious > "$work/victim"
for f in timeseries.csv summary.json summary.json.tmp; do ln -s "$work/victim" "$d/$f"; done
"$bin" run "$work/short.xml" -q -o "$d" || fail "run over planted symlinks failed"
[ "$(cat "$work/victim")" = precious ] || fail "a planted symlink's target was written"
[ -L "$d/timeseries.csv" ] && fail "timeseries.csv is still a symlink"
ok "planted symlinks replaced, their target untouched"

# ---- a symlink planted inside a sweep's folders
d=$work/sweeplinks
mkdir -p "$d/runs" "$work/elsewhere"
ln -s "$work/elsewhere" "$d/runs/chaos_0001"
"$bin" sweep "$work/sweep.xml" -q -j 1 -o "$d" 2> "$work/err"
rc=$?
[ $rc -eq 5 ] && grep -q "chaos_0001: a symbolic link is in the way" "$work/err" || fail "sweep through a planted run link: exit $rc: $(cat "$work/err")"
[ -z "$(ls "$work/elsewhere")" ] || fail "sweep wrote through a planted link"
rm -rf "$d/runs" && ln -s "$work/elsewhere" "$d/runs"
"$bin" sweep "$work/sweep.xml" -q -j 1 -o "$d" 2> "$work/err"
rc=$?
[ $rc -eq 2 ] || fail "sweep with runs/ a planted link: exit $rc (expected 2): $(cat "$work/err")"
[ -z "$(ls "$work/elsewhere")" ] || fail "sweep wrote through a planted runs/ link"
ok "sweep refuses symlinks planted in its folders"

# ---- compare says which runs are not complete (and why), the complete one not
"$bin" compare "$work/links" "$work/kill9" "$work/term1" > /dev/null 2> "$work/err" || fail "compare failed: $(cat "$work/err")"
grep -q "kill9 is not a complete run (in progress, or killed)" "$work/err" || fail "compare: the killed run not flagged: $(cat "$work/err")"
grep -q "term1 is not a complete run (stopped by SIGTERM)" "$work/err" || fail "compare: the stopped run not flagged: $(cat "$work/err")"
grep -q "links is not" "$work/err" && fail "compare: a complete run flagged"
ok "compare flags the runs that are not complete"

# ---- SIGTERM during a sweep
d=$work/sweepterm
sed 's/base="short.xml"/base="long.xml"/' "$work/sweep.xml" > "$work/sweep_long.xml"
"$bin" sweep "$work/sweep_long.xml" -q -j 2 -o "$d" 2> "$work/err" &
pid=$!
waitFor "$d/runs/chaos_0000/timeseries.csv"
stopLater TERM $pid
rc=$?
[ $rc -eq 143 ] || fail "SIGTERM sweep: exit $rc (expected 143): $(cat "$work/err")"
[ -e "$d/shard.json" ] && fail "SIGTERM sweep: shard.json written (it marks a complete shard)"
grep -q '"terminated": "SIGTERM"' "$d/runs/chaos_0000/summary.json" || fail "SIGTERM sweep: the run's summary does not say terminated"
ok "SIGTERM sweep: exit 143, no shard.json"

# ---- corrupted and foreign shards
d=$work/shards
for i in 0 1; do "$bin" sweep "$work/sweep.xml" -q -j 1 --shard $i/2 -o "$d" || fail "shard $i failed"; done
"$bin" merge "$d" -o "$work/merged" > /dev/null || fail "merge of good shards failed"
expectMerge2() {  # what, expected words in the message
  "$bin" merge "$d" -o "$work/merged2" > /dev/null 2> "$work/err"
  local rc=$?
  [ $rc -eq 2 ] && [ $(wc -l < "$work/err") -eq 1 ] && grep -q "$2" "$work/err" ||
    fail "$1: exit $rc (expected 2, one line with \"$2\"): $(cat "$work/err")"
}
s1=$d/shard-1-of-2
cp "$s1/shard.json" "$work/shard1.json"
sed -i 's/"shards": 2/"shards": 0/' "$s1/shard.json"
expectMerge2 '"shards": 0' 'out of range'
cp "$work/shard1.json" "$s1/shard.json"
sed -i 's/"runs": 4/"runs": "four"/' "$s1/shard.json"
expectMerge2 'runs of the wrong type' 'wrong type'
cp "$work/shard1.json" "$s1/shard.json"
head -c 100 "$work/shard1.json" > "$s1/shard.json"
expectMerge2 'truncated shard.json' 'malformed'
cp "$work/shard1.json" "$s1/shard.json"
sed -i '$d' "$s1/sweep.csv"
expectMerge2 'a sweep.csv its shard.json does not describe' 'does not match'
# A foreign shard: the same sweep name and grid, another base scenario.
mkdir -p "$work/foreign"
sed 's/throttle="60"/throttle="70"/' "$work/short.xml" > "$work/foreign/short.xml"
cp "$work/sweep.xml" "$work/foreign/sweep.xml"
rm -rf "$s1" && "$bin" sweep "$work/foreign/sweep.xml" -q -j 1 --shard 1/2 -o "$d" || fail "foreign shard failed"
expectMerge2 'a foreign shard' 'different sweep'
before=$(cat "$d/shard-0-of-2/sweep.csv")
"$bin" merge "$d/shard-0-of-2" "$s1" -o "$d/shard-0-of-2" > /dev/null 2> "$work/err"
rc=$?
[ $rc -eq 2 ] && grep -q 'inside an input' "$work/err" || fail "merge -o into a shard: exit $rc: $(cat "$work/err")"
[ "$(cat "$d/shard-0-of-2/sweep.csv")" = "$before" ] || fail "merge -o into a shard changed it"
ok "corrupted and foreign shards refused with exit 2, one line"

# ---- disk full (tmpfs of a few hundred kB: root only)
if [ "$(id -u)" != 0 ] || ! { mkdir -p "$mnt" && mount -t tmpfs -o size=400k tmpfs "$mnt" 2>/dev/null; }; then
  echo "skipped: disk-full cases need root to mount a tmpfs (run as root: sudo ctest -L chaos)"
else
  "$bin" run "$work/long.xml" -q -o "$mnt/run" 2> "$work/err"
  rc=$?
  [ $rc -eq 5 ] || fail "disk full run: exit $rc (expected 5)"
  [ $(wc -l < "$work/err") -eq 1 ] && grep -q 'timeseries.csv: .*(No space left on device)' "$work/err" ||
    fail "disk full run: message: $(cat "$work/err")"
  wholeRows "$mnt/run/timeseries.csv" || fail "disk full run: torn timeseries.csv"
  notComplete "$mnt/run/summary.json" || fail "disk full run: summary says complete"
  rm -rf "$mnt/run"
  "$bin" sweep "$work/sweep.xml" -q -j 2 -o "$mnt/sweep" 2> "$work/err"
  rc=$?
  [ $rc -eq 5 ] || fail "disk full sweep: exit $rc (expected 5): $(cat "$work/err")"
  [ -e "$mnt/sweep/shard.json" ] && fail "disk full sweep: shard.json written"
  grep -q '(No space left on device)' "$work/err" || fail "disk full sweep: message: $(cat "$work/err")"
  ok "disk full: exit 5 naming the file and the reason, whole rows, never complete"
fi

[ $failures -eq 0 ] || { echo "$failures chaos case(s) failed (seed $seed)"; exit 1; }
echo "all chaos cases hold"
