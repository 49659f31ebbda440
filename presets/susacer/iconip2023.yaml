name: iconip2023
algo: susacer
description: "SusACER as compared in the ICONIP 2023 paper: (E0, T_E) with the best AULC per env (Table 1), n = L_max = 8, b 3"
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
  susacer.e0: 4
  susacer.t_e: 100000
by_env:
  Ant:
    all: { susacer.e0: 4, susacer.t_e: 30000 }
  HalfCheetah:
    all: { susacer.e0: 4, susacer.t_e: 300000 }
  Hopper:
    all: { susacer.e0: 2, susacer.t_e: 300000 }
  Walker2d:
    all: { susacer.e0: 2, susacer.t_e: 100000 }
