name: iconip2020
algo: sac
description: "SAC baseline of the ICONIP 2020 ACERAC paper (Table 3: step size, learning start and reward scale per env)"
set:
  sac.gamma: 0.99
  sac.lr: 3.0e-4
  sac.batch_size: 256
  sac.buffer_size: 1000000
  sac.tau: 0.005
  sac.update_every: 1
  sac.gradient_steps: 1
  sac.hidden: [256, 256]
by_env:
  Ant: { all: { sac.learning_starts: 10000, sac.reward_scale: 1 } }
  HalfCheetah: { all: { sac.learning_starts: 10000, sac.reward_scale: 0.1 } }
  Hopper: { all: { sac.lr: 1.0e-4, sac.learning_starts: 1000, sac.reward_scale: 30 } }
  Walker2d: { all: { sac.learning_starts: 1000, sac.reward_scale: 30 } }
