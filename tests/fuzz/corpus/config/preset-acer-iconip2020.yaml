name: iconip2020
algo: acer
description: "ACER baseline of the ICONIP 2020 ACERAC paper (sigma 0.3, lr 1e-5/1e-5, lambda 0.9, b 2, start 1e3)"
set:
  acer.lambda: 0.9
  acer.std: 0.3
  acer.b: 2
  acer.beta: 0.001
  acer.gamma: 0.99
  acer.actor_lr: 1.0e-5
  acer.critic_lr: 1.0e-5
  acer.memory_size: 1000000
  acer.learning_starts: 1000
  acer.batch_size: 256
