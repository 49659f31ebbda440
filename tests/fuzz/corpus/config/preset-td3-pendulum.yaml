name: pendulum
algo: td3
description: "TD3 on Pendulum (RL Zoo-like: lr 1e-3, gamma 0.98, buffer 2e5, exploration noise 0.1; start 1000)"
set:
  td3.lr: 1.0e-3
  td3.gamma: 0.98
  td3.buffer_size: 200000
  td3.learning_starts: 1000
  td3.exploration_noise: 0.1
  td3.hidden: [256, 256]
