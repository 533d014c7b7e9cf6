#!/usr/bin/env bash
# ctest ExperimentsLeaveDocsAlone: scripts/run_experiments.sh on one sweep into a folder of its own
# writes its report there (OUT/report.md, OUT/report/) and leaves the tracked docs/experiments.md
# and docs/experiments/ byte for byte as they were (regenerating them needs -d).
# Usage: check_experiments_out.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1 build=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
sum() { (cd "$src" && find docs/experiments.md docs/experiments -type f -print0 | sort -z | xargs -0 sha256sum); }
before=$(sum)
# The script runs build/grader-sim from the source tree: point it at this build's binary.
work=$(mktemp -d)
trap 'rm -rf "$out" "$work"' EXIT
cp -r "$src/scripts" "$src/scenarios" "$work/"
mkdir -p "$work/build" "$work/docs"
ln -s "$build/grader-sim" "$work/build/grader-sim"
ln -s "$src/models" "$work/models"
(cd "$work" && bash scripts/run_experiments.sh -j 1 -o "$out" configs_sim1 >/dev/null 2>"$out/log") || { cat "$out/log"; exit 1; }
[ -s "$out/report.md" ] || { echo "no $out/report.md"; exit 1; }
grep -q "## configs_sim1" "$out/report.md" || { echo "report lacks the sweep"; exit 1; }
[ -z "$(ls -A "$work/docs")" ] || { echo "wrote into docs/: $(ls "$work/docs")"; exit 1; }
[ "$(sum)" = "$before" ] || { echo "the tracked docs changed"; exit 1; }
echo "ok: report in OUT, docs untouched"
