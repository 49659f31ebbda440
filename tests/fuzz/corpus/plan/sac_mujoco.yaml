# SAC validation on MuJoCo: SB3 defaults (finerl's SAC defaults, no preset: lr 3e-4, batch 256,
# buffer 1e6, tau 0.005, gamma 0.99, learning start 1e4, 256-256 ReLU, auto entropy with target -dim(A)),
# HalfCheetah and Hopper at d = 1, 3 seeds, 300k env steps, 5 deterministic episodes every 10k steps.
# Published references at these step counts: docs/results-baselines.md (CleanRL / SB3 learning curves).
name: sac_mujoco
description: SAC (SB3 defaults) on HalfCheetah and Hopper, d = 1, 3 seeds x 300k steps
algos: [sac]
envs: [HalfCheetah, Hopper]
time_divisors: [1]
seeds: 3
budget:
  steps: 3e5
  eval_every: 10000
  eval_episodes: 5
set: {train.checkpoint_every: 20000}
