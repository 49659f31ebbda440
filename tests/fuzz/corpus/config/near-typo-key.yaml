run: {algo: random, env: Pendulum}
train: {steps: 1e4, eval_every: 2000, stpes: 5}
