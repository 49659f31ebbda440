#!/usr/bin/env bash
# finerl's SAC against RLtools' SAC Pendulum example, side by side, same settings, one thread each.
#
#   bench/compare_rltools.sh /path/to/rl-tools [runs]      (runs: default 3 per side, order alternating)
#
# RLtools (github.com/rl-tools/rl-tools) is not a dependency: pass a local checkout (git clone it anywhere). The
# script compiles its example src/rl/environments/pendulum/sac/cpu/training.cpp in BENCHMARK mode (no evaluation,
# no logging in the loop) with g++ -O3 -std=c++17 against OpenBLAS into a temporary directory, then times, per run:
#   RLtools        the example binary, OPENBLAS_NUM_THREADS=1
#   finerl CLI     finerl train --algo sac --env Pendulum --steps 10000 --threads 1 --set ... (below), process start
#                  included, no evaluation (train.evaluate=false, eval_every=0), one checkpoint at the end
#   finerl bench   build/bench/bench_baselines --benchmark_filter=BM_SacPendulum10k64, FINERL_THREADS=1
#                  (in-process; its settings are the bench's own: the script says which differ from RLtools')
# and prints wall and CPU (user + sys) time per run, the medians and the ratio finerl / RLtools. Afterwards,
# untimed: the final returns (RLtools: its example without BENCHMARK, whose last line is the mean return of 10
# deterministic episodes at step 10000; finerl: `finerl eval --episodes 10` of run 1's final policy).
#
# Environment: FINERL_BUILD (default <repo>/build), CXX (g++), RLTOOLS_CXXFLAGS (-O3; RLtools' own CMake benchmark
# target uses -Ofast -march=native), OPENBLAS_LIB (path of libopenblas.so*), BENCH=0 (skip the bench binary),
# RETURNS=0 (skip the returns), KEEP=1 (keep the temporary directory: logs, run folders, binaries).
#
# Settings mapping, written against RLtools 9acdf5c8 (training.cpp, rl/algorithms/sac/sac.h and
# rl/algorithms/sac/loop/core/config.h DefaultParameters, nn/optimizers/adam/adam.h, rl/environments/pendulum):
#
#   RLtools                                              finerl
#   STEP_LIMIT 10000                                     --steps 10000
#   N_ENVIRONMENTS 1, Pendulum (g 10, dt 0.05,           --env Pendulum (Gymnasium Pendulum-v1: same constants,
#     max torque 2, max speed 8, theta0 ~ U(-pi, pi),      reset, reward; action [-1, 1] x 2)
#     thetadot0 ~ U(-1, 1)), reward -(cost), unscaled    sac.reward_scale=1
#   EPISODE_STEP_LIMIT 200 (truncation, bootstrapped)    env.max_episode_steps=-1 (Pendulum's 200, truncation)
#   ACTOR/CRITIC_NUM_LAYERS 3, HIDDEN_DIM 64             sac.hidden=[64,64] (actor and both critics)
#   ACTOR/CRITIC_ACTIVATION_FUNCTION RELU, output id.    ReLU, linear output (fixed in finerl: matches)
#   Kaiming-uniform legacy init (= PyTorch default)      nn::Init::TorchDefault (fixed: matches)
#   ACTOR_BATCH_SIZE = CRITIC_BATCH_SIZE 100             sac.batch_size=100
#   REPLAY_BUFFER_CAP = STEP_LIMIT 10000                 sac.buffer_size=10000
#   N_WARMUP_STEPS 100 (uniform random in [-1, 1])       sac.learning_starts=100, sac.random_warmup=true
#   N_WARMUP_STEPS_CRITIC = _ACTOR 100                   (finerl: 9901 updates, after env steps 100..10000;
#                                                         RLtools: 9900, at loop steps 100..9999)
#   CRITIC/ACTOR_TRAINING_INTERVAL 1                     sac.update_every=1, sac.gradient_steps=1
#   CRITIC_TARGET_UPDATE_INTERVAL 1                      sac.target_update_interval=1
#   CRITIC_POLYAK 0.995 (no target actor)                sac.tau=0.005
#   GAMMA 0.99                                           sac.gamma=0.99
#   ALPHA 0.5, ADAPTIVE_ALPHA true                       sac.alpha=0.5, sac.auto_alpha=true
#   TARGET_ENTROPY -ACTION_DIM = -1                      sac.target_entropy=-1
#   LOG_STD bounds [-20, 2]                              fixed [-20, 2] in finerl (matches)
#   Adam (DEFAULT_PARAMETERS_TENSORFLOW) for actor,      sac.lr=1e-3 (actor, critic and alpha), sac.adam_eps=1e-7,
#     both critics and alpha: lr 1e-3, betas 0.9 /       betas 0.9 / 0.999 (fixed in finerl: match)
#     0.999, EPSILON 1e-7
#   (no random actions after warm-up)                    sac.random_action_prob=0, sac.negative_critic=false
#   OPENBLAS_NUM_THREADS=1                               --threads 1 (torch intra-op 1, BLAS 1); FINERL_THREADS=1
#   seed 0                                               --seed 0 (different generators: not the same numbers)
#
# Not matchable through finerl's config (no key; they change the learning curve, not the cost per step):
#   - Adam: RLtools clamps the bias-corrected second moment at EPSILON_SQRT = 1e-7 under the square root, so its
#     denominator is at least sqrt(1e-7) + 1e-7 = 3.2e-4; finerl (torch::optim::Adam) uses sqrt(v_hat) + eps.
#   - Temperature loss: RLtools' gradient on log alpha is alpha (H - H_target) (the loss on alpha, CleanRL's form),
#     finerl's is SB3's -(log pi + H_target) = H - H_target on log alpha: they differ by the factor alpha. RLtools
#     steps alpha after the actor (with the actor's sample), so its critic target uses the previous alpha; finerl
#     steps alpha first (same sample as the actor loss) and uses the new alpha in the target.
#   - tanh log-density: RLtools log(1 - tanh(u)^2 + 1e-6), finerl the exact softplus form without epsilon.
#   - RLtools' Pendulum steps in float32, finerl's in double (observations float32 in both).
#   Equivalent although written differently: RLtools trains the two critics one after the other with one Adam
#   each on the same batch and target, finerl both at once with loss (MSE1 + MSE2) / 2 and one Adam (the same
#   per-parameter gradients and Adam states); RLtools updates the targets before the actor step, finerl after it
#   (the actor loss uses the online critics in both).
set -euo pipefail

