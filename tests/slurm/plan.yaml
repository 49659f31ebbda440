# The plan of tests/slurm/slurm-test.sh: 4 cells of the random agent (no learning, so seconds each), long enough
# that a cell can be cancelled mid-run and resumed, with evaluations every 1e6 base steps to compare.
name: slurm-smoke
description: random agent on Pendulum, d in {1, 2}, 2 seeds, 1e7 base steps (a few seconds per cell)
algos: [random]
envs: [Pendulum]
time_divisors: [1, 2]
seeds: 2
budget:
  steps: 1e7          # base (d = 1); the d = 2 cells run 2e7 env steps
  eval_every: 1e6     # base; x d
  eval_episodes: 2
