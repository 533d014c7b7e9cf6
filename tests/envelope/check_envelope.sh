#!/usr/bin/env bash
# ctest Envelope (label envelope; docs/events.md): every 5th scenario of the seeded envelope corpus
# (scripts/envelope.py, seed 1: 66 scenarios, every family, both configurations, 12-22 t), run as
# one sweep; every run must complete with zero defect events, axle fights excepted within the
# bound of the open part of issue 25 defect 6 (see below). On failure the report lists each defect
# with its scenario, time and explanation.
# Usage: check_envelope.sh GRADER_SIM SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
python3 "$src/scripts/envelope.py" generate "$work/corpus" --subset >/dev/null
"$bin" sweep "$work/corpus/envelope.xml" -j 1 -o "$work/out" --quiet 2>"$work/sweep.err" || { cat "$work/sweep.err"; exit 1; }
status=0
python3 - "$work/out" <<'PY' || status=$?
# Every defect fails, but axle fights within the bound of the open part of issue 25 defect 6
# (tests/machine/awd_run.h kOpenFightFraction, kOpenFightKw: at most 20 % of a run's time in all,
# none above 20 kW); the report lists them all.
import csv, glob, json, os, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))
failed = [r["scenario"] for r in rows if r["complete"] != "1"]
bad, fights = [], 0
for r in rows:
    if r["complete"] != "1":
        continue
    fight_s, other = 0.0, []
    for e in csv.DictReader(open(os.path.join(out, "runs", r["name"], "events.csv"))):
        if e["defect"] != "1":
            continue
        if e["kind"] == "axle_fight" and float(e["peak"]) <= 20.0:
            fight_s += float(e["duration_s"])
            fights += 1
        else:
            other.append(f'{e["kind"]} {e["tag"]} at {e["start_s"]} s: {e["explanation"]}')
    duration = float(json.load(open(os.path.join(out, "runs", r["name"], "summary.json")))["duration_s"])
    if other or fight_s > 0.2 * duration:
        bad.append((r["scenario"], other, fight_s))
print(f"{len(rows)} runs, {len(failed)} failed, {len(bad)} beyond the bounds; {fights} bounded axle fights (issue 25 defect 6, open)")
for s in failed: print("  failed:", s)
for s, other, fs in bad:
    print(f"  {s}: axle fights {fs:.2f} s" + "".join("\n    " + o for o in other))
sys.exit(1 if failed or bad or len(rows) < 60 else 0)
PY
if [ $status -ne 0 ]; then python3 "$src/scripts/envelope.py" report "$work/out/sweep.csv" | sed -n '/## Defect events/,$p' | head -60; fi
exit $status
