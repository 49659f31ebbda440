train: {steps: [1, 2]}
env: {rescale_actions: maybe, goal_view: hierachy}
srd: {mode: asrd, q: 1, window: 0.5, factor: per_dim}
