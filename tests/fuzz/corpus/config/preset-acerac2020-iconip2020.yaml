name: iconip2020
algo: acerac2020
description: "ACERAC with a V critic as in the ICONIP 2020 paper, Table 1 (tau 4, alpha 0.5; sigma 0.3 on Hopper; Walker2d step sizes)"
set:
  acerac2020.n: 4
  acerac2020.alpha: 0.5
  acerac2020.std: 0.4
  acerac2020.b: 2
  acerac2020.beta: 0.001
  acerac2020.gamma: 0.99
  acerac2020.actor_lr: 3.0e-5
  acerac2020.critic_lr: 6.0e-5
  acerac2020.memory_size: 1000000
  acerac2020.learning_starts: 1000
  acerac2020.batch_size: 256
by_env:
  Hopper:
    all: { acerac2020.std: 0.3 }
  Walker2d:
    all: { acerac2020.actor_lr: 5.0e-5, acerac2020.critic_lr: 1.0e-4 }
