algos: [sac]
envs: [Pendulum]
seeds: 1
budget: {steps: 1e4, eval_every: 1e3}
overrides:
  - when: {algo: td3}
    set: {td3.x: 1}
  - when: {d: 3.0}
    set: {a: 1}
