# The MuJoCo presets of ACER, ACER-n and SusACER (docs/results-acer.md, "MuJoCo presets"): each <algo>/mujoco
# preset (= its paper preset + env.velocity_scale 0.1 + <algo>.reward_scale 0.1, the pair the ACERAC diagnosis
# chose) against the paper preset itself (variant "paper": both scales back to 1), on HalfCheetah and Hopper,
# d = 1, 2 seeds x 1e5 steps, 5 deterministic episodes every 1e4 steps. Paper presets: acer/tnnls,
# acer-n/iconip2023, susacer/iconip2023 (n = 4).
name: acer_family_mujoco_presets
description: ACER, ACER-n, SusACER with their mujoco presets vs their paper presets, HalfCheetah and Hopper, d = 1, 2 seeds x 1e5 steps
algos: [acer, acer-n, susacer]
envs: [HalfCheetah, Hopper]
seeds: 2
budget:
  steps: 1e5
  eval_every: 10000
  eval_episodes: 5
preset: {acer: acer/mujoco, acer-n: acer-n/mujoco, susacer: susacer/mujoco}
set: {train.checkpoint_every: 20000}
variants:
  - {name: mujoco, set: {}}
  - {name: paper, set: {env.velocity_scale: 1.0}}
overrides:
  - when: {variant: paper, algo: acer}
    set: {acer.reward_scale: 1.0}
  - when: {variant: paper, algo: acer-n}
    set: {acer-n.reward_scale: 1.0}
  - when: {variant: paper, algo: susacer}
    set: {susacer.reward_scale: 1.0}
