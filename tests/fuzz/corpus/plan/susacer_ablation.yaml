# SusACER ablation (Lyskawa, Wawrzynski, ICONIP 2023; thesis ch. 4): expected action duration at the start
# E0 in {2, 4, 8} x annealing horizon T_E in {3e4, 1e5, 3e5} (E_t = E0 + (1 - E0) min(t / T_E, 1)), d = 1,
# 4 tasks x 5 seeds = 180 cells. The paper picks per task the (E0, T_E) with the highest AULC (its Table 1:
# Ant (4, 3e4), HalfCheetah (4, 3e5), Hopper (2, 3e5), Walker2d (2, 1e5)); `finerl report` ranks the variants.
# Other hyperparameters: the preset's (paper Tables 3 and 4: n = L_max = 4, sigma 0.4, step sizes, memory, ...;
# gamma 0.99 as in the TNNLS paper; b 3 and beta 0.1 from the authors' code, docs/presets.md).
name: susacer_ablation
description: SusACER E0 x T_E ablation (susacer.e0 in {2,4,8} x susacer.t_e in {3e4,1e5,3e5}), d = 1, 5 seeds
algos: [susacer]
envs: [Ant, HalfCheetah, Hopper, Walker2d]
time_divisors: [1]
seeds: 5
budget:
  steps: 3e6
  eval_every: 30000
  eval_episodes: 5
preset: susacer/iconip2023   # n 4, b 3, sigma 0.4, lr 3e-5/1e-4; the sweep's e0/t_e override its per-env values
sweep:
  susacer.e0: [2, 4, 8]
  susacer.t_e: [3e4, 1e5, 3e5]
scale_keys: [susacer.t_e]  # T_E is a horizon in env steps: --scale shrinks it with the budget
