env:
  max_episode_steps: -1
  rescale_actions: true
  time_divisor: 1
run:
  algo: sac
  env: Pendulum
  out: /work/main/runs/baselines_pendulum_dense/Pendulum-d1-sac-s0
  preset: sac/pendulum
  seed: 0
  threads: 1
sac:
  actor_hidden: [256, 256]
  actor_lr: 0.001
  adam_eps: 1e-08
  alpha: 1
  alpha_lr: 0.001
  auto_alpha: true
  batch_size: 256
  buffer_size: 1000000
  critic_hidden: [256, 256]
  critic_lr: 0.001
  gamma: 0.99
  gradient_steps: 1
  hidden: [256, 256]
  learning_starts: 100
  lr: 1.0e-3
  negative_critic: false
  random_action_prob: 0
  random_warmup: true
  reward_scale: 1
  target_entropy: -1
  target_update_interval: 1
  tau: 0.005
  update_every: 1
train:
  checkpoint_every: 2000
  eval_episodes: 10
  eval_every: 2000
  evaluate: true
  hf_cutoff_hz: 2.5
  log_every_s: 30
  loss_warning: 1e+08
  progress: auto
  steps: 20000

