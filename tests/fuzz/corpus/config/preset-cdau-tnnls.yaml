name: tnnls
algo: cdau
description: "CDAU baseline of the TNNLS paper (Table V: step size 0.01 HalfCheetah/Ant, 0.003 Hopper/Walker2d, OU theta 7.5, sigma 1.5)"
# Table V also lists "dt 0.3", whose meaning is not recoverable from the paper (docs/baselines.md, "Presets");
# finerl's CDAU runs in physical time with dt = the env's control period. Set cdau.dt: 0.3 to use 0.3/d as the
# algorithm's time step instead.
# Memory d*1e6 (the agent multiplies), minibatch 256, one gradient step per env step (step sizes scale with dt).
set:
  cdau.gamma: 0.99
  cdau.theta: 7.5
  cdau.sigma: 1.5
  cdau.buffer_size: 1000000
  cdau.batch_size: 256
  cdau.gradient_steps: 1
  cdau.update_every: 1
  cdau.learning_starts: 10000
  cdau.hidden: [256, 256]
  cdau.layer_norm: true
by_env:
  HalfCheetah: { all: { cdau.lr: 0.01 } }
  Ant: { all: { cdau.lr: 0.01 } }
  Hopper: { all: { cdau.lr: 0.003 } }
  Walker2d: { all: { cdau.lr: 0.003 } }
