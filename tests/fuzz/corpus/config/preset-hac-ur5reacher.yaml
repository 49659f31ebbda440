name: ur5reacher
algo: hac
env: UR5Reacher
description: "HAC on UR5Reacher as configured for the HiTS and ASRD papers (graph_rl settings; 500000 steps, test every 20 episodes x 20)"
set:
  train.steps: 500000
  train.eval_every_episodes: 20
  train.eval_episodes: 20
  hac.budget: 24
  hac.horizon: [25]
  hac.level0.auto_alpha: false
  hac.level0.alpha: 0.0282177
  hac.level0.gamma: 0.99
  hac.level0.tau: 0.0119879
  hac.level0.hindsight: episode
  hac.level0.n_hindsight: 3
  hac.level0.batch_size: 1024
  hac.level0.updates_per_step: 0.07
  hac.level0.learning_starts: 0
  hac.level0.lr: 0.0043319
  hac.level0.hidden: [64, 64, 64]
  hac.level0.negative_critic: true
  hac.level1.auto_alpha: false
  hac.level1.alpha: 0.488
  hac.level1.gamma: 0.97
  hac.level1.tau: 0.0119879
  hac.level1.hindsight: episode
  hac.level1.n_hindsight: 3
  hac.level1.batch_size: 1024
  hac.level1.updates_per_step: 0.07
  hac.level1.learning_starts: 0
  hac.level1.lr: 0.0043319
  hac.level1.hidden: [64, 64, 64]
  hac.level1.negative_critic: true
