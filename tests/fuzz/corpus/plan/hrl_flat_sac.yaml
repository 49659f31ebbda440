# Flat SAC on the goal tasks (the HiTS paper's reference point): observation [desired goal, observation],
# reward -1 per step and 0 on success, 1 seed, 5e5 env steps, 10 test episodes every 5e4 steps.
name: hrl_flat_sac
description: flat SAC on Drawbridge and Platforms, 1 seed x 5e5 steps
algos: [sac]
envs: [Drawbridge, Platforms]
seeds: 1
budget: {steps: 5e5, eval_every: 5e4, eval_episodes: 10}
set: {train.checkpoint_every: 100000, sac.hidden: [64, 64]}
