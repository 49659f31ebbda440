name: tnnls
algo: acer
description: "ACER baseline of the TNNLS paper (Table VI step sizes per env and d; the rest as the authors' runs, lychanl/acerac); lambda -> 1-(1-lambda)/d"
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
  acer.update_every: 1
# Per-d step sizes differ per env in the paper's table; learning_starts are base values (x d by the agent).
by_env:
  Ant:
    d3: { acer.actor_lr: 1.0e-5, acer.critic_lr: 3.0e-5 }
    d10: { acer.actor_lr: 3.0e-6, acer.critic_lr: 1.0e-4 }
  HalfCheetah:
    d3: { acer.actor_lr: 3.0e-6, acer.critic_lr: 3.0e-5 }
    d10: { acer.actor_lr: 1.0e-5, acer.critic_lr: 1.0e-5 }
  Hopper:
    d3: { acer.actor_lr: 3.0e-5, acer.critic_lr: 3.0e-5, acer.b: 3, acer.beta: 0.1, acer.learning_starts: 10000 }
    d10: { acer.actor_lr: 3.0e-5, acer.critic_lr: 1.0e-5 }
  Walker2d:
    d3: { acer.actor_lr: 3.0e-5, acer.critic_lr: 3.0e-5, acer.b: 3, acer.beta: 0.1, acer.learning_starts: 10000 }
    d10: { acer.actor_lr: 1.0e-6, acer.critic_lr: 1.0e-5 }
