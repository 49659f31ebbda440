name: drawbridge
algo: hac
env: Drawbridge
description: "HAC on Drawbridge as configured for the HiTS and ASRD papers (graph_rl settings; 500000 steps, test every 10 episodes x 10)"
set:
  train.steps: 500000
  train.eval_every_episodes: 10
  train.eval_episodes: 10
  hac.budget: 5
  hac.horizon: [200]
  hac.level0.auto_alpha: false
  hac.level0.alpha: 0.001009
  hac.level0.gamma: 0.99
  hac.level0.tau: 0.203068
  hac.level0.hindsight: future
  hac.level0.n_hindsight: 4
  hac.level0.batch_size: 1024
  hac.level0.updates_per_step: 0.07
  hac.level0.learning_starts: 0
  hac.level0.lr: 0.000214677
  hac.level0.hidden: [32, 32]
  hac.level0.negative_critic: true
  hac.level1.auto_alpha: true
  hac.level1.alpha: 1.0
  hac.level1.target_entropy: -0.045677
  hac.level1.alpha_lr: 0.001
  hac.level1.gamma: 0.97
  hac.level1.tau: 0.203068
  hac.level1.hindsight: future
  hac.level1.n_hindsight: 3
  hac.level1.batch_size: 1024
  hac.level1.updates_per_step: 0.07
  hac.level1.learning_starts: 0
  hac.level1.lr: 0.000214677
  hac.level1.hidden: [32, 32]
  hac.level1.negative_critic: true
