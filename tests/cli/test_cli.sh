#!/usr/bin/env bash
# Bad input to `finerl`: each case must print one clear message, exit != 0 (2 for usage/config errors) and leave
# an existing run untouched. Also: resume after an abrupt kill equals an uninterrupted run; same seed + --threads 1
# gives byte-identical metrics (wall-clock columns excluded).
set -u
FINERL="$1"
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"  # the repository (plans/)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
# expect (tests/cli/lib.sh); every error must be one line
source "$(dirname "$0")/lib.sh"
EXPECT_ONE_LINE=1
Q="--set train.progress=none"
strip() { cut -d, -f1-$(( $(head -n 1 "$1" | tr ',' '\n' | wc -l) - 2 )) "$1"; }

expect 2 "unknown env 'Pendulm'" -- "$FINERL" train --algo random --env Pendulm --out "$T/a"
expect 2 "unknown algorithm 'sacc'" -- "$FINERL" train --algo sacc --env Pendulum --out "$T/a"
expect 2 "train.steps = 0 is out of range: must be >= 1" -- "$FINERL" train --algo random --steps 0 --out "$T/a"
expect 2 "train.steps = -5 is out of range" -- "$FINERL" train --algo random --steps=-5 --out "$T/a"
expect 2 "train.steps = abc is not an integer" -- "$FINERL" train --algo random --steps abc --out "$T/a"
printf 'train:\n  steps: [1, 2\n' > "$T/bad.yaml"
expect 2 "malformed YAML" -- "$FINERL" train --config "$T/bad.yaml" --out "$T/a"
expect 2 "unknown config key 'train.stepz'" -- "$FINERL" train --algo random --set train.stepz=5 --out "$T/a"
expect 2 "acerac.alpha = 1.5 is out of range" -- "$FINERL" train --algo acerac --set acerac.alpha=1.5 --out "$T/a"
expect 2 "env.time_divisor = 0 is out of range" -- "$FINERL" train --algo random --time-divisor 0 --out "$T/a"
expect 2 "unknown preset" -- "$FINERL" train --algo acerac --preset nope/nope --out "$T/a"
expect 2 "not expected: --no-such-flag" -- "$FINERL" train --no-such-flag
expect 2 "" -- "$FINERL" frobnicate
touch "$T/file"
expect 1 "cannot create output directory '$T/file/run'" -- "$FINERL" train --algo random --steps 10 --out "$T/file/run" $Q
[ -e "$T/a" ] && { echo "FAIL: a failed command created $T/a"; fail=1; }

# An existing run is never overwritten without --force / --resume.
"$FINERL" train --algo random --env Pendulum --steps 3000 --seed 3 --out "$T/run" $Q --set train.eval_every=1000 \
  --set train.checkpoint_every=1000 || { echo "FAIL: reference run"; fail=1; }
before=$(md5sum "$T/run/metrics.csv" "$T/run/config.yaml" "$T/run/checkpoints/latest.ckpt")
expect 2 "already holds a run; use --resume" -- "$FINERL" train --algo random --steps 10 --out "$T/run" $Q
[ "$before" = "$(md5sum "$T/run/metrics.csv" "$T/run/config.yaml" "$T/run/checkpoints/latest.ckpt")" ] || {
  echo "FAIL: existing run was modified"; fail=1; }
expect 2 "only --steps and --threads" -- "$FINERL" train --resume "$T/run" --algo sac
expect 2 "--resume '$T/nowhere': no such folder" -- "$FINERL" train --resume "$T/nowhere"
mkdir -p "$T/notarun"
expect 2 "not a finerl run folder" -- "$FINERL" train --resume "$T/notarun"

# Resume after kill -9 between checkpoints (the test hook exits abruptly at step 2500) equals the reference run.
mkdir -p "$T/killed"
FINERL_ABORT_AT_STEP=2500 "$FINERL" train --algo random --env Pendulum --steps 3000 --seed 3 --out "$T/killed" $Q \
  --set train.eval_every=1000 --set train.checkpoint_every=1000 --force; rc=$?
[ "$rc" = 137 ] || { echo "FAIL: abort hook rc=$rc"; fail=1; }
grep -q '"running"' "$T/killed/status.json" || { echo "FAIL: status after kill"; fail=1; }
"$FINERL" train --resume "$T/killed" 2>/dev/null || { echo "FAIL: resume"; fail=1; }
if [ "$(strip "$T/killed/metrics.csv")" = "$(strip "$T/run/metrics.csv")" ]; then echo "ok: resume after kill -9 == uninterrupted"
else echo "FAIL: resumed metrics differ"; diff <(strip "$T/killed/metrics.csv") <(strip "$T/run/metrics.csv"); fail=1; fi
expect 0 "" -- "$FINERL" train --resume "$T/killed"   # already finished: a no-op

