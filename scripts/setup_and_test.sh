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
