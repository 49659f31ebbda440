name: tnnls
algo: acerac
description: "ACERAC (noise-value critic) as run in the TNNLS paper, all envs (the authors' runs, lychanl/acerac); n, alpha, gamma, memory, starts scale with d"
set:
  acerac.n: 2
  acerac.alpha: 0.5
  acerac.std: 0.4
  acerac.b: 2
  acerac.beta: 0.1
  acerac.gamma: 0.99
  acerac.actor_lr: 1.0e-5
  acerac.critic_lr: 1.0e-4
  acerac.memory_size: 1000000
  acerac.learning_starts: 10000
  acerac.batch_size: 256
  acerac.update_every: 1
