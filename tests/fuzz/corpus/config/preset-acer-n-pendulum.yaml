name: pendulum
algo: acer-n
description: "finerl's small, fast acer-n setting for Pendulum (not from a paper): 64-64 nets, lr 1e-4/1e-3, start 1e3"
set:
  acer-n.n: 4
  acer-n.std: 0.4
  acer-n.b: 3
  acer-n.beta: 0.1
  acer-n.gamma: 0.99
  acer-n.actor_lr: 1.0e-4
  acer-n.critic_lr: 1.0e-3
  acer-n.actor_hidden: [64, 64]
  acer-n.critic_hidden: [64, 64]
  acer-n.memory_size: 100000
  acer-n.learning_starts: 1000
  acer-n.batch_size: 256
