name: tnnls
algo: ppo
description: "PPO baseline of the TNNLS paper (Table IV; Table VIII step size and clip per env and d); horizon 2048*d"
# Table IV: GAE lambda 0.95, minibatch 64, horizon d*2048 (the agent multiplies), 10 epochs, value clipping 10,
# target KL 0.01. Table VIII's step sizes and clip params differ per env and d, so they are typed per d.
set:
  ppo.gamma: 0.99
  ppo.gae_lambda: 0.95
  ppo.minibatch: 64
  ppo.horizon: 2048
  ppo.epochs: 10
  ppo.vf_clip: 10
  ppo.target_kl: 0.01
  ppo.lr: 3.0e-4
  ppo.clip: 0.2
by_env:
  HalfCheetah:
    d3: { ppo.lr: 1.0e-4, ppo.clip: 0.3 }
    d10: { ppo.lr: 1.0e-5, ppo.clip: 0.1 }
  Ant:
    d3: { ppo.lr: 3.0e-5, ppo.clip: 0.2 }
    d10: { ppo.lr: 1.0e-5, ppo.clip: 0.1 }
  Hopper:
    d3: { ppo.lr: 3.0e-4, ppo.clip: 0.2 }
    d10: { ppo.lr: 1.0e-5, ppo.clip: 0.3 }
  Walker2d:
    d3: { ppo.lr: 3.0e-4, ppo.clip: 0.2 }
    d10: { ppo.lr: 1.0e-5, ppo.clip: 0.3 }
