#!/usr/bin/env bash
# The README's test command (and CI's): installs what hpomdp needs, builds it
# three ways and runs every test.
#   0. Layering: every include goes down the folder stack (scripts/check-layering.sh); every
#      C++ file follows .clang-format (scripts/check-format.sh). A few seconds together.
#   1. Release build, warnings as errors: all tests (ctest).
#   2. AddressSanitizer + UndefinedBehaviorSanitizer build: all tests again but those labelled
#      `long` (the many-seed closed-loop runs and the golden-output check, run once above) and
#      `mpi` (runs under mpirun: instrumented ranks would have LeakSanitizer judge Open MPI's own
#      allocations, and one test kills a rank on purpose; the MPI code is only in the tool).
#   3. Fuzzing (scripts/fuzz.sh): the libFuzzer targets of tests/fuzz built with clang in
#      build/fuzz and run for a bounded time each (HPOMDP_FUZZ_SECONDS, default 45) over their
#      committed seed corpora.
#   4. Install, then build and run examples/consumer against the installed
#      CMake package (find_package(hpomdp)), and run briefly its microbenchmark
#      of a user-written block (hpomdp::benchmarking); build and run examples/own_plant, a user's
#      own plant block run by the closed loop from a scenario file (4 runs of each planner, about
#      a second). The installed package holds the library's headers only, none of the tool's.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=${HPOMDP_JOBS:-2}
build=${HPOMDP_BUILD_DIR:-$root/build}

stamp() { printf '\n== %s (%ds elapsed)\n' "$1" "$SECONDS"; }

stamp "install dependencies"
bash "$root/scripts/install-deps.sh"

stamp "layering and format"
bash "$root/scripts/check-layering.sh"
bash "$root/scripts/check-format.sh"

stamp "release build"
cmake -S "$root" -B "$build/release" -DCMAKE_BUILD_TYPE=Release -DHPOMDP_WERROR=ON
cmake --build "$build/release" -j"$jobs"
stamp "release tests"
ctest --test-dir "$build/release" --output-on-failure -j"$jobs"
release_done=$SECONDS

stamp "sanitizer build (address, undefined)"
# Warnings are enforced by the release build: under -fsanitize GCC's
# -Wmaybe-uninitialized reports false positives, so this build does not use -Werror.
# -O1 -g1 (line tables only) rather than RelWithDebInfo's -O2 -g: the sanitizers' reports still
# name file and line, and the build takes less than half the time (measured on the two heaviest
# files: 28 s -> 12 s and 15 s -> 7 s), which is most of CI's time.
cmake -S "$root" -B "$build/asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHPOMDP_WERROR=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DHPOMDP_SANITIZE=ON -DHPOMDP_BUILD_BENCH=OFF
cmake --build "$build/asan" -j"$jobs"
stamp "sanitizer tests"
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1} \
UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  ctest --test-dir "$build/asan" --output-on-failure -j"$jobs" --label-exclude 'long|mpi'
asan_done=$SECONDS

stamp "fuzz (libFuzzer + address, undefined; clang)"
HPOMDP_BUILD_DIR="$build" bash "$root/scripts/fuzz.sh"
fuzz_done=$SECONDS

stamp "install and build the out-of-tree consumer and own plant"
rm -rf "$build/install" "$build/consumer" "$build/own_plant"
cmake --install "$build/release" --prefix "$build/install"
if [ -e "$build/install/include/hpomdp/tools" ] || [ -e "$build/install/include/tools" ]; then
  echo "the installed package holds the tool's headers" >&2
  exit 1
fi
cmake -S "$root/examples/consumer" -B "$build/consumer" -DCMAKE_PREFIX_PATH="$build/install" \
  -DCMAKE_BUILD_TYPE=Release
cmake --build "$build/consumer" -j"$jobs"
"$build/consumer/consumer"
"$build/consumer/consumer_bench" --benchmark_min_time=0.01
cmake -S "$root/examples/own_plant" -B "$build/own_plant" -DCMAKE_PREFIX_PATH="$build/install" \
  -DCMAKE_BUILD_TYPE=Release
cmake --build "$build/own_plant" -j"$jobs"
"$build/own_plant/own_plant"

printf '\nTimes: release build+tests %ds, sanitizer build+tests %ds, fuzz %ds, consumer %ds; total %ds\n' \
  "$release_done" "$((asan_done - release_done))" "$((fuzz_done - asan_done))" \
  "$((SECONDS - fuzz_done))" "$SECONDS"
