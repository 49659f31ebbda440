# TNNLS grid (Lyskawa, Wawrzynski, "ACERAC: Efficient Reinforcement Learning in Fine Time Discretization", IEEE
# TNNLS 2024; thesis ch. 3): ACER, ACERAC, SAC, PPO, CDAU on four MuJoCo tasks at time divisors 1, 3, 10, 5 seeds
# each. Budget: 3e6 * d env steps, evaluation every 30000 * d steps with 5 deterministic episodes (TNNLS
# Sec. VI-A). Hyperparameters come from the per-algorithm TNNLS presets (TNNLS appendix tables, completed from
# the authors' runs in lychanl/acerac; docs/presets.md), which scale with d as docs/presets.md, "Time divisor d:
# which rule comes from where" lists (gamma^(1/d), n*d, alpha^(1/d), replay and learning start x d, 1 update / d
# steps).
# 5 algos x 4 envs x 3 divisors x 5 seeds = 300 cells; see docs/reproduce.md for budgets.
name: tnnls
description: TNNLS fine-time-discretization grid (acer, acerac, sac, ppo, cdau x 4 tasks x d 1/3/10 x 5 seeds)
algos: [acer, acerac, sac, ppo, cdau]
envs: [Ant, HalfCheetah, Hopper, Walker2d]
time_divisors: [1, 3, 10]
seeds: 5
budget:
  steps: 3e6
  eval_every: 30000
  eval_episodes: 5
# ACER and ACERAC: the TNNLS presets (per-env/d step sizes of Table VI for ACER). SAC, PPO, CDAU: the agents'
# defaults (TNNLS Table V values where the paper gives them; see docs/algorithms of the baselines).
preset:
  acer: acer/tnnls
  acerac: acerac/tnnls
