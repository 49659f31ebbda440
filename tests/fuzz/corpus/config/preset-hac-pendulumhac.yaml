name: pendulumhac
algo: hac
env: PendulumHAC
description: "HAC on PendulumHAC as configured for the HiTS and ASRD papers (graph_rl settings; 300000 steps, test every 5 episodes x 20)"
set:
  train.steps: 300000
  train.eval_every_episodes: 5
  train.eval_episodes: 20
  hac.budget: 27
  hac.horizon: [37.037037037037]
  hac.level0.auto_alpha: false
  hac.level0.alpha: 9.59335e-05
  hac.level0.gamma: 0.99
  hac.level0.tau: 0.016975
  hac.level0.hindsight: episode
  hac.level0.n_hindsight: 3
  hac.level0.batch_size: 256
  hac.level0.updates_per_step: 1.0
  hac.level0.learning_starts: 0
  hac.level0.lr: 0.0017074
  hac.level0.hidden: [32, 32]
  hac.level0.negative_critic: true
  hac.level1.auto_alpha: false
  hac.level1.alpha: 0.371509
  hac.level1.gamma: 0.99
  hac.level1.tau: 0.016975
  hac.level1.hindsight: future
  hac.level1.n_hindsight: 3
  hac.level1.batch_size: 256
  hac.level1.updates_per_step: 1.0
  hac.level1.learning_starts: 0
  hac.level1.lr: 0.0017074
  hac.level1.hidden: [32, 32]
  hac.level1.negative_critic: true
