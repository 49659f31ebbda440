name: platforms
algo: hits
env: Platforms
description: "HiTS on Platforms as configured for the HiTS and ASRD papers (graph_rl settings; 5e+06 steps, test every 40 episodes x 20)"
set:
  train.steps: 5000000
  train.eval_every_episodes: 40
  train.eval_episodes: 20
  hits.budget: 10
  hits.delta_t_max: 50
  hits.delta_t_weight: 0.0532338
  hits.level0.auto_alpha: false
  hits.level0.alpha: 0.0041891
  hits.level0.gamma: 0.99
  hits.level0.tau: 0.021421
  hits.level0.hindsight: future
  hits.level0.n_hindsight: 3
  hits.level0.batch_size: 512
  hits.level0.updates_per_step: 0.5
  hits.level0.learning_starts: 20000
  hits.level0.lr: 0.00019402
  hits.level0.hidden: [32, 32]
  hits.level0.negative_critic: false
  hits.level1.auto_alpha: false
  hits.level1.alpha: 1.117271
  hits.level1.gamma: 0.97
  hits.level1.tau: 0.021421
  hits.level1.hindsight: future
  hits.level1.n_hindsight: 3
  hits.level1.batch_size: 512
  hits.level1.updates_per_step: 0.5
  hits.level1.learning_starts: 20000
  hits.level1.lr: 0.00019402
  hits.level1.hidden: [32, 32]
  hits.level1.negative_critic: true
