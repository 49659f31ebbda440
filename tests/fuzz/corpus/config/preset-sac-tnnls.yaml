name: tnnls
algo: sac
description: "SAC baseline of the TNNLS paper (Table III + Table VII reward scaling per env and d; step size RLlib default 3e-4)"
# Table III: replay d*1e6, minibatch 256, tau 0.005, one gradient step every d env steps, learning start d*1e4.
# The agent multiplies buffer_size, learning_starts and update_every by d and takes gamma^(1/d) itself.
# Table VII gives the reward scaling per env AND d (it is not a d-rule), so it is typed per d here. finerl envs
# already divide the per-step reward by d; the TNNLS SAC runs used RLlib with the authors' own wrapper, whose
# reward transform at d > 1 is not in any public repo we found (lychanl/acerac holds those runs' results, not the
# wrapper; docs/baselines.md, "Presets"), so these scales may not be on the same footing as finerl's r/d rewards
# at d = 3 and 10.
set:
  sac.gamma: 0.99
  sac.lr: 3.0e-4
  sac.batch_size: 256
  sac.buffer_size: 1000000
  sac.tau: 0.005
  sac.update_every: 1
  sac.gradient_steps: 1
  sac.learning_starts: 10000
  sac.hidden: [256, 256]
by_env:
  HalfCheetah: { d1: { sac.reward_scale: 0.1 }, d3: { sac.reward_scale: 10 }, d10: { sac.reward_scale: 300 } }
  Ant: { d1: { sac.reward_scale: 1 }, d3: { sac.reward_scale: 100 }, d10: { sac.reward_scale: 3000 } }
  Hopper: { d1: { sac.reward_scale: 0.03 }, d3: { sac.reward_scale: 10 }, d10: { sac.reward_scale: 3 } }
  Walker2d: { d1: { sac.reward_scale: 30 }, d3: { sac.reward_scale: 3 }, d10: { sac.reward_scale: 3 } }
