#!/usr/bin/env bash
# ctest Envelope (label envelope; docs/events.md): every 5th scenario of the seeded envelope corpus
# (scripts/envelope.py, seed 1: 66 scenarios, every family, both configurations, 12-22 t), run as
# one sweep; every run must complete with zero defect events. On failure the report lists each
# defect with its scenario, time and explanation.
# Usage: check_envelope.sh GRADER_SIM SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
python3 "$src/scripts/envelope.py" generate "$work/corpus" --subset >/dev/null
"$bin" sweep "$work/corpus/envelope.xml" -j 1 -o "$work/out" --quiet 2>"$work/sweep.err" || { cat "$work/sweep.err"; exit 1; }
status=0
python3 - "$work/out/sweep.csv" <<'PY' || status=$?
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
failed = [r["scenario"] for r in rows if r["complete"] != "1"]
bad = [(r["scenario"], int(r["events_defects"])) for r in rows if r["complete"] == "1" and int(r["events_defects"]) > 0]
print(f"{len(rows)} runs, {len(failed)} failed, {len(bad)} with defect events ({sum(n for _, n in bad)} defects)")
for s in failed: print("  failed:", s)
for s, n in bad: print(f"  {s}: {n} defects")
sys.exit(1 if failed or bad or len(rows) < 60 else 0)
PY
if [ $status -ne 0 ]; then python3 "$src/scripts/envelope.py" report "$work/out/sweep.csv" | sed -n '/## Defect events/,$p' | head -60; fi
exit $status
