# The ASRD paper's Table 1 on Drawbridge ("Subgoal Reachability in Goal Conditioned Hierarchical Reinforcement
# Learning"): HAC and HiTS with the fixed subgoal required distance and with ASRD (q = 0.1, 0.25; N = 1000),
# multiplier 1, 3 seeds, at the budgets of the reference configs (HAC 5e5, HiTS 8e5 env steps), each cell with
# its task preset (hac/drawbridge, hits/drawbridge: test every 10 training episodes, 10 test episodes).
# Report: finerl report --runs runs/hrl_drawbridge (docs/results-hrl.md).
name: hrl_drawbridge
description: HAC and HiTS on Drawbridge, fixed SRD vs ASRD q = 0.1 / 0.25, 3 seeds, paper budgets
algos: [hac, hits]
envs: [Drawbridge]
seeds: 3
budget:
  steps: {hac: 5e5, hits: 8e5}
  eval_every: 1e5  # unused: the presets test every K training episodes (train.eval_every_episodes)
preset: "{algo}/{env}"
set: {train.checkpoint_every: 100000}
variants:
  - {name: fixed, set: {srd.mode: fixed}}
  - {name: asrd-q0.1, set: {srd.mode: asrd, srd.q: 0.1, srd.window: 1000}}
  - {name: asrd-q0.25, set: {srd.mode: asrd, srd.q: 0.25, srd.window: 1000}}
