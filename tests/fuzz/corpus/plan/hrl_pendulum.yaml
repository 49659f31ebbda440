# The ASRD paper's Table 1 on PendulumHAC: HAC and HiTS, fixed SRD vs ASRD q = 0.1 / 0.25 (N = 1000),
# multiplier 1, 3 seeds, 3e5 env steps (the reference configs' budget), task presets (test every 5 training
# episodes, 20 test episodes).
name: hrl_pendulum
description: HAC and HiTS on PendulumHAC, fixed SRD vs ASRD q = 0.1 / 0.25, 3 seeds x 3e5 steps
algos: [hac, hits]
envs: [PendulumHAC]
seeds: 3
budget:
  steps: 3e5
  eval_every: 1e5  # unused: the presets test every K training episodes
preset: "{algo}/{env}"
set: {train.checkpoint_every: 100000}
variants:
  - {name: fixed, set: {srd.mode: fixed}}
  - {name: asrd-q0.1, set: {srd.mode: asrd, srd.q: 0.1}}
  - {name: asrd-q0.25, set: {srd.mode: asrd, srd.q: 0.25}}
