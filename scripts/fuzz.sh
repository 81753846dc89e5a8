#!/usr/bin/env bash
# Runs the libFuzzer harnesses of fuzz/ (description, URDF and scenario readers) for a bounded
# time each (RECOVERDYN_FUZZ_SECONDS, default 60) on their corpora in tests/data/fuzz/, with a
# per-input timeout (hangs) and an RSS limit (unbounded memory). Any crash, hang, leak,
# sanitizer report or out-of-memory fails the script and leaves the input under
# $build_dir/fuzz/findings/: fix the bug, then keep the input in tests/data/fuzz/<reader>/ so
# the corpus replay test (tests/inputs) checks it in every ctest run.
#
# The build directory (RECOVERDYN_FUZZ_BUILD_DIR, default build-sanitize) is the sanitized build
# of scripts/setup_and_test.sh: clang-14, ASan + UBSan, libFuzzer coverage instrumentation, and
# the test suite, so one build serves the sanitized ctest and the fuzzers. Only the fuzzer
# targets are built here. `fuzz.sh --configure DIR` only configures DIR that way.
set -euo pipefail
cd "$(dirname "$0")/.."
cxx=${RECOVERDYN_FUZZ_CXX:-clang++-14}
configure() {
  # -O2 like Release (the sanitized suite must stay fast), line tables only for the reports'
  # stack traces (full -g makes the GiNaC-heavy objects and links much larger and slower).
  cmake -S . -B "$1" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
    -DRECOVERDYN_SANITIZE=ON -DRECOVERDYN_FUZZ=ON -DRECOVERDYN_BUILD_BENCH=OFF -DRECOVERDYN_BUILD_PEERS=OFF
}
if [[ "${1:-}" == --configure ]]; then
  configure "${2:?fuzz.sh --configure DIR}"
  exit 0
fi
build_dir=${RECOVERDYN_FUZZ_BUILD_DIR:-build-sanitize}
seconds=${RECOVERDYN_FUZZ_SECONDS:-60}
jobs=${RECOVERDYN_JOBS:-$(nproc)}
source fuzz/sanitizer_env.sh
configure "$build_dir"
cmake --build "$build_dir" -j "$jobs" --target description_fuzzer urdf_fuzzer scenario_fuzzer
findings="$build_dir/fuzz/findings"
mkdir -p "$findings"
status=0
for reader in description urdf scenario; do
  work="$build_dir/fuzz/corpus_$reader"   # new inputs go here, the committed corpus stays clean
  mkdir -p "$work"
  echo "fuzz: $reader reader for ${seconds} s" >&2
  # allocator_may_return_null: a huge allocation is reported by -rss_limit_mb / -malloc_limit_mb
  # as out-of-memory (a finding) instead of an ASan abort without the input's context.
  ASAN_OPTIONS="$ASAN_OPTIONS:allocator_may_return_null=1" \
    "$build_dir/fuzz/${reader}_fuzzer" "$work" "tests/data/fuzz/$reader" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -artifact_prefix="$findings/${reader}-" -print_final_stats=1 || status=1
done
if ((status)); then
  echo "fuzz: findings in $findings (fix them, then add each input to tests/data/fuzz/<reader>/)" >&2
fi
exit $status
