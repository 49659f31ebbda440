#!/bin/bash
# The benchmark figures of docs/benchmarks-acer.md and docs/benchmarks-baselines.md, in one go. Run it on a quiet
# machine (no training or build alongside) from the repository root after building: writes bench-out/*.txt.
set -euo pipefail
B=${BUILD:-build}/bench; O=${OUT:-bench-out}
mkdir -p "$O"
uptime > "$O/uptime_before.txt"
FINERL_THREADS=2 "$B/bench_baselines" > "$O/baselines_t2.txt" 2>&1
FINERL_THREADS=1 "$B/bench_baselines" --benchmark_filter='SacUpdate|Sgemm' > "$O/baselines_t1.txt" 2>&1
FINERL_THREADS=1 "$B/bench_acer" --benchmark_filter=Update --benchmark_min_time=0.5 > "$O/acer_update_t1.txt" 2>&1
FINERL_THREADS=1 FINERL_BENCH_GLIBC_MALLOC=1 "$B/bench_acer" --benchmark_filter=Update --benchmark_min_time=0.5 \
  > "$O/acer_update_t1_glibc.txt" 2>&1
FINERL_THREADS=1 "$B/bench_acer" --benchmark_filter=EnvSteps > "$O/acer_envsteps_t1.txt" 2>&1
uptime > "$O/uptime_after.txt"
echo "benchmarks written to $O/"
