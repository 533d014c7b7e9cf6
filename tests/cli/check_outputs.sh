#!/usr/bin/env bash
# A new user's first commands on every shipped file (CMakeLists.txt globs scenarios/ and
# scenarios/sizing/, so a file added later is checked too):
#   check_outputs.sh run  GRADER_SIM SCENARIO.xml  -- `run --plots` exits 0, prints nothing on
#       stderr but "warning: plots: ..." lines, writes PNG figures (each of the 7 drawn or left out
#       with a warning), and timeseries.csv names every column once
#   check_outputs.sh size GRADER_SIM SPEC.xml      -- `size --plot` exits 0 and writes a PNG
set -u
kind=$1 bin=$2 file=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL ($file): $*"; sed 's/^/  stderr: /' "$out/err"; exit 1; }
isPng() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; }
if [ "$kind" = run ]; then
  "$bin" run "$file" -q --plots -o "$out/run" 2> "$out/err"
  rc=$?
  [ $rc -eq 0 ] || fail "exit $rc"
  grep -v '^warning: plots: ' "$out/err" && fail "unexpected stderr"
  n=0
  for p in "$out"/run/plots/*.png; do
    [ -e "$p" ] || continue
    isPng "$p" || fail "$p is not a PNG"
    n=$((n + 1))
  done
  # Every one of the 7 figures is drawn or said why not (hydraulics none: the front drive's three
  # have nothing to show; a machine held by its brakes has no torque split), and the machine's
  # speeds and inputs are always there.
  left=$(grep -c "\.png left out (nothing to show" "$out/err")
  [ $((n + left)) -eq 7 ] || fail "$n figures and $left left out, expected 7 in all"
  for f in speeds vehicle_speed operator; do [ -e "$out/run/plots/$f.png" ] || fail "no $f.png"; done
  dup=$(head -1 "$out/run/timeseries.csv" | tr ',' '\n' | sort | uniq -d)
  [ -z "$dup" ] || fail "columns named twice in timeseries.csv: $dup"
  echo "ok: $n figures, $(head -1 "$out/run/timeseries.csv" | tr ',' '\n' | wc -l) unique columns"
else
  # A spec that gives the components is a reverse check (`size --check`, no design to write).
  if grep -q "<components" "$file"; then
    "$bin" size --check "$file" --plot "$out/fig.png" > /dev/null 2> "$out/err"
  else
    "$bin" size "$file" -o "$out/design.xml" --plot "$out/fig.png" > /dev/null 2> "$out/err"
  fi
  rc=$?
  # 4: the sheet and figure are complete, but the catalogue has no fitting unit or the given drive
  # misses a requirement; said on stderr in one line.
  if [ $rc -eq 4 ]; then grep -qE "catalogue shortfall|requirement missed" "$out/err" || fail "exit 4 without its reason"
  else [ $rc -eq 0 ] || fail "exit $rc"; fi
  isPng "$out/fig.png" || fail "no PNG figure"
  echo "ok"
fi