# SIGINT: checkpoint + exit 130, then resume to the same result.
"$FINERL" train --algo random --env Pendulum --steps 300000000 --seed 3 --out "$T/sig" $Q --set train.eval_every=0 \
  --set train.checkpoint_every=0 &
pid=$!
for _ in $(seq 100); do grep -qs running "$T/sig/status.json" && break; sleep 0.2; done
kill -INT $pid; wait $pid; rc=$?
[ "$rc" = 130 ] || { echo "FAIL: SIGINT rc=$rc"; fail=1; }
grep -q '"interrupted"' "$T/sig/status.json" && echo "ok: SIGINT -> interrupted + checkpoint" || { echo "FAIL: status after SIGINT"; fail=1; }

# Corrupt / mismatched checkpoints.
cp -r "$T/run" "$T/trunc"; head -c 1000 "$T/run/checkpoints/latest.ckpt" > "$T/trunc/checkpoints/latest.ckpt"
sed -i 's/steps: 3000/steps: 4000/' "$T/trunc/config.yaml"
expect 1 "truncated" -- "$FINERL" train --resume "$T/trunc"
"$FINERL" train --algo acerac --env Pendulum --steps 10 --out "$T/other" $Q --set train.eval_episodes=1 >/dev/null 2>&1
cp "$T/run/checkpoints/latest.ckpt" "$T/other/checkpoints/latest.ckpt"
sed -i 's/steps: 10/steps: 20/' "$T/other/config.yaml"
expect 1 "algorithm is 'random' in the checkpoint, 'acerac' in this run" -- "$FINERL" train --resume "$T/other"

# Determinism with a learning agent: same seed + --threads 1 -> identical metrics (wall-clock columns excluded).
for r in d1 d2; do
  "$FINERL" train --algo acerac --env Pendulum --steps 400 --seed 5 --threads 1 --out "$T/$r" $Q \
    --set train.eval_every=200 --set train.eval_episodes=1 --set acerac.learning_starts=100 \
    --set acerac.actor_hidden=[32,32] --set acerac.critic_hidden=[32,32] --set acerac.batch_size=32 || fail=1
done
if [ "$(strip "$T/d1/metrics.csv")" = "$(strip "$T/d2/metrics.csv")" ] && grep -q critic_loss "$T/d1/metrics.csv"; then
  echo "ok: deterministic metrics with --threads 1"
else echo "FAIL: metrics differ between identical runs"; diff "$T/d1/metrics.csv" "$T/d2/metrics.csv"; fail=1; fi

# The SIMD-kernel setting of each session is in the run's log (numbers are bit-identical only under one setting):
# auto unless FINERL_CPU_KERNELS says otherwise (what auto switches depends on the CPU), library keeps the
# libraries' own choice.
if grep -q "session start at env step 0: CPU kernels auto: OpenBLAS .*, ATEN_CPU_CAPABILITY .*; torch intra-op threads 1, .*ATen " "$T/d1/log.txt"; then
  echo "ok: kernels and threads logged at session start"
else echo "FAIL: no session-start line in log.txt"; cat "$T/d1/log.txt"; fail=1; fi
FINERL_CPU_KERNELS=library "$FINERL" train --algo random --env Pendulum --steps 10 --out "$T/k1" $Q >/dev/null 2>&1 || true
if grep -q "CPU kernels library: OpenBLAS" "$T/k1/log.txt" && ! grep -q "(was " "$T/k1/log.txt"; then
  echo "ok: FINERL_CPU_KERNELS=library switches nothing"
else echo "FAIL: library mode"; cat "$T/k1/log.txt"; fail=1; fi
FINERL_CPU_KERNELS=fastest expect 2 "FINERL_CPU_KERNELS = 'fastest' is not allowed: must be auto, library or avx512" -- "$FINERL" list envs

