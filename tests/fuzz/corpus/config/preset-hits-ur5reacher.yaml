name: ur5reacher
algo: hits
env: UR5Reacher
description: "HiTS on UR5Reacher as configured for the HiTS and ASRD papers (graph_rl settings; 500000 steps, test every 20 episodes x 20)"
set:
  train.steps: 500000
  train.eval_every_episodes: 20
  train.eval_episodes: 20
  hits.budget: 24
  hits.delta_t_max: 25
  hits.delta_t_weight: 4.34694
  hits.level0.auto_alpha: false
  hits.level0.alpha: 0.000531722
  hits.level0.gamma: 0.99
  hits.level0.tau: 0.0272633
  hits.level0.hindsight: future
  hits.level0.n_hindsight: 3
  hits.level0.batch_size: 1024
  hits.level0.updates_per_step: 0.07
  hits.level0.learning_starts: 0
  hits.level0.lr: 0.000496838
  hits.level0.hidden: [64, 64, 64]
  hits.level0.negative_critic: false
  hits.level1.auto_alpha: true
  hits.level1.alpha: 1.0
  hits.level1.target_entropy: -13.22382
  hits.level1.alpha_lr: 0.001
  hits.level1.gamma: 0.97
  hits.level1.tau: 0.0272633
  hits.level1.hindsight: episode
  hits.level1.n_hindsight: 3
  hits.level1.batch_size: 1024
  hits.level1.updates_per_step: 0.07
  hits.level1.learning_starts: 0
  hits.level1.lr: 0.000496838
  hits.level1.hidden: [64, 64, 64]
  hits.level1.negative_critic: true
