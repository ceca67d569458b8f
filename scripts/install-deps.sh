#!/usr/bin/env bash
# The one list of system packages hpomdp needs. Used by scripts/demo.sh,
# scripts/test.sh (the README's two commands) and therefore by CI.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  clang-format             # the house style, checked in CI (scripts/check-format.sh)
  clang libclang-rt-14-dev # libFuzzer and the sanitizers for clang (scripts/fuzz.sh)
  libeigen3-dev            # linear algebra, AutoDiff
  libsundials-dev          # CVODE: integration and root finding
  coinor-libipopt-dev      # Ipopt: belief-space trajectory optimization
  libbullet-dev            # Bullet (float64): contact for the insertion scene
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libyaml-cpp-dev          # scenario files
  libcli11-dev             # the hpomdp command line
  nlohmann-json3-dev       # summary.json
  libpagmo-dev             # differential evolution (hierarchical planner)
  librsvg2-bin             # rsvg-convert: the test that the SVG figure renders
  libopenmpi-dev openmpi-bin # MPI: runs shared over processes (docs/scaling.md, HPOMDP_WITH_MPI)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
