train:
  steps: 0
  eval_episodes: 1001
env: {time_divisor: 1e7}
