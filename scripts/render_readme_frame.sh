#!/usr/bin/env bash
# Regenerates docs/img/grader.png, the picture in README.md: scenarios/sim1.xml (thesis
# Simulation 1, AWD on, F3) rendered off-screen in the `high` preset with the HUD, front camera,
# 12 s into the run. Needs a built tree (cmake --build build) and ffmpeg.
#   scripts/render_readme_frame.sh [SECONDS] [CAMERA]
set -euo pipefail
cd "$(dirname "$0")/.."
t="${1:-12}"
camera="${2:-front}"
bin="${GRADER_SIM:-build/grader-sim}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# One frame per second is enough for a still and keeps the render to ~25 frames.
"$bin" run scenarios/sim1.xml -q -o "$tmp/out" --video "$tmp/sim1.mp4" --camera "$camera" \
  --size 1280x720 --fps 1 --quality high
mkdir -p docs/img
ffmpeg -v error -y -ss "$t" -i "$tmp/sim1.mp4" -frames:v 1 "$tmp/grader.png"
mv "$tmp/grader.png" docs/img/grader.png
echo "wrote docs/img/grader.png (sim1 at ${t} s, ${camera} camera)"
