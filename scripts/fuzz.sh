#!/usr/bin/env bash
# libFuzzer run of every input parser (fuzz/README.md).
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET ...]      default 60 s, all targets
# Builds build-fuzz (clang, ASan + UBSan, -DGS_FUZZ=ON), seeds each corpus from the project's own
# inputs (scenarios/, models/, tests/data/, fuzz/seeds/), runs two targets at a time (2 cores),
# and prints one line per target: executions, seconds, corpus size, findings. Exit 1 on any
# crash, hang (> 10 s per input), leak, sanitizer report or memory blow-up (> 2 GiB);
# the reproducer is left in build-fuzz/findings/.
set -euo pipefail
cd "$(dirname "$0")/.."
SECS=${1:-60}
shift || true
ALL=(scenario scene params sizing catalogue sweep shard ecu_log hydro_log)
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=("${ALL[@]}")

# clang and its runtime (libFuzzer), from Debian.
bash scripts/setup.sh clang libclang-rt-14-dev

B=build-fuzz
CC=clang CXX=clang++ cmake -S . -B $B -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGS_FUZZ=ON > /dev/null
cmake --build $B -j2 > $B/build.log 2>&1 || { tail -30 $B/build.log; exit 1; }

seed() {  # target -> files of its format
  case $1 in
    scenario|scene) ls scenarios/*.xml scenarios/experiments/*_base.xml fuzz/seeds/scenario/* ;;
    params) ls models/params/*.xml fuzz/seeds/params/* 2>/dev/null || true ;;
    sizing) ls scenarios/sizing/*.xml ;;
    catalogue) ls models/catalogue/pumps.xml models/catalogue/motors.xml ;;
    sweep) grep -l "<sweep" scenarios/experiments/*.xml ;;
    shard) ls fuzz/seeds/shard/* ;;
    ecu_log) ls fuzz/seeds/ecu_log/* ;;
    hydro_log) ls fuzz/seeds/hydro_log/* ;;
  esac
}

mkdir -p $B/corpus $B/findings $B/logs
for t in "${TARGETS[@]}"; do
  [ -x $B/fuzz/fuzz_$t ] || { echo "unknown target $t (expected one of ${ALL[*]})"; exit 2; }
  mkdir -p $B/corpus/$t
  for f in $(seed $t); do cp "$f" "$B/corpus/$t/seed_$(basename "$f")"; done
done

trap 'pkill -P $$ xargs 2>/dev/null; exit 130' INT TERM

run_one() {
  local t=$1 dict=()
  case $t in ecu_log|hydro_log) ;; *) dict=(-dict=fuzz/xml.dict) ;; esac
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    $B/fuzz/fuzz_$t $B/corpus/$t "${dict[@]}" -max_total_time="$SECS" -timeout=10 -rss_limit_mb=2048 \
    -max_len=16384 -print_final_stats=1 -artifact_prefix=$B/findings/${t}_ > $B/logs/$t.log 2>&1
}
export -f run_one
export B SECS
printf '%s\n' "${TARGETS[@]}" | xargs -P 2 -I{} bash -c 'run_one {} || echo "fuzz_{} FAILED (see '$B'/logs/{}.log)"'

status=0
passed=0
failed=0
printf '%-10s %12s %8s %10s %8s  %s\n' target execs seconds exec/s corpus findings
for t in "${TARGETS[@]}"; do
  L=$B/logs/$t.log
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$L" | awk '{print $2}' | tail -1)
  secs=$(grep -o 'Done [0-9]* runs in [0-9]* second' "$L" | awk '{print $5}' | tail -1)
  corpus=$(ls $B/corpus/$t | wc -l)
  found=$(ls $B/findings 2>/dev/null | grep -c "^${t}_" || true)
  bad=$(grep -cE 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|SUMMARY: ' "$L" || true)
  if [ "$found" -gt 0 ] || [ "$bad" -gt 0 ] || [ -z "${execs:-}" ]; then status=1; failed=$((failed + 1)); else passed=$((passed + 1)); fi
  printf '%-10s %12s %8s %10s %8s  %s\n' "$t" "${execs:-?}" "${secs:-?}" \
    "$([ -n "${execs:-}" ] && [ -n "${secs:-}" ] && [ "$secs" -gt 0 ] && echo $((execs / secs)) || echo ?)" \
    "$corpus" "$found"
done
echo "fuzz: $passed passed, $failed failed"
exit $status
