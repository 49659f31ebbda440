algos: [sac]
envs: [Pendulum]
seeds: [0, 1.5]
budget: {steps: 0, eval_every: 1e3, foo: 1}
variants: [{set: {a: 1}}]