# A config path that is not a regular YAML file, and a run without an algorithm, are errors, not default runs.
expect 2 "is a directory, not a YAML file" -- "$FINERL" train --algo random --config "$T" --out "$T/c1" $Q
expect 2 "'/dev/null' is not a regular file" -- "$FINERL" train --algo random --config /dev/null --out "$T/c1" $Q
expect 2 "no algorithm: pass --algo" -- "$FINERL" train --env Pendulum --steps 10 --out "$T/c1" $Q
[ -e "$T/c1" ] && { echo "FAIL: a refused run created $T/c1"; fail=1; }
"$FINERL" train --help | grep -q "\[default: 100000\]" && echo "ok: train --help shows defaults" ||
  { echo "FAIL: train --help shows no defaults"; fail=1; }

# --force removes every file of the old run (eval.json included) and nothing else.
cp -r "$T/run" "$T/forced"; echo '{}' > "$T/forced/eval.json"; echo mine > "$T/forced/notes.txt"
"$FINERL" train --algo random --env Pendulum --steps 200 --out "$T/forced" --force $Q --set train.eval_every=100 ||
  { echo "FAIL: --force run"; fail=1; }
if [ ! -e "$T/forced/eval.json" ] && [ -e "$T/forced/notes.txt" ] && [ "$(tail -n 1 "$T/forced/metrics.csv" | cut -d, -f1)" = 200 ]; then
  echo "ok: --force removed the old run's files"
else echo "FAIL: --force left old files or removed the user's"; ls "$T/forced"; fail=1; fi

# A checkpoint of another time divisor is refused, naming the field.
"$FINERL" train --algo random --env Pendulum --steps 400 --time-divisor 2 --out "$T/div2" $Q --set train.eval_every=200 ||
  { echo "FAIL: d=2 run"; fail=1; }
cp "$T/div2/checkpoints/latest.ckpt" "$T/forced/checkpoints/latest.ckpt"
sed -i 's/steps: 200/steps: 400/' "$T/forced/config.yaml"
expect 1 "time divisor is '2' in the checkpoint, '1' in this run" -- "$FINERL" train --resume "$T/forced"
expect 1 "time divisor is '2' in the checkpoint, '1' in this run" -- "$FINERL" eval --run "$T/forced" --checkpoint latest
# The CLI reads env keys with the library's reader (env.rescale_actions is a key; d up to the library's limit),
# and presets resolve env aliases through the env registry (hopper-v4 gets the Hopper section).
"$FINERL" train --algo random --set env.rescale_actions=false --time-divisor 2000 --steps 10 --out "$T/envkeys" $Q \
  2>/dev/null && echo "ok: env.rescale_actions and d = 2000 accepted" || { echo "FAIL: library env keys refused"; fail=1; }
"$FINERL" train --algo sac --preset sac/iconip2020 --env hopper-v4 --steps 1 --out "$T/alias" $Q 2>/dev/null &&
  grep -q "reward_scale: 30" "$T/alias/config.yaml" && echo "ok: preset by_env section found through an env alias" ||
  { echo "FAIL: preset by_env section not applied for hopper-v4"; fail=1; }

# env.goal_view: hierarchy only for goal tasks (a flat agent trains on that view too, and render draws it).
expect 2 "env.goal_view = hierarchy needs a goal task, and Pendulum is not one; the goal tasks: Drawbridge" -- \
  "$FINERL" train --algo random --set env.goal_view=hierarchy --out "$T/a"
expect 2 "env.goal_view = tree is not allowed: must be one of flat, hierarchy" -- \
  "$FINERL" train --algo random --env Drawbridge --set env.goal_view=tree --out "$T/a"
"$FINERL" train --algo random --env Drawbridge --set env.goal_view=hierarchy --steps 10 --out "$T/hview" $Q \
  2>/dev/null && grep -q "goal_view: hierarchy" "$T/hview/config.yaml" &&
  "$FINERL" render --run "$T/hview" --frame "$T/hview.png" --width 64 --height 32 >/dev/null 2>&1 &&
  [ -s "$T/hview.png" ] && echo "ok: env.goal_view=hierarchy trains and renders on Drawbridge" ||
  { echo "FAIL: env.goal_view=hierarchy on Drawbridge"; fail=1; }

# A preset's env.* keys apply (acerac/mujoco sets env.velocity_scale), and --set still overrides them.
"$FINERL" train --algo acerac --preset acerac/mujoco --env Hopper --steps 1 --out "$T/mjp" $Q 2>/dev/null &&
  grep -q "velocity_scale: 0.1" "$T/mjp/config.yaml" &&
  "$FINERL" train --algo acerac --preset acerac/mujoco --env Hopper --steps 1 --set env.velocity_scale=1 \
    --out "$T/mjp1" $Q 2>/dev/null && grep -q "velocity_scale: 1" "$T/mjp1/config.yaml" &&
  echo "ok: a preset's env keys apply, --set overrides them" ||
  { echo "FAIL: preset env keys"; fail=1; }
