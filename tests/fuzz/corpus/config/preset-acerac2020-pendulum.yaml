name: pendulum
algo: acerac2020
description: "finerl's small, fast acerac2020 setting for Pendulum (not from a paper): 64-64 nets, lr 1e-4/1e-3, start 1e3"
set:
  acerac2020.n: 4
  acerac2020.alpha: 0.5
  acerac2020.std: 0.4
  acerac2020.b: 2
  acerac2020.beta: 0.1
  acerac2020.gamma: 0.99
  acerac2020.actor_lr: 1.0e-4
  acerac2020.critic_lr: 1.0e-3
  acerac2020.actor_hidden: [64, 64]
  acerac2020.critic_hidden: [64, 64]
  acerac2020.memory_size: 100000
  acerac2020.learning_starts: 1000
  acerac2020.batch_size: 256
