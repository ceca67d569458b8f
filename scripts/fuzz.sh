#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with Debian's clang in a build directory of their own
# and runs each one for a bounded time over a scratch copy of its committed seed corpus.
#   bash scripts/fuzz.sh [TARGET...]      all targets listed by the build, or only these
# Environment: HPOMDP_FUZZ_SECONDS (per target, default 45), HPOMDP_FUZZ_SEED (libFuzzer's -seed,
# default 1: every run mutates the same sequence of inputs, so a run that passed here passes on a
# slower machine, which covers a prefix of that sequence; 0: libFuzzer picks a seed, for
# exploratory runs outside CI), HPOMDP_JOBS (default 2),
# HPOMDP_BUILD_DIR (default ./build; this script uses $HPOMDP_BUILD_DIR/fuzz).
# Only the fuzz targets and the libraries they link are built: -O1 -g1, libFuzzer + ASan + UBSan
# on the targets, fuzzer-no-link + ASan + UBSan on the libraries. A crash, a sanitizer report, an
# input slower than 10 s or more than 2 GB of memory fails the run; the failing input is written to
# $HPOMDP_BUILD_DIR/fuzz/artifacts/ and the exit status is non-zero. The committed corpus is never
# modified: new inputs go to $HPOMDP_BUILD_DIR/fuzz/corpus/TARGET.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${HPOMDP_BUILD_DIR:-$root/build}/fuzz
seconds=${HPOMDP_FUZZ_SECONDS:-45}
seed=${HPOMDP_FUZZ_SEED:-1}
jobs=${HPOMDP_JOBS:-2}
cxx=${HPOMDP_FUZZ_CXX:-clang++}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

mkdir -p "$build"
start=$SECONDS
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
  -DHPOMDP_BUILD_FUZZERS=ON -DHPOMDP_BUILD_TESTS=OFF -DHPOMDP_BUILD_BENCH=OFF -DHPOMDP_WERROR=OFF \
  >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
if [ $# -gt 0 ]; then
  cmake --build "$build" -j"$jobs" --target "$@"
else
  cmake --build "$build" -j"$jobs" --target hpomdp_fuzzers
fi
printf 'fuzz: configure and build %ds\n' "$((SECONDS - start))"

mapfile -t manifests < <(ls "$build"/fuzzers/*.txt)
mkdir -p "$build/artifacts" "$build/corpus"
ran=0
for manifest in "${manifests[@]}"; do
  name=$(basename "$manifest" .txt)
  if [ $# -gt 0 ] && ! printf '%s\n' "$@" | grep -qx "$name"; then continue; fi
  { read -r exe; read -r seeds; } <"$manifest"
  [ -x "$exe" ] || { echo "fuzz: $name is listed but $exe was not built"; exit 1; }
  scratch=$build/corpus/$name
  rm -rf "$scratch"; mkdir -p "$scratch"
  t0=$SECONDS
  # The first corpus folder receives the new inputs; the committed seeds are only read.
  "$exe" "$scratch" "$seeds" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$build/artifacts/$name-" -print_final_stats=1 \
    >"$build/$name.log" 2>&1 || { tail -n 60 "$build/$name.log"; echo "fuzz: $name FAILED"; exit 1; }
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/$name.log")
  printf 'fuzz: %s passed: %s inputs in %ds over %d seeds\n' "$name" "${execs:-?}" \
    "$((SECONDS - t0))" "$(ls "$seeds" | wc -l)"
  ran=$((ran + 1))
done
[ "$ran" -gt 0 ] || { echo "fuzz: no fuzz target ran"; exit 1; }
printf 'fuzz: %d target(s), %ds in all\n' "$ran" "$((SECONDS - start))"
