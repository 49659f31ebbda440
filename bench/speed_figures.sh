#!/usr/bin/env bash
# The figures of docs/benchmarks.md, "Small networks: the flat-buffer engine", in one run: SAC/TD3/ACERAC update
# times at 32-32, 64-64 and 256-256, batch-1 acting, SAC on Pendulum for 10k steps with RLtools' example settings,
# SAC end to end on HalfCheetah, and ACERAC's FLOP-bound time, each under the libraries' own kernels and under
# finerl's default (auto), 1 thread (end to end: 2 threads).
#   bench/speed_figures.sh [build dir] > figures.txt       (about 5 minutes; run it on a quiet machine)
set -euo pipefail
B=${1:-build}
for f in "$B/bench/bench_baselines" "$B/bench/bench_acer" "$B/bench/profile_ops"; do
  [ -x "$f" ] || { echo "speed_figures: $f is not built (cmake --build $B --target bench_baselines bench_acer profile_ops)" >&2; exit 1; }
done
echo "# $(date -u +%FT%TZ) $(git rev-parse --short HEAD 2>/dev/null || echo '?') load: $(cut -d' ' -f1-3 /proc/loadavg)"
for k in library auto; do
  echo "## FINERL_CPU_KERNELS=$k"
  export FINERL_CPU_KERNELS=$k
  FINERL_THREADS=1 "$B/bench/bench_baselines" \
    --benchmark_filter='BM_SacUpdate|BM_SacActBatch1|BM_UpdateOther/td3|BM_SacPendulum10k64' 2>&1 | grep -E '^(kernels|BM_)'
  FINERL_THREADS=2 "$B/bench/bench_baselines" --benchmark_filter='BM_SacEndToEnd/HalfCheetah' 2>&1 | grep '^BM_'
  FINERL_THREADS=1 "$B/bench/bench_acer" --benchmark_filter='BM_Width/acerac/(2|20)/(32|256)|BM_Act/acerac' 2>&1 |
    grep '^BM_'
  for n in 2 20; do
    FINERL_THREADS=1 "$B/bench/profile_ops" acerac --n "$n" --hidden 256 --gemms 2>&1 |
      grep -E '^time:|measured / bound' | sed "s/^/acerac n=$n 256: /" || true
  done
done
echo "# end $(date -u +%FT%TZ) load: $(cut -d' ' -f1-3 /proc/loadavg)"
