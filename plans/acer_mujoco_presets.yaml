# The ACER family's MuJoCo preset against the papers' preset and SAC on the four MuJoCo tasks (docs/results-acer.md,
# "MuJoCo presets"): ACERAC with acerac/mujoco (= acerac/tnnls + env.velocity_scale 0.1) and, as variant "tnnls",
# the same preset with env.velocity_scale back to 1 (which is acerac/tnnls exactly); SAC with its defaults
# (SB3's); variant "obsnorm": acerac/tnnls with the running observation normaliser instead. d = 1, 3 seeds x
# 1e5 steps, 5 deterministic episodes every 1e4 steps. The presets were chosen on HalfCheetah and Hopper (plans/acer_mujoco_diagnosis.yaml); Walker2d and Ant check them without change.
name: acer_mujoco_presets
description: ACERAC (acerac/mujoco vs acerac/tnnls vs normalize_obs) and SAC on the four MuJoCo tasks, d = 1, 3 seeds x 1e5 steps
algos: [acerac, sac]
envs: [Walker2d, Ant, HalfCheetah, Hopper]
seeds: 3
budget:
  steps: 1e5
  eval_every: 10000
  eval_episodes: 5
preset: {acerac: acerac/mujoco}
set: {train.checkpoint_every: 20000}
variant_algos: [acerac]
variants:
  - {name: mujoco, set: {}}
  - {name: tnnls, set: {env.velocity_scale: 1.0}}
  - {name: obsnorm, set: {env.velocity_scale: 1.0, acerac.normalize_obs: true}}
  # The diagnosis's best pair: the preset's velocity scale with reward scale 0.1.
  - {name: mujoco-rs0.1, set: {acerac.reward_scale: 0.1}}
