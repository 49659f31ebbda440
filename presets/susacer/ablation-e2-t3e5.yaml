name: ablation-e2-t3e5
algo: susacer
description: "SusACER ablation cell of the ICONIP 2023 paper, Table 1: E0 = 2, T_E = 3e5"
set:
  susacer.n: 8
  susacer.std: 0.4
  susacer.b: 3
  susacer.beta: 0.1
  susacer.gamma: 0.99
  susacer.actor_lr: 3.0e-5
  susacer.critic_lr: 1.0e-4
  susacer.memory_size: 1000000
  susacer.learning_starts: 10000
  susacer.batch_size: 256
  susacer.e0: 2
  susacer.t_e: 300000
