name: pendulum
algo: ppo
description: "PPO on Pendulum (RL Zoo-like without gSDE: gamma 0.9, lr 1e-3, observation normalisation, no value clipping)"
set:
  ppo.gamma: 0.9
  ppo.lr: 1.0e-3
  ppo.horizon: 2048
  ppo.minibatch: 64
  ppo.epochs: 10
  ppo.vf_clip: 0
  ppo.target_kl: 0
  ppo.normalize_obs: true
