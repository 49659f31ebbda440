name: iconip2023
algo: sac
description: "SAC baseline of the SusACER paper (Tables 3, 5, 7: start 1e4, tau 0.005, reward scale per env)"
set:
  sac.gamma: 0.99
  sac.lr: 3.0e-4
  sac.batch_size: 256
  sac.buffer_size: 1000000
  sac.tau: 0.005
  sac.update_every: 1
  sac.gradient_steps: 1
  sac.learning_starts: 10000
  sac.hidden: [256, 256]
by_env:
  HalfCheetah: { all: { sac.reward_scale: 0.1 } }
  Ant: { all: { sac.reward_scale: 1 } }
  Hopper: { all: { sac.reward_scale: 0.03 } }
  Walker2d: { all: { sac.reward_scale: 30 } }
