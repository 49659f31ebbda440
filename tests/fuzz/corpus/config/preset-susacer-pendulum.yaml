name: pendulum
algo: susacer
description: "finerl's small, fast susacer setting for Pendulum (not from a paper): 64-64 nets, lr 1e-4/1e-3, start 1e3"
set:
  susacer.n: 4
  susacer.e0: 2
  susacer.t_e: 10000
  susacer.std: 0.4
  susacer.b: 3
  susacer.beta: 0.1
  susacer.gamma: 0.99
  susacer.actor_lr: 1.0e-4
  susacer.critic_lr: 1.0e-3
  susacer.actor_hidden: [64, 64]
  susacer.critic_hidden: [64, 64]
  susacer.memory_size: 100000
  susacer.learning_starts: 1000
  susacer.batch_size: 256
