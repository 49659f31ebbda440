# The ASRD paper's Table 1 on UR5Reacher (HAC and HiTS, 5e5 steps) and Platforms (HiTS; the reference budget is
# 5e6 steps, this plan runs a stated tenth of it, 5e5), fixed SRD vs ASRD q = 0.1, 1 seed each.
name: hrl_ur5_platforms
description: UR5Reacher HAC/HiTS and Platforms HiTS (1/10 budget), fixed vs ASRD q = 0.1, 1 seed
algos: [hac, hits]
envs: [UR5Reacher, Platforms]
seeds: 1
budget:
  steps: 5e5
  eval_every: 1e5  # unused: the presets test every K training episodes
preset: "{algo}/{env}"
set: {train.checkpoint_every: 100000}
variants:
  - {name: fixed, set: {srd.mode: fixed}}
  - {name: asrd-q0.1, set: {srd.mode: asrd, srd.q: 0.1}}
