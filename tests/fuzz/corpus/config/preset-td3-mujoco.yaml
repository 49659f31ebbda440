name: mujoco
algo: td3
description: "TD3 on MuJoCo tasks with CleanRL's td3_continuous_action defaults (lr 3e-4, start 25e3, 256-256)"
set:
  td3.lr: 3.0e-4
  td3.learning_starts: 25000
  td3.buffer_size: 1000000
  td3.batch_size: 256
  td3.policy_delay: 2
  td3.exploration_noise: 0.1
  td3.policy_noise: 0.2
  td3.noise_clip: 0.5
  td3.hidden: [256, 256]
