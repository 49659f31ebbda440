# Smoke plan: the random reference agent on Pendulum, two divisors x two seeds, a few thousand steps.
# Used by tests/grid (grid -> report end to end) and as a first try of `finerl grid`.
name: smoke
description: random agent on Pendulum, d in {1, 2}, 2 seeds, 2000 base steps (seconds on one core)
algos: [random]
envs: [Pendulum]
time_divisors: [1, 2]
seeds: 2
budget:
  steps: 2000        # base (d = 1); the d = 2 cells run 4000 env steps
  eval_every: 500    # base; x d
  eval_episodes: 2
