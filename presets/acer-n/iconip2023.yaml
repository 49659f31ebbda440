name: iconip2023
algo: acer-n
description: "ACER with constant n (the SusACER paper's ACER baseline; authors' defaults/fastacer: n 8, b 3, lr 3e-5/1e-4)"
set:
  acer-n.n: 8
  acer-n.std: 0.4
  acer-n.b: 3
  acer-n.beta: 0.1
  acer-n.gamma: 0.99
  acer-n.actor_lr: 3.0e-5
  acer-n.critic_lr: 1.0e-4
  acer-n.memory_size: 1000000
  acer-n.learning_starts: 10000
  acer-n.batch_size: 256
