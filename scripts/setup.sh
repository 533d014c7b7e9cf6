#!/usr/bin/env bash
# Installs every Debian package grader-sim needs. Idempotent: does nothing when all are present.
#   scripts/setup.sh            the build, test and rendering packages
#   scripts/setup.sh PKG ...    those packages instead (scripts/fuzz.sh: clang and libFuzzer)
set -euo pipefail
PKGS=(build-essential cmake libmujoco-dev libmujoco-samples libeigen3-dev libosmesa6-dev
      libtinyxml2-dev libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev
      libqhull-dev pkg-config ffmpeg gnuplot-nox python3 slurm-wlm munge
      pybind11-dev python3-dev python3-numpy python3-pytest libglfw3-dev xvfb xauth)
[ $# -gt 0 ] && PKGS=("$@")
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
