# ACER-family learning evidence on MuJoCo: ACERAC (TNNLS), ACER (TNNLS) and SusACER (ICONIP 2023) on
# HalfCheetah and Hopper at d = 1 and 3, 3 seeds, 1e5 base steps (1e5 * d env steps, the same number of updates at
# every d), 5 deterministic episodes every 1e4 * d steps. The papers ran 3e6 base steps; this is the budget a
# 2-core machine affords (docs/results-acer.md). SusACER is only required at d = 1 (its paper has no d > 1 runs);
# its d = 3 cells exist in the plan but are run last.
name: acer_family_mujoco
description: ACERAC, ACER, SusACER on HalfCheetah and Hopper, d = 1 and 3, 3 seeds x 1e5 base steps
algos: [acerac, acer, susacer]
envs: [HalfCheetah, Hopper]
time_divisors: [1, 3]
seeds: 3
budget:
  steps: 1e5
  eval_every: 10000
  eval_episodes: 5
preset: {acerac: acerac/tnnls, acer: acer/tnnls, susacer: susacer/iconip2023}
set: {train.checkpoint_every: 20000}
