# The first two rows of the ASRD paper's Table 1: HAC on Drawbridge with the initial SRD scaled by
# m in {0.25, 0.5, 1, 2, 4}, fixed SRD vs ASRD (q = 0.1, N = 1000); the paper's finding is that the fixed SRD
# collapses above m = 0.5 while ASRD holds. 1 seed each (more as the budget allows), 5e5 env steps.
name: hrl_multipliers
description: HAC on Drawbridge, SRD multipliers 0.25-4, fixed vs ASRD q = 0.1
algos: [hac]
envs: [Drawbridge]
seeds: 1
budget:
  steps: 5e5
  eval_every: 1e5  # unused: the preset tests every 10 training episodes
preset: "{algo}/{env}"
set: {train.checkpoint_every: 100000}
variants:
  - {name: fixed-m0.25, set: {srd.mode: fixed, srd.multiplier: 0.25}}
  - {name: fixed-m0.5, set: {srd.mode: fixed, srd.multiplier: 0.5}}
  - {name: fixed-m1, set: {srd.mode: fixed, srd.multiplier: 1}}
  - {name: fixed-m2, set: {srd.mode: fixed, srd.multiplier: 2}}
  - {name: fixed-m4, set: {srd.mode: fixed, srd.multiplier: 4}}
  - {name: asrd-m0.25, set: {srd.mode: asrd, srd.q: 0.1, srd.multiplier: 0.25}}
  - {name: asrd-m0.5, set: {srd.mode: asrd, srd.q: 0.1, srd.multiplier: 0.5}}
  - {name: asrd-m1, set: {srd.mode: asrd, srd.q: 0.1, srd.multiplier: 1}}
  - {name: asrd-m2, set: {srd.mode: asrd, srd.q: 0.1, srd.multiplier: 2}}
  - {name: asrd-m4, set: {srd.mode: asrd, srd.q: 0.1, srd.multiplier: 4}}
