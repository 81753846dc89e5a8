#!/usr/bin/env bash
# Builds recoverdyn and runs the whole test suite (ctest). This is the README's test command
# and exactly what .ci/run executes. Installs missing Debian packages first.
#
# Three passes, all on by default:
#   1. Release build (build/) and ctest.
#   2. The whole suite once more, built with clang-14, AddressSanitizer and
#      UndefinedBehaviorSanitizer (build-sanitize/): any report fails the test that produced it.
#      Without tests/peers (RECOVERDYN_BUILD_PEERS=OFF): the engines it compares with are not
#      instrumented, and the recoverdyn code it runs is run by the other areas.
#      Skip with RECOVERDYN_SANITIZER_BUILD=0.
#   3. The libFuzzer harnesses of fuzz/ for RECOVERDYN_FUZZ_SECONDS each (default 60; 0 skips),
#      scripts/fuzz.sh. They are built in the same sanitized build directory: one clang build
#      (ASan + UBSan + libFuzzer's coverage instrumentation, RECOVERDYN_FUZZ) serves both the
#      sanitized ctest and the fuzzers, instead of a third full build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${RECOVERDYN_BUILD_DIR:-build}
jobs=${RECOVERDYN_JOBS:-$(nproc)}
elapsed() { echo "setup_and_test: $1 took $((SECONDS - $2)) s" >&2; }

start=$SECONDS
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$jobs"
elapsed "Release build" $start; start=$SECONDS
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900
elapsed "Release ctest" $start

sanitize_dir=${RECOVERDYN_SANITIZER_BUILD_DIR:-build-sanitize}
if [[ "${RECOVERDYN_SANITIZER_BUILD:-1}" != 0 ]]; then
  # The sanitizer options for everything that runs the instrumented binaries: the build
  # itself (catch_discover_tests runs each test executable to list its tests) and ctest.
  # fuzz/sanitizer_env.sh: halt on the first report, LSan/UBSan suppressions for Debian libraries.
  source fuzz/sanitizer_env.sh
  start=$SECONDS
  bash scripts/fuzz.sh --configure "$sanitize_dir"
  cmake --build "$sanitize_dir" -j "$jobs"
  elapsed "sanitized build" $start; start=$SECONDS
  # Every test at its full problem size: the sanitized suite takes about as long as the
  # Release one (no test needed a smaller size under ASan).
  ctest --test-dir "$sanitize_dir" --output-on-failure -j "$jobs" --timeout 1800
  elapsed "sanitized ctest" $start
fi
if [[ "${RECOVERDYN_FUZZ_SECONDS:-60}" != 0 ]]; then
  start=$SECONDS
  RECOVERDYN_FUZZ_BUILD_DIR="$sanitize_dir" bash scripts/fuzz.sh
  elapsed "fuzzing" $start
fi
