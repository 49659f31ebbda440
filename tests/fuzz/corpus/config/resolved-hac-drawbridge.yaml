env:
  goal_view: hierarchy
  max_episode_steps: -1
  rescale_actions: true
  time_divisor: 1
hac:
  bootstrap_testing: true
  budget: 5
  deterministic_testing: false
  horizon: [200]
  level0:
    adam_eps: 1e-08
    alpha: 0.001009
    alpha_lr: 0.001
    auto_alpha: false
    batch_size: 1024
    buffer_size: 2500000
    gamma: 0.99
    hidden: [32, 32]
    hindsight: future
    learning_starts: 0
    lr: 0.000214677
    n_hindsight: 4
    negative_critic: true
    random_action_prob: 0.05
    target_entropy: -1
    tau: 0.203068
    updates_per_step: 0.07
  level1:
    adam_eps: 1e-08
    alpha: 1.0
    alpha_lr: 0.001
    auto_alpha: true
    batch_size: 1024
    buffer_size: 10000
    gamma: 0.97
    hidden: [32, 32]
    hindsight: future
    learning_starts: 0
    lr: 0.000214677
    n_hindsight: 3
    negative_critic: true
    random_action_prob: 0.05
    target_entropy: -0.045677
    tau: 0.203068
    testing_fraction: 0.3
    updates_per_step: 0.07
  levels: 2
  penalty: [-5]
run:
  algo: hac
  env: Drawbridge
  out: /work/main/runs/hrl_drawbridge/Drawbridge-d1-hac-asrd-q0.1-s0
  preset: hac/drawbridge
  seed: 0
  threads: 1
srd:
  factor: per_key
  mode: asrd
  multiplier: 1
  push_truncated: true
  q: 0.1
  window: 1000
train:
  checkpoint_every: 100000
  eval_episodes: 10
  eval_every: 100000
  eval_every_episodes: 10
  evaluate: true
  hf_cutoff_hz: 2.5
  log_every_s: 30
  loss_warning: 1e+08
  progress: auto
  steps: 500000

