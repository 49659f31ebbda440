# The ACER family's MuJoCo preset against the papers' preset and SAC on the four MuJoCo tasks (docs/results-acer.md,
# "MuJoCo presets"). ACERAC from acerac/tnnls with each candidate written out (so that the cells keep their
# meaning when the preset files change): "tnnls" the paper preset unchanged; "mujoco" velocities x 0.1
# (env.velocity_scale); "mujoco-rs0.1" velocities x 0.1 and reward scale 0.1, the pair the diagnosis chose on
# HalfCheetah and Hopper and what acerac/mujoco now is; "obsnorm" the running observation normaliser (run on
# HalfCheetah and Hopper only, copies of the diagnosis's cells). SAC with its defaults (SB3's). d = 1, 3 seeds x
# 1e5 steps, 5 deterministic episodes every 1e4 steps; Walker2d and Ant check the choice without change. Cells
# run before 2026-12-15 18:20 record `preset: acerac/mujoco` in config.yaml, which then meant acerac/tnnls +
# env.velocity_scale 0.1: their resolved keys are the same as now.
name: acer_mujoco_presets
description: ACERAC (velocities x 0.1 with and without reward scale 0.1 = acerac/mujoco, acerac/tnnls, normalize_obs) and SAC on the four MuJoCo tasks, d = 1, 3 seeds x 1e5 steps
algos: [acerac, sac]
envs: [Walker2d, Ant, HalfCheetah, Hopper]
seeds: 3
budget:
  steps: 1e5
  eval_every: 10000
  eval_episodes: 5
preset: {acerac: acerac/tnnls}
set: {train.checkpoint_every: 20000}
variant_algos: [acerac]
variants:
  - {name: mujoco, set: {env.velocity_scale: 0.1}}
  - {name: tnnls, set: {env.velocity_scale: 1.0}}
  - {name: obsnorm, set: {env.velocity_scale: 1.0, acerac.normalize_obs: true}}
  - {name: mujoco-rs0.1, set: {env.velocity_scale: 0.1, acerac.reward_scale: 0.1}}
