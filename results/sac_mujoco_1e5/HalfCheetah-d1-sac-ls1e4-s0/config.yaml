env:
  ctrl_cost_on_raw_action: false
  goal_view: flat
  max_episode_steps: -1
  rescale_actions: true
  reset_keeps_control: true
  time_divisor: 1
  velocity_scale: 1
run:
  algo: sac
  env: HalfCheetah
  out: runs/sac_mujoco_1e5/HalfCheetah-d1-sac-ls1e4-s0
  preset: ""
  seed: 0
  threads: 1
sac:
  actor_hidden: [256, 256]
  actor_lr: 0.0003
  adam_eps: 1e-08
  alpha: 1
  alpha_lr: 0.0003
  auto_alpha: true
  batch_size: 256
  buffer_size: 1000000
  critic_hidden: [256, 256]
  critic_lr: 0.0003
  gamma: 0.99
  gradient_steps: 1
  hidden: [256, 256]
  learning_starts: 10000
  lr: 0.0003
  negative_critic: false
  random_action_prob: 0
  random_warmup: true
  reward_scale: 1
  target_entropy: -6
  target_update_interval: 1
  tau: 0.005
  update_every: 1
train:
  checkpoint_every: 20000
  eval_episodes: 5
  eval_every: 10000
  eval_every_episodes: 0
  evaluate: true
  hf_cutoff_hz: 2.5
  log_every_s: 30
  loss_warning: 1e+08
  progress: auto
  steps: 100000

