#!/usr/bin/env bash
# Builds recoverdyn and runs the main job: the papers' examples end to end (analysis reports,
# simulations, figures) into one output folder with an index. The README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build_dir=${RECOVERDYN_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j "$(nproc)"
RECOVERDYN="$build_dir/recoverdyn" bash scripts/main_job.sh "${1:-out}"
