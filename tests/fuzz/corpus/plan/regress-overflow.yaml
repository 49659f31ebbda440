algos: [sac]
envs: [P]
seeds: 1
budget: {steps: 9e15, eval_every: 1e3}
time_divisors: [2000]
