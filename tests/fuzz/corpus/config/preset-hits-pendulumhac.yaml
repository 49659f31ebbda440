name: pendulumhac
algo: hits
env: PendulumHAC
description: "HiTS on PendulumHAC as configured for the HiTS and ASRD papers (graph_rl settings; 300000 steps, test every 5 episodes x 20)"
set:
  train.steps: 300000
  train.eval_every_episodes: 5
  train.eval_episodes: 20
  hits.budget: 22
  hits.delta_t_max: 45.45
  hits.delta_t_weight: 3.64791
  hits.level0.auto_alpha: true
  hits.level0.alpha: 1.0
  hits.level0.target_entropy: -2.60162
  hits.level0.alpha_lr: 0.0064411
  hits.level0.gamma: 0.99
  hits.level0.tau: 0.0125861
  hits.level0.hindsight: future
  hits.level0.n_hindsight: 6
  hits.level0.batch_size: 256
  hits.level0.updates_per_step: 1.0
  hits.level0.learning_starts: 0
  hits.level0.lr: 0.0064411
  hits.level0.hidden: [32, 32]
  hits.level0.negative_critic: false
  hits.level1.auto_alpha: false
  hits.level1.alpha: 2.525264
  hits.level1.gamma: 0.99
  hits.level1.tau: 0.0125861
  hits.level1.hindsight: future
  hits.level1.n_hindsight: 3
  hits.level1.batch_size: 256
  hits.level1.updates_per_step: 1.0
  hits.level1.learning_starts: 0
  hits.level1.lr: 0.0064411
  hits.level1.hidden: [32, 32]
  hits.level1.negative_critic: true
