name: platforms
algo: hac
env: Platforms
description: "HAC on Platforms as configured for the HiTS and ASRD papers (graph_rl settings; 5e+06 steps, test every 40 episodes x 10)"
set:
  train.steps: 5000000
  train.eval_every_episodes: 40
  train.eval_episodes: 10
  hac.budget: 10
  hac.horizon: [50]
  hac.level0.auto_alpha: false
  hac.level0.alpha: 0.0046024
  hac.level0.gamma: 0.99
  hac.level0.tau: 0.0124408
  hac.level0.hindsight: future
  hac.level0.n_hindsight: 3
  hac.level0.batch_size: 1024
  hac.level0.updates_per_step: 0.5
  hac.level0.learning_starts: 20000
  hac.level0.lr: 0.000143597
  hac.level0.hidden: [32, 32]
  hac.level0.negative_critic: true
  hac.level1.auto_alpha: false
  hac.level1.alpha: 1.689611
  hac.level1.gamma: 0.97
  hac.level1.tau: 0.0124408
  hac.level1.hindsight: future
  hac.level1.n_hindsight: 3
  hac.level1.batch_size: 1024
  hac.level1.updates_per_step: 0.5
  hac.level1.learning_starts: 20000
  hac.level1.lr: 0.000143597
  hac.level1.hidden: [32, 32]
  hac.level1.negative_critic: true
