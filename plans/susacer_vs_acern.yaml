# SusACER against ACER with constant n (ICONIP 2023, thesis ch. 4: the paper's claim that SusACER's AULC is above
# ACER-n's on HalfCheetah and Walker2d) at d = 1, at this machine's budget: 3 seeds x 1e5 steps (the paper ran
# 3e6), 5 deterministic episodes every 1e4 steps. Both agents with n = 4 (the SusACER paper's Table 4), in two
# variants: the paper presets (susacer/iconip2023, acer-n/iconip2023; variant "paper") and the MuJoCo presets
# (<algo>/mujoco: the same with env.velocity_scale 0.1 and <algo>.reward_scale 0.1, docs/presets.md; variant
# "mujoco"). Its HalfCheetah
# cells of seeds 0 and 1 have the resolved configurations of plans/acer_family_mujoco_presets.yaml's: run them
# once and copy the folders (with a notes.txt saying so), as docs/results-acer.md does for the MuJoCo presets.
name: susacer_vs_acern
description: SusACER vs ACER-n (n = 4) on HalfCheetah and Walker2d, d = 1, paper and MuJoCo presets, 3 seeds x 1e5 steps
algos: [susacer, acer-n]
envs: [HalfCheetah, Walker2d]
seeds: 3
budget:
  steps: 1e5
  eval_every: 10000
  eval_episodes: 5
preset: {susacer: susacer/mujoco, acer-n: acer-n/mujoco}
set: {train.checkpoint_every: 20000}
variants:
  - {name: mujoco, set: {}}
  - {name: paper, set: {env.velocity_scale: 1.0}}
overrides:
  - when: {variant: paper, algo: susacer}
    set: {susacer.reward_scale: 1.0}
  - when: {variant: paper, algo: acer-n}
    set: {acer-n.reward_scale: 1.0}
