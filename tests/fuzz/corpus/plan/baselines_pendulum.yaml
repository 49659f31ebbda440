# SAC and TD3 validation on Pendulum: the `<algo>/pendulum` presets (SB3 zoo settings, 256-256 nets),
# 3 seeds x 20k steps, 10 deterministic episodes every 2000 steps. Criterion: mean final eval return >= -200
# (SB3 zoo: SAC -157, TD3 -152 at 20k). Results: docs/results-baselines.md.
name: baselines_pendulum
description: SAC and TD3 (SB3 zoo Pendulum settings, 256-256) on Pendulum-v1, 3 seeds x 20k steps
algos: [sac, td3]
envs: [Pendulum]
seeds: 3
budget:
  steps: 2e4
  eval_every: 2000
  eval_episodes: 10
preset: "{algo}/pendulum"
