# scale: 0.1
name: s
algos: [sac]
envs: [Pendulum]
seeds: 2
budget: {steps: 2e4, eval_every: 2000}
scale_keys: [sac.t]
set: {sac.t: 3e4}
