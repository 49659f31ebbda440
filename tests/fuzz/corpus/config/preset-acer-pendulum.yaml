name: pendulum
algo: acer
description: "finerl's small, fast acer setting for Pendulum (not from a paper): 64-64 nets, lr 1e-4/1e-3, start 1e3, memory 1e4 (fresh data: hard-truncated cumulative ratios vanish on stale data)"
set:
  acer.lambda: 0.9
  acer.std: 0.4
  acer.b: 2
  acer.beta: 0.1
  acer.gamma: 0.99
  acer.actor_lr: 1.0e-4
  acer.critic_lr: 1.0e-3
  acer.actor_hidden: [64, 64]
  acer.critic_hidden: [64, 64]
  acer.memory_size: 10000
  acer.learning_starts: 1000
  acer.batch_size: 256
