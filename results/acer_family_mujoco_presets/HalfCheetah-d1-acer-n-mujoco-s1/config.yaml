acer-n:
  activation: tanh
  actor_hidden: [256, 256]
  actor_lr: 3.0e-5
  adam_eps: 1e-07
  b: 3
  batch_size: 256
  beta: 0.1
  critic_hidden: [256, 256]
  critic_lr: 1.0e-4
  gamma: 0.99
  init: normc
  learning_starts: 10000
  memory_size: 1000000
  n: 4
  normalize_obs: false
  obs_clip: 10
  reward_scale: 0.1
  std: 0.4
  update_every: 1
env:
  ctrl_cost_on_raw_action: false
  goal_view: flat
  max_episode_steps: -1
  rescale_actions: true
  reset_keeps_control: true
  time_divisor: 1
  velocity_scale: 0.1
run:
  algo: acer-n
  env: HalfCheetah
  out: runs/acer_family_mujoco_presets/HalfCheetah-d1-acer-n-mujoco-s1
  preset: acer-n/mujoco
  seed: 1
  threads: 1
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

