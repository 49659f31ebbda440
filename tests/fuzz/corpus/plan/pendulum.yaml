# Pendulum learning evidence for the ACER family: every agent with its finerl Pendulum preset
# (`<algo>/pendulum`: 64-64 tanh nets, actor lr 1e-4, critic lr 1e-3, learning start 1e3; not from a paper),
# 3 seeds, 1e5 env steps, 5 deterministic episodes every 5000 steps. Results: docs/results-acer.md.
name: pendulum
description: acer, acer-n, acerac, acerac2020, susacer on Pendulum-v1, 3 seeds x 1e5 steps
algos: [acerac, susacer, acer-n, acerac2020, acer]
envs: [Pendulum]
seeds: 3
budget:
  steps: 1e5
  eval_every: 5000
  eval_episodes: 5
preset: "{algo}/pendulum"
