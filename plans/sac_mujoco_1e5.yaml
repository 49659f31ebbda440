# SAC on the four MuJoCo tasks at the ACER-family preset comparison's budget (docs/results-acer.md, "MuJoCo
# presets"): d = 1, 3 seeds x 1e5 steps, 5 deterministic episodes every 1e4 steps, with the learning start of
# the SB3 zoo's MuJoCo settings (1e4 env steps of uniform random actions; SB3's own default, finerl's sac
# default, is 100). plans/acer_mujoco_presets.yaml runs SAC with the default; on Hopper that start costs SAC
# most of its return at 1e5 steps (docs/results-acer.md), so the comparison shows both.
name: sac_mujoco_1e5
description: SAC (SB3 defaults, learning start 1e4) on the four MuJoCo tasks, d = 1, 3 seeds x 1e5 steps
algos: [sac]
envs: [Walker2d, Ant, HalfCheetah, Hopper]
seeds: 3
budget:
  steps: 1e5
  eval_every: 10000
  eval_episodes: 5
set: {train.checkpoint_every: 20000}
variants:
  - {name: ls1e4, set: {sac.learning_starts: 10000}}
