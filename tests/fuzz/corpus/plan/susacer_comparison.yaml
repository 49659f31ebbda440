# SusACER comparison (ICONIP 2023, thesis ch. 4): SusACER with the per-task (E0, T_E) the ablation selected
# (paper Table 1) against ACER with constant n (the paper's baseline, `acer-n`), SAC and PPO; d = 1, 5 seeds.
name: susacer_comparison
description: SusACER (selected E0, T_E per task) vs acer-n, sac, ppo at d = 1, 5 seeds
algos: [susacer, acer-n, sac, ppo]
envs: [Ant, HalfCheetah, Hopper, Walker2d]
time_divisors: [1]
seeds: 5
budget:
  steps: 3e6
  eval_every: 30000
  eval_episodes: 5
preset:
  susacer: susacer/iconip2023   # also holds these per-env (E0, T_E); the overrides below make them explicit
  acer-n: acer-n/iconip2023
overrides:
  - when: {algo: susacer, env: Ant}
    set: {susacer.e0: 4, susacer.t_e: 3e4}
  - when: {algo: susacer, env: HalfCheetah}
    set: {susacer.e0: 4, susacer.t_e: 3e5}
  - when: {algo: susacer, env: Hopper}
    set: {susacer.e0: 2, susacer.t_e: 3e5}
  - when: {algo: susacer, env: Walker2d}
    set: {susacer.e0: 2, susacer.t_e: 1e5}
scale_keys: [susacer.t_e]
