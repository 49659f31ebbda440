algos: [sac]
envs: [Pendulum]
budget: {steps: 1e4, eval_every: 1e3}
seeds: 1
time_divisors: [4294967297, 3e9]
