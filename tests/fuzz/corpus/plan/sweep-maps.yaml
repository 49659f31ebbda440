algos: [a, b]
envs: [E]
seeds: 3
time_divisors: [1, 3]
budget: {steps: {a: 1e4, b: 2e4}, eval_every: 1e3, learning_starts: {a: 100}}
preset: {a: "{algo}/{env}"}
sweep: {a.x: [1, 2], a.y: [3, 4]}
variant_algos: [a]