die() {
  echo "compare_rltools: $*" >&2
  exit 1
}
usage() {
  sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

[[ $# -ge 1 && $# -le 2 ]] || usage
[[ $1 == -h || $1 == --help ]] && usage
RLT=$1
RUNS=${2:-3}
[[ $RUNS =~ ^[1-9][0-9]*$ ]] || die "runs must be a positive integer, got '$RUNS'"

REPO=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${FINERL_BUILD:-$REPO/build}
FINERL_BIN=$BUILD/apps/finerl/finerl
BENCH_BIN=$BUILD/bench/bench_baselines
BENCH=${BENCH:-1}
RETURNS=${RETURNS:-1}
CXX=${CXX:-g++}
RLTOOLS_CXXFLAGS=${RLTOOLS_CXXFLAGS:--O3}

# --- checks -----------------------------------------------------------------------------------------------------
[[ -d $RLT ]] || die "'$RLT' is not a directory (pass the path of an RLtools checkout: git clone https://github.com/rl-tools/rl-tools)"
RLT=$(cd "$RLT" && pwd)
[[ -d $RLT/include/rl_tools ]] || die "'$RLT' is not an RLtools checkout (no include/rl_tools/)"
SRC=$RLT/src/rl/environments/pendulum/sac/cpu/training.cpp
if [[ ! -f $SRC ]]; then
  SRC=$(find "$RLT/src" -path '*pendulum*/sac/cpu/*' -name 'training.cpp' 2>/dev/null | head -n 1 || true)
  [[ -n $SRC ]] || die "'$RLT' has no SAC Pendulum CPU example (src/rl/environments/pendulum/sac/cpu/training.cpp)"
fi
if [[ ! -x $FINERL_BIN ]]; then
  die "finerl is not built ($FINERL_BIN missing): run 'make build' in $REPO, or
  cmake -S $REPO -B $BUILD -DCMAKE_BUILD_TYPE=Release && cmake --build $BUILD -j2 --target finerl bench_baselines"
fi
if [[ $BENCH == 1 && ! -x $BENCH_BIN ]]; then
  echo "compare_rltools: $BENCH_BIN missing (build it: cmake --build $BUILD -j2 --target bench_baselines;" \
    "needs Google Benchmark, libbenchmark-dev); skipping the in-process bench" >&2
  BENCH=0
fi
command -v "$CXX" >/dev/null || die "no C++ compiler '$CXX' (apt-get install g++, or set CXX)"

find_openblas() {
  if [[ -n ${OPENBLAS_LIB:-} ]]; then
    [[ -f $OPENBLAS_LIB ]] || die "OPENBLAS_LIB=$OPENBLAS_LIB does not exist"
    echo "$OPENBLAS_LIB"
    return
  fi
  local f
  if command -v ldconfig >/dev/null; then
    f=$(ldconfig -p 2>/dev/null | awk '/libopenblas\.so/ && /x86-64|x86_64|64bit/ {print $NF; exit}')
    [[ -z $f ]] && f=$(ldconfig -p 2>/dev/null | awk '/libopenblas\.so/ {print $NF; exit}')
    [[ -n $f ]] && { echo "$f"; return; }
  fi
  for f in /usr/lib/x86_64-linux-gnu/libopenblas.so.0 /usr/lib/x86_64-linux-gnu/libopenblas.so \
    /usr/lib64/libopenblas.so.0 /usr/lib/libopenblas.so.0 /usr/local/lib/libopenblas.so; do
    [[ -f $f ]] && { echo "$f"; return; }
  done
  die "no OpenBLAS found (Debian: apt-get install libopenblas-dev), or set OPENBLAS_LIB=/path/to/libopenblas.so"
}
OPENBLAS=$(find_openblas)

WORK=$(mktemp -d "${TMPDIR:-/tmp}/compare_rltools.XXXXXX")
cleanup() {
  if [[ ${KEEP:-0} == 1 ]]; then echo "kept: $WORK"; else rm -rf "$WORK"; fi
}
trap cleanup EXIT

export OPENBLAS_NUM_THREADS=1 FINERL_THREADS=1

# --- timing -----------------------------------------------------------------------------------------------------
# measure LOG CMD...: runs CMD with stdout+stderr to LOG; sets M_WALL, M_USER, M_SYS, M_CPU (seconds).
measure() {
  local log=$1 tf=$WORK/time.txt
  shift
  if [[ -x /usr/bin/time ]]; then
    if ! /usr/bin/time -f '%e %U %S' -o "$tf" "$@" >"$log" 2>&1; then
      tail -n 20 "$log" >&2
      die "failed: $* (log above)"
    fi
  else
    local TIMEFORMAT='%R %U %S'
    if ! { time "$@" >"$log" 2>&1; } 2>"$tf"; then
      tail -n 20 "$log" >&2
      die "failed: $* (log above)"
    fi
  fi
  read -r M_WALL M_USER M_SYS < <(tail -n 1 "$tf")
  M_CPU=$(awk -v u="$M_USER" -v s="$M_SYS" 'BEGIN {printf "%.2f", u + s}')
}
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {if (NR % 2) print a[(NR + 1) / 2]; else printf "%.2f\n", (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }

# --- the RLtools example ----------------------------------------------------------------------------------------
RLT_COMMIT=$(git -C "$RLT" rev-parse --short=8 HEAD 2>/dev/null || echo "unknown commit")
DEFS=(-DRL_TOOLS_BACKEND_ENABLE_OPENBLAS -DRL_TOOLS_BACKEND_ENABLE_BLAS -DRL_TOOLS_DISABLE_HDF5
  -DRL_TOOLS_DISABLE_TENSORBOARD)
# The example's settings sit in training.cpp and the headers next to it (training.h).
SRC_FILES=("$SRC")
for f in "$(dirname "$SRC")"/*.h; do [[ -f $f ]] && SRC_FILES+=("$f"); done
MODE=BENCHMARK
if ! grep -q 'ifdef BENCHMARK' "${SRC_FILES[@]}"; then
  MODE="(no BENCHMARK mode in this checkout: timed as is, evaluation included)"
  echo "compare_rltools: warning: $SRC has no BENCHMARK mode" >&2
fi
# Warn where the example or RLtools' defaults no longer say what the mapping above assumes.
check_rlt() { # FILE PATTERN WHAT
  grep -Eq "$2" "$RLT/include/rl_tools/$1" 2>/dev/null || grep -Eq "$2" "${SRC_FILES[@]}" ||
    echo "compare_rltools: warning: RLtools $1 no longer shows $3; the settings mapping (top of $0) was written for 9acdf5c8" >&2
}
check_rlt rl/algorithms/sac/sac.h 'T ALPHA = 0\.5' 'ALPHA = 0.5'
check_rlt rl/algorithms/sac/sac.h 'GAMMA = 0\.99' 'GAMMA = 0.99'
check_rlt rl/algorithms/sac/sac.h 'CRITIC_POLYAK = 1\.0 - 0\.005' 'CRITIC_POLYAK = 0.995'
check_rlt nn/optimizers/adam/adam.h 'ALPHA = 0\.001' 'Adam lr 1e-3'
check_rlt nn/optimizers/adam/adam.h 'EPSILON = 1e-7' 'Adam EPSILON 1e-7'
check_rlt rl/algorithms/sac/loop/core/config.h 'N_WARMUP_STEPS = 100' 'N_WARMUP_STEPS = 100'
grep -Eq 'BATCH_SIZE = 100' "${SRC_FILES[@]}" || echo "compare_rltools: warning: the example's batch size is not 100" >&2
grep -Eq 'STEP_LIMIT = 10000' "${SRC_FILES[@]}" || echo "compare_rltools: warning: the example's STEP_LIMIT is not 10000" >&2
grep -Eq 'HIDDEN_DIM = 64' "${SRC_FILES[@]}" || echo "compare_rltools: warning: the example's hidden width is not 64" >&2

compile_rlt() { # OUT [extra defines...]
  local out=$1
  shift
  # shellcheck disable=SC2086  # RLTOOLS_CXXFLAGS is a list of flags
  "$CXX" -std=c++17 $RLTOOLS_CXXFLAGS -I"$RLT/include" "${DEFS[@]}" "$@" "$SRC" -o "$out" -pthread "$OPENBLAS" \
    >"$out.log" 2>&1 || {
    tail -n 30 "$out.log" >&2
    die "compiling the RLtools example failed (log above)"
  }
}
echo "== compiling RLtools $RLT_COMMIT ${SRC#"$RLT"/} ($MODE; $CXX -std=c++17 $RLTOOLS_CXXFLAGS, $OPENBLAS)"
BENCH_DEFS=()
[[ $MODE == BENCHMARK ]] && BENCH_DEFS=(-DBENCHMARK)
compile_rlt "$WORK/rltools_sac" "${BENCH_DEFS[@]}"
if command -v nm >/dev/null && ! nm -D "$WORK/rltools_sac" 2>/dev/null | grep -q cblas_sgemm; then
  echo "compare_rltools: warning: the RLtools binary does not call cblas_sgemm (OpenBLAS backend not active?)" >&2
fi

# --- finerl settings --------------------------------------------------------------------------------------------
SETS=('sac.hidden=[64,64]' sac.batch_size=100 sac.buffer_size=10000 sac.learning_starts=100 sac.random_warmup=true
  sac.update_every=1 sac.gradient_steps=1 sac.target_update_interval=1 sac.tau=0.005 sac.gamma=0.99
  sac.lr=1e-3 sac.adam_eps=1e-7 sac.alpha=0.5 sac.auto_alpha=true sac.target_entropy=-1 sac.reward_scale=1
  sac.random_action_prob=0 sac.negative_critic=false env.max_episode_steps=-1
  train.evaluate=false train.eval_every=0 train.checkpoint_every=0 train.progress=none)
SET_ARGS=()
for s in "${SETS[@]}"; do SET_ARGS+=(--set "$s"); done

# Which of the RLtools settings BM_SacPendulum10k64 sets (read from its source; the binary may be older).
BENCH_NOTE=""
if [[ $BENCH == 1 ]]; then
  body=$(sed -n '/^void BM_SacPendulum10k64/,/^}/p' "$REPO/bench/bench_baselines.cpp" 2>/dev/null || true)
  missing=()
  want() { grep -Eq "\"sac\.$1\", *$2" <<<"$body" || missing+=("$3"); }
  want hidden '\{"64", *"64"\}' 'hidden 64-64'
  want batch_size '"100"' 'batch 100'
  want buffer_size '"(10000|1e4)"' 'buffer 10000'
  want learning_starts '"100"' 'learning start 100'
  want lr '"(1e-3|0\.001)"' 'lr 1e-3'
  want adam_eps '"1e-7"' 'Adam eps 1e-7'
  want alpha '"0\.5"' 'alpha 0.5'
  if [[ -z $body ]]; then
    BENCH_NOTE="(BM_SacPendulum10k64 not found in bench/bench_baselines.cpp)"
  elif [[ ${#missing[@]} -gt 0 ]]; then
    list=${missing[0]}
    for m in "${missing[@]:1}"; do list+=", $m"; done
    BENCH_NOTE="settings differ: the bench does not set $list (finerl's defaults instead)"
  else
    BENCH_NOTE="settings match"
  fi
fi

# --- the runs ---------------------------------------------------------------------------------------------------
CPU_MODEL=$(awk -F': ' '/^model name/ {print $2; exit}' /proc/cpuinfo 2>/dev/null || echo unknown)
FINERL_COMMIT=$(git -C "$REPO" rev-parse --short HEAD 2>/dev/null || echo unknown)
git -C "$REPO" diff --quiet HEAD 2>/dev/null || FINERL_COMMIT="$FINERL_COMMIT (working tree differs from HEAD)"
# The label is the repository's commit; say so where the binary predates it (not rebuilt since).
head_time=$(git -C "$REPO" log -1 --format=%ct 2>/dev/null || echo 0)
if [[ $(stat -c %Y "$FINERL_BIN") -lt $head_time ]]; then
  FINERL_COMMIT="$FINERL_COMMIT; warning: $FINERL_BIN is older than that commit (rebuild, or label it yourself)"
fi
LOAD_BEFORE=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)
echo "== $(date -u '+%Y-%m-%d %H:%M UTC'); $CPU_MODEL, $(nproc) cores; load average $LOAD_BEFORE"
echo "   finerl $FINERL_COMMIT, binaries in $BUILD; RLtools $RLT_COMMIT"
echo "   OPENBLAS_NUM_THREADS=1 FINERL_THREADS=1 OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-unset} FINERL_CPU_KERNELS=${FINERL_CPU_KERNELS:-unset}"
echo "   finerl train --algo sac --env Pendulum --steps 10000 --seed 0 --threads 1 --set ${SETS[*]}"
if [[ $BENCH == 1 ]]; then echo "   bench: BM_SacPendulum10k64, $BENCH_NOTE"; fi
echo

declare -a R_CPU R_WALL C_CPU C_WALL B_CPU B_WALL
ROWS=()
run_rltools() {
  measure "$WORK/rltools_$1.log" "$WORK/rltools_sac"
  local t
  t=$(awk '/^Time: / {sub(/^Time: /, ""); sub(/s$/, ""); print; exit}' "$WORK/rltools_$1.log")
  R_CPU+=("$M_CPU")
  R_WALL+=("$M_WALL")
  ROWS+=("$(printf '%-4s %-13s %8s %8s %7s %7s   %s' "$1" RLtools "$M_WALL" "$M_CPU" "$M_USER" "$M_SYS" "loop ${t:-?} s (its own clock)")")
}
run_cli() {
  local out=$WORK/finerl_run$1
  measure "$WORK/finerl_cli_$1.log" "$FINERL_BIN" train --algo sac --env Pendulum --steps 10000 --seed 0 \
    --threads 1 --out "$out" "${SET_ARGS[@]}"
  local t
  t=$(awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "wall_time_s") c = i; next} {v = $c} END {printf "%.2f", v}' "$out/metrics.csv")
  C_CPU+=("$M_CPU")
  C_WALL+=("$M_WALL")
  ROWS+=("$(printf '%-4s %-13s %8s %8s %7s %7s   %s' "$1" "finerl CLI" "$M_WALL" "$M_CPU" "$M_USER" "$M_SYS" "trainer wall ${t} s (metrics.csv)")")
}
run_bench() {
  measure "$WORK/finerl_bench_$1.log" "$BENCH_BIN" --benchmark_filter='^BM_SacPendulum10k64' \
    --benchmark_out="$WORK/bench_$1.csv" --benchmark_out_format=csv
  local t
  t=$(awk -F, '/^"BM_SacPendulum10k64/ {printf "real %.2f s, CPU %.2f s", $3, $4; exit}' "$WORK/bench_$1.csv")
  [[ -n $t ]] || die "BM_SacPendulum10k64 did not run (see $WORK/finerl_bench_$1.log; KEEP=1 keeps it)"
  B_CPU+=("$M_CPU")
  B_WALL+=("$M_WALL")
  ROWS+=("$(printf '%-4s %-13s %8s %8s %7s %7s   %s' "$1" "finerl bench" "$M_WALL" "$M_CPU" "$M_USER" "$M_SYS" "benchmark $t")")
}

printf '%-4s %-13s %8s %8s %7s %7s   %s\n' run side wall_s cpu_s user_s sys_s note
for ((i = 1; i <= RUNS; i++)); do
  ROWS=()
  if ((i % 2)); then
    run_rltools "$i"
    run_cli "$i"
    if [[ $BENCH == 1 ]]; then run_bench "$i"; fi
  else
    if [[ $BENCH == 1 ]]; then run_bench "$i"; fi
    run_cli "$i"
    run_rltools "$i"
  fi
  printf '%s\n' "${ROWS[@]}"
done
LOAD_AFTER=$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo unknown)

# --- summary ----------------------------------------------------------------------------------------------------
r_cpu=$(median "${R_CPU[@]}")
r_wall=$(median "${R_WALL[@]}")
c_cpu=$(median "${C_CPU[@]}")
c_wall=$(median "${C_WALL[@]}")
echo
echo "== summary: median of $RUNS runs (load average $LOAD_BEFORE before, $LOAD_AFTER after)"
printf '%-13s %12s %12s %18s %19s\n' side "CPU s" "wall s" "CPU finerl/RLtools" "wall finerl/RLtools"
printf '%-13s %12s %12s %18s %19s\n' RLtools "$r_cpu" "$r_wall" - -
printf '%-13s %12s %12s %18s %19s\n' "finerl CLI" "$c_cpu" "$c_wall" "$(ratio "$c_cpu" "$r_cpu")" "$(ratio "$c_wall" "$r_wall")"
if [[ $BENCH == 1 ]]; then
  b_cpu=$(median "${B_CPU[@]}")
  b_wall=$(median "${B_WALL[@]}")
  printf '%-13s %12s %12s %18s %19s\n' "finerl bench" "$b_cpu" "$b_wall" "$(ratio "$b_cpu" "$r_cpu")" "$(ratio "$b_wall" "$r_wall")"
  echo "(finerl bench: $BENCH_NOTE)"
fi

# --- returns (untimed) ------------------------------------------------------------------------------------------
if [[ $RETURNS == 1 ]]; then
  echo
  echo "== final returns (untimed; 10 deterministic episodes each)"
  if [[ $MODE == BENCHMARK ]]; then
    compile_rlt "$WORK/rltools_sac_eval"
    (cd "$WORK" && "$WORK/rltools_sac_eval" >"$WORK/rltools_eval.log" 2>&1) ||
      die "the RLtools evaluation build failed to run (see $WORK/rltools_eval.log; KEEP=1 keeps it)"
    rl_log=$WORK/rltools_eval.log
  else
    rl_log=$WORK/rltools_1.log
  fi
  # Its last evaluation line: "Step: 10000/10000 Mean return: -184.083 Mean episode length: 200".
  rl_ret=$(awk '/Mean return:/ {s = $2; r = $5} END {if (r != "") printf "return %s at step %s", r, s}' "$rl_log")
  echo "RLtools (seed 0, the example without BENCHMARK): ${rl_ret:-no return printed}"
  "$FINERL_BIN" eval --run "$WORK/finerl_run1" --episodes 10 --checkpoint latest >"$WORK/finerl_eval.log" 2>&1 ||
    die "finerl eval failed (see $WORK/finerl_eval.log; KEEP=1 keeps it)"
  echo "finerl  (seed 0, run 1's final policy):          $(grep -m1 'return' "$WORK/finerl_eval.log" | sed 's/.*: return/return/')"
fi
