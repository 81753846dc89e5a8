#!/usr/bin/env bash
# Runs the libFuzzer harnesses of fuzz/ (description, URDF and scenario readers) for a bounded
# time each (RECOVERDYN_FUZZ_SECONDS, default 60) on their corpora in tests/data/fuzz/, with a
# per-input timeout (hangs) and an RSS limit (unbounded memory). Any crash, hang, leak,
# sanitizer report or out-of-memory fails the script and leaves the input under
# $build_dir/fuzz/findings/: fix the bug, then keep the input in tests/data/fuzz/<reader>/ so
# the corpus replay test (tests/inputs) checks it in every ctest run.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${RECOVERDYN_FUZZ_BUILD_DIR:-build-fuzz}
seconds=${RECOVERDYN_FUZZ_SECONDS:-60}
jobs=${RECOVERDYN_JOBS:-$(nproc)}
cxx=${RECOVERDYN_FUZZ_CXX:-clang++-14}
cmake -S . -B "$build_dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DRECOVERDYN_FUZZ=ON -DRECOVERDYN_BUILD_TESTS=OFF
cmake --build "$build_dir" -j "$jobs" --target description_fuzzer urdf_fuzzer scenario_fuzzer
findings="$build_dir/fuzz/findings"
mkdir -p "$findings"
status=0
for reader in description urdf scenario; do
  work="$build_dir/fuzz/corpus_$reader"   # new inputs go here, the committed corpus stays clean
  mkdir -p "$work"
  echo "fuzz: $reader reader for ${seconds} s" >&2
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS=suppressions="$PWD/fuzz/lsan.supp" \
    "$build_dir/fuzz/${reader}_fuzzer" "$work" "tests/data/fuzz/$reader" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -artifact_prefix="$findings/${reader}-" -print_final_stats=1 || status=1
done
if ((status)); then
  echo "fuzz: findings in $findings (fix them, then add each input to tests/data/fuzz/<reader>/)" >&2
fi
exit $status
