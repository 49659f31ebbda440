name: pendulum
algo: sac
description: "SAC on Pendulum: SB3 defaults with learning start 100 and the RL Zoo step size 1e-3 (zoo: about -150 aÿt 20k steps)"
set:
  sac.lr: 1.0e-3
  sac.learning_starts: 100
  sac.buffer_size: 1000000
  sac.batch_size: 256
  sac.hidden: [256, 256]
