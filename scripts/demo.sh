#!/usr/bin/env bash
# The README's main command: installs what hpomdp needs, builds the tool and
# runs the walled-domain experiment (the paper's Domain I), printing the
# results table and writing hpomdp-out/walled/ (summary.json, CSV logs, SVG); --overwrite, so
# that running the demo again replaces its own earlier outputs (the tool refuses a used folder
# otherwise).
# Extra arguments go to `hpomdp run`, e.g. --runs 5 --threads 2.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${HPOMDP_JOBS:-2}
build=${HPOMDP_BUILD_DIR:-$root/build}

bash "$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build/demo" -DCMAKE_BUILD_TYPE=Release -DHPOMDP_BUILD_TESTS=OFF \
  -DHPOMDP_BUILD_BENCH=OFF
cmake --build "$build/demo" -j"$jobs" --target hpomdp
"$build/demo/tools/hpomdp/hpomdp" run walled --planner both --runs 20 --seed 1 --overwrite "$@"
