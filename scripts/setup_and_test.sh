#!/usr/bin/env bash
# Builds recoverdyn and runs the whole test suite (ctest). This is the README's test command
# and exactly what .ci/run executes. Installs missing Debian packages first.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${RECOVERDYN_BUILD_DIR:-build}
jobs=${RECOVERDYN_JOBS:-$(nproc)}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$jobs"
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" --timeout 900

# Robustness (issue 8). The whole suite once more, built with AddressSanitizer and
# UndefinedBehaviorSanitizer in a second build directory; any report aborts the test
# (-fno-sanitize-recover, halt_on_error). Then each libFuzzer harness for a bounded time.
# Opt-in for now (RECOVERDYN_SANITIZER_BUILD=1, RECOVERDYN_FUZZ_SECONDS=60): the sanitized
# suite has not yet been run to completion here (CLN's static allocations need LSan
# suppressions), and both passes together would not fit CI's time budget on 2 cores.
if [[ "${RECOVERDYN_SANITIZER_BUILD:-0}" == 1 ]]; then
  sanitize_dir=${RECOVERDYN_SANITIZER_BUILD_DIR:-build-sanitize}
  cmake -S . -B "$sanitize_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRECOVERDYN_SANITIZE=ON
  cmake --build "$sanitize_dir" -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/fuzz/lsan.supp" \
    ctest --test-dir "$sanitize_dir" --output-on-failure -j "$jobs" --timeout 1800
fi
if [[ "${RECOVERDYN_FUZZ_SECONDS:-0}" != 0 ]]; then
  bash scripts/fuzz.sh
fi
