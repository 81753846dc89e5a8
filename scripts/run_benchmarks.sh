#!/usr/bin/env bash
# The benchmark suite (bench/README.md): kernels vs MuJoCo / DART / KDL, then the
# generator's wall time and peak memory vs SymPy. Default: everything in well under 15 minutes on
# 2 cores (SymPy capped at 60 s per case). --full: SymPy with the issue's 10-minute cap per case.
# --cases a,b: only these generator cases (e.g. --cases iiwa7_fixed,rx90_general --full).
#   scripts/run_benchmarks.sh [--full] [--build DIR] [--out DIR] [--only kernels|generator] [--cases LIST]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-bench
out=$root/bench/results
sympy_cap=60
only=
cases_filter=
while [[ $# -gt 0 ]]; do
  case $1 in
    --full) sympy_cap=600 ;;
    --build) build=$2; shift ;;
    --out) out=$2; shift ;;
    --only) only=$2; shift ;;
    --cases) cases_filter=$2; shift ;;
    *) echo "usage: $0 [--full] [--build DIR] [--out DIR] [--only kernels|generator] [--cases LIST]" >&2; exit 2 ;;
  esac
  shift
done
mkdir -p "$out"
if [[ ! -x $build/recoverdyn || ! -x $build/bench/recoverdyn_kernel_bench ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  make -C "$build" -j2 recoverdyn recoverdyn_kernel_bench
fi
{ echo "date: $(date -Is)"; echo "commit: $(git -C "$root" rev-parse --short HEAD)"; echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')";
  echo "cores: $(nproc)"; echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"; } > "$out/machine.txt"

if [[ -z $only || $only == kernels ]]; then
  # Medians of 5 repetitions; JSON for bench/report.py.
  "$build/bench/recoverdyn_kernel_bench" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_min_time=0.05 --benchmark_out="$out/kernels.json" --benchmark_out_format=json 2> "$out/kernels_stderr.txt" >/dev/null
  python3 "$root/bench/report.py" kernels "$out/kernels.json" > "$out/kernels.md"
  cat "$out/kernels.md"
fi

if [[ -z $only || $only == generator ]]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  cases=()
  for n in 2 3 4 5 6 7 8; do
    for mode in fixed free; do
      python3 "$root/bench/planar_chain.py" $n $mode "$work/planar${n}_${mode}.yaml"
      cases+=("planar${n}_${mode}|$work/planar${n}_${mode}.yaml|planar $n $mode")
    done
  done
  cases+=("iiwa7_fixed|$root/robots/iiwa7_fixed.yaml|yaml $root/robots/iiwa7_fixed.yaml")
  cases+=("iiwa7_free_floating|$root/robots/iiwa7_free_floating.yaml|yaml $root/robots/iiwa7_free_floating.yaml")
  cases+=("rx90_general|$root/robots/rx90_general.yaml|rx90")
  : > "$out/generator.txt"
  for c in "${cases[@]}"; do
    IFS='|' read -r name yaml sympy_args <<< "$c"
    if [[ -n $cases_filter && ",$cases_filter," != *",$name,"* ]]; then continue; fi
    # recoverdyn, like for like with SymPy: `--kernels dynamics` (H and C qd, CSE, emission), its
    # in-process --timing total (no process start-up or determinism re-exec), median of 5 runs;
    # wall time and peak RSS of the process from GNU time (last run).
    totals=()
    for run in 1 2 3 4 5; do
      /usr/bin/time -f "%e %M" -o "$work/time" "$build/recoverdyn" generate "$yaml" -o "$work/dyn_$name" --kernels dynamics \
        --timing > /dev/null 2> "$work/timing" || echo "recoverdyn --kernels dynamics failed on $name" >&2
      totals+=("$(sed -n 's/.*total \([0-9.]*\) s.*/\1/p' "$work/timing")")
    done
    dyn_s=$(printf '%s\n' "${totals[@]}" | sort -g | sed -n 3p)
    read -r dyn_wall dyn_kb < "$work/time"
    # The full library (every kernel, the exact analysis for the failure-recovery kernels).
    /usr/bin/time -f "%e %M" -o "$work/time" "$build/recoverdyn" generate "$yaml" -o "$work/gen_$name" >/dev/null 2>&1 || echo "recoverdyn failed on $name" >&2
    read -r rd_s rd_kb < "$work/time"
    # SymPy: H and C qd, cse, ccode; capped.
    sp_s=timeout; sp_kb=-
    if /usr/bin/time -f "%e %M" -o "$work/time" timeout "$sympy_cap" python3 "$root/bench/sympy/lagrangian.py" $sympy_args > "$work/sympy_out" 2>&1; then
      sp_s=$(sed -n 's/.*seconds=\([0-9.]*\).*/\1/p' "$work/sympy_out")
      read -r _ sp_kb < "$work/time"
    else
      sp_s=">$sympy_cap"
    fi
    echo "$name $dyn_s $dyn_wall $dyn_kb $rd_s $rd_kb $sp_s $sp_kb" | tee -a "$out/generator.txt"
  done
  python3 "$root/bench/report.py" generator "$out/generator.txt" > "$out/generator.md"
  cat "$out/generator.md"
fi
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"
