#!/usr/bin/env bash
# Sweep throughput (bench/sweep/README.md): paper 1 Fig. 2 recovery cases per second per core,
# 1 -> 2 threads, 2 MPI ranks against 2 threads, each best of REPS runs; with --1e5 also the wall
# time of the 10^5-case Fig. 3 sweep. Usage: bench/sweep/throughput.sh [BUILD_DIR] [--1e5]
# (default build). Prints one line per configuration; the load average first (timings on a
# shared machine are only comparable at the same load).
set -euo pipefail
repo="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$repo/build}"
bin="$build/recoverdyn"
reps="${REPS:-3}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
spec="$repo/bench/sweep/fig2_recovery_throughput.yaml"
cases=$(awk '/count:/ { gsub(/[^0-9]/, "", $NF); n = (n ? n : 1) * $NF } END { print n }' "$spec")
echo "machine: $(nproc) cores, $(uptime | sed 's/.*load average/load average/')"
best() {  # best wall and its user time over $reps runs of "$@"
  local best_wall=1e9 best_user=0
  for _ in $(seq "$reps"); do
    local t
    /usr/bin/time -o "$work/time" -f "%e %U" "$@" > /dev/null 2>&1
    read -r wall user < "$work/time"
    if awk -v a="$wall" -v b="$best_wall" 'BEGIN { exit !(a < b) }'; then best_wall=$wall best_user=$user; fi
  done
  echo "$best_wall $best_user"
}
report() {
  read -r wall user <<< "$2"
  awk -v label="$1" -v n="$cases" -v w="$wall" -v u="$user" \
    'BEGIN { printf "%-22s %d cases  wall %6.2f s  %7.1f cases/s  user %6.2f s  %7.1f cases/s/core-second\n", label, n, w, n / w, u, n / u }'
}
one=$(best "$bin" sweep "$spec" -o "$work/t1" --threads 1 -q); report "fig2 1 thread" "$one"
two=$(best "$bin" sweep "$spec" -o "$work/t2" --threads 2 -q); report "fig2 2 threads" "$two"
cmp -s "$work/t1/cases.csv" "$work/t2/cases.csv" && echo "  cases.csv identical (1 and 2 threads)"
if "$bin" sweep --help | grep -q "built with MPI" && command -v mpirun > /dev/null; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  mpi=$(best mpirun -n 2 --oversubscribe "$bin" sweep "$spec" -o "$work/m2" -q); report "fig2 2 MPI ranks" "$mpi"
  cmp -s "$work/t1/cases.csv" "$work/m2/cases.csv" && echo "  cases.csv identical (1 thread and 2 ranks)"
fi
if [ "${2:-}" = "--1e5" ]; then
  /usr/bin/time -f "fig3 1e5 cases, $(nproc) threads: wall %e s, user %U s" \
    "$bin" sweep "$repo/bench/sweep/fig3_1e5.yaml" -o "$work/fig3" -q
fi