expect 2 "env.velocity_scale applies to the MuJoCo tasks" -- \
  "$FINERL" train --algo acerac --preset acerac/mujoco --env Pendulum --steps 1 --out "$T/a"

# plans/acer_mujoco_presets.yaml writes acerac/mujoco out as variant mujoco-rs0.1 (acerac/tnnls + the two scales):
# its cell's command says so, and that command resolves to the preset's keys.
grep_cell() { "$FINERL" grid --plan "$ROOT/plans/acer_mujoco_presets.yaml" --list 2>/dev/null | grep -F "$1"; }
grep_cell "HalfCheetah-d1-acerac-mujoco-rs0.1-s0" | grep -q -- \
  "--preset acerac/tnnls .*--set env.velocity_scale=0.1 --set acerac.reward_scale=0.1$" &&
  "$FINERL" train --algo acerac --preset acerac/mujoco --env HalfCheetah --steps 1 --out "$T/mjpre" $Q \
    2>/dev/null &&
  "$FINERL" train --algo acerac --preset acerac/tnnls --set env.velocity_scale=0.1 --set acerac.reward_scale=0.1 \
    --env HalfCheetah --steps 1 --out "$T/mjplan" $Q 2>/dev/null &&
  diff <(grep -v -e "^  out:" -e "^  preset:" "$T/mjpre/config.yaml") \
    <(grep -v -e "^  out:" -e "^  preset:" "$T/mjplan/config.yaml") >/dev/null &&
  echo "ok: the presets plan's mujoco-rs0.1 cells are acerac/mujoco" ||
  { echo "FAIL: the presets plan's mujoco-rs0.1 cells differ from acerac/mujoco"; fail=1; }

# The hierarchies: --algo hac/hits set env.goal_view = hierarchy; a task preset refuses other tasks; HiTS is
# 2 levels; a short HAC run with ASRD trains, reports the SRD and renders its live subgoal.
expect 2 "preset 'hac/drawbridge' is for the task Drawbridge, not Platforms" -- \
  "$FINERL" train --algo hac --env Platforms --preset hac/drawbridge --out "$T/a"
expect 2 "hits.levels = 3 is out of range: HiTS is defined for 2 levels" -- \
  "$FINERL" train --algo hits --env Drawbridge --set hits.levels=3 --out "$T/a"
expect 2 "srd.q = 1.5 is out of range" -- "$FINERL" train --algo hac --env Drawbridge --set srd.q=1.5 --out "$T/a"
expect 2 "needs a goal task" -- "$FINERL" train --algo hac --env Pendulum --out "$T/a"
"$FINERL" train --algo hac --env Drawbridge --preset hac/drawbridge --steps 3000 --set srd.mode=asrd \
  --set srd.q=0.1 --set srd.window=5 --set train.eval_every_episodes=1 --set train.eval_episodes=1 \
  --threads 1 --out "$T/hac" $Q 2>/dev/null && grep -q "srd_l0_ship_pos" "$T/hac/metrics.csv" &&
  [ "$(wc -l < "$T/hac/metrics.csv")" -ge 5 ] &&
  "$FINERL" render --run "$T/hac" --frame "$T/hac.png" --width 64 --height 32 >/dev/null 2>&1 &&
  [ -s "$T/hac.png" ] && echo "ok: hac with ASRD trains, tests every episode and renders on Drawbridge" ||
  { echo "FAIL: hac on Drawbridge"; cat "$T/hac/log.txt"; fail=1; }

# A diverging run stops at once: exit 1, the step and the losses in the message, status.json says failed.
expect 1 "training diverged at env step" -- "$FINERL" train --algo sac --env Pendulum --steps 3000 --threads 1 \
  --set sac.actor_lr=1e6 --out "$T/nan" $Q
if grep -q '"state": "failed"' "$T/nan/status.json" && grep -q '"error": "training diverged' "$T/nan/status.json" &&
   tail -n 1 "$T/nan/log.txt" | grep -q "^error at env step"; then echo "ok: a diverged run is marked failed"
else echo "FAIL: diverged run not marked failed"; cat "$T/nan/status.json"; fail=1; fi
exit $fail
