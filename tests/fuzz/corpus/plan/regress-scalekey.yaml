# scale: 0.5
algos: [sac]
envs: [Pendulum]
budget: {steps: 1e4, eval_every: 1e3}
seeds: 1
scale_keys: [a.b]
set: {a.b: 1e300}
