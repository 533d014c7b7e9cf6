#!/usr/bin/env bash
# Reruns the experiment sweeps (scenarios/experiments/) and writes their report (report.py; Python 3
# + gnuplot): OUT/report.md with its plots in OUT/report/, or, with -d only, the project's own
# docs/experiments.md and docs/experiments/ (regenerating the tracked docs is an explicit step).
#   scripts/run_experiments.sh [-j N] [-o OUT] [-d] [SWEEP ...]    (default: every sweep, -j 2, OUT out/experiments)
# The report always covers every sweep (those not named keep their earlier results in OUT).
# Needs build/grader-sim (cmake --build build --target grader-sim). Sweep results go to OUT/<sweep>/.
# A sweep with failed runs is reported as it is (its failed rows are marked); the script goes on.
set -euo pipefail
cd "$(dirname "$0")/.."
J=2; OUT=out/experiments; DOCS=0
while getopts "j:o:d" opt; do
  case $opt in j) J=$OPTARG ;; o) OUT=$OPTARG ;; d) DOCS=1 ;; *) sed -n 2,7p "$0"; exit 2 ;; esac
done
shift $((OPTIND - 1))
ALL=(gradeability gradeability_climb gradeability_creep gradeability_climb_creep gradeability_mu
     gradeability_mu_climb drawbar_loadcar drawbar_loadcar_creep drawbar configs configs_sim1
     configs_sim2 configs_sim3)
SWEEPS=("$@")
[ ${#SWEEPS[@]} -eq 0 ] && SWEEPS=("${ALL[@]}")
[ -x build/grader-sim ] || { echo "build/grader-sim missing: cmake --build build --target grader-sim" >&2; exit 2; }
for s in "${SWEEPS[@]}"; do
  f=scenarios/experiments/$s.xml
  [ -f "$f" ] || { echo "no sweep $f" >&2; exit 2; }
  start=$(date +%s)
  build/grader-sim sweep "$f" -j "$J" -o "$OUT/$s" || echo "sweep $s: some runs failed (rc $?)" >&2
  echo "sweep $s: $(( $(date +%s) - start )) s" >&2
done
# The report covers every sweep: those not rerun now show the results already in OUT (or "No results").
files=()
for s in "${ALL[@]}"; do files+=("scenarios/experiments/$s.xml"); done
if [ $DOCS -eq 1 ]; then
  python3 scenarios/experiments/report.py --md docs/experiments.md --img docs/experiments "$OUT" "${files[@]}"
else
  python3 scenarios/experiments/report.py --md "$OUT/report.md" --img "$OUT/report" "$OUT" "${files[@]}"
  echo "report: $OUT/report.md (docs/experiments.md is regenerated with -d)" >&2
fi

