name: drawbridge
algo: hits
env: Drawbridge
description: "HiTS on Drawbridge as configured for the HiTS and ASRD papers (graph_rl settings; 800000 steps, test every 10 episodes x 10)"
set:
  train.steps: 800000
  train.eval_every_episodes: 10
  train.eval_episodes: 10
  hits.budget: 5
  hits.delta_t_max: 200
  hits.delta_t_weight: 2.25548
  hits.level0.auto_alpha: false
  hits.level0.alpha: 0.054133
  hits.level0.gamma: 0.99
  hits.level0.tau: 0.314382
  hits.level0.hindsight: future
  hits.level0.n_hindsight: 3
  hits.level0.batch_size: 256
  hits.level0.updates_per_step: 1.0
  hits.level0.learning_starts: 0
  hits.level0.lr: 7.22766e-05
  hits.level0.hidden: [32, 32]
  hits.level0.negative_critic: false
  hits.level1.auto_alpha: false
  hits.level1.alpha: 0.02071
  hits.level1.gamma: 0.97
  hits.level1.tau: 0.314382
  hits.level1.hindsight: future
  hits.level1.n_hindsight: 3
  hits.level1.batch_size: 256
  hits.level1.updates_per_step: 1.0
  hits.level1.learning_starts: 0
  hits.level1.lr: 7.22766e-05
  hits.level1.hidden: [32, 32]
  hits.level1.negative_critic: true
