name: pendulum
algo: acerac
description: "finerl's small, fast acerac setting for Pendulum (not from a paper): 64-64 nets, lr 1e-4/1e-3, start 1e3"
set:
  acerac.n: 2
  acerac.alpha: 0.5
  acerac.std: 0.4
  acerac.b: 2
  acerac.beta: 0.1
  acerac.gamma: 0.99
  acerac.actor_lr: 1.0e-4
  acerac.critic_lr: 1.0e-3
  acerac.actor_hidden: [64, 64]
  acerac.critic_hidden: [64, 64]
  acerac.memory_size: 100000
  acerac.learning_starts: 1000
  acerac.batch_size: 256
