name: mujoco
algo: acer
description: "acer on the MuJoCo tasks: the acer/tnnls settings with the observation's velocities x 0.1 (env.velocity_scale) and rewards x 0.1 in the losses (acer.reward_scale)"
# Made for MuJoCo (docs/results-acer.md, "Diagnosis" and "MuJoCo presets"): the two changes chosen for acerac on
# HalfCheetah and Hopper, applied unchanged. The papers tuned acer on PyBullet, whose observations are pre-scaled
# to about [-1, 1] and whose rewards are smaller; MuJoCo's raw velocities (+-10 and more) saturate the first tanh
# layer of the papers' normc-initialised networks. Everything else is the paper preset, scaled with d by the same
# rules (the reward scale is not scaled: the env divides rewards by d itself).
set:
  env.velocity_scale: 0.1
  acer.reward_scale: 0.1
  acer.lambda: 0.9
  acer.std: 0.3
  acer.b: 2
  acer.beta: 0.001
  acer.gamma: 0.99
  acer.actor_lr: 1.0e-5
  acer.critic_lr: 1.0e-5
  acer.memory_size: 1000000
  acer.learning_starts: 1000
  acer.batch_size: 256
  acer.update_every: 1
# Per-d step sizes differ per env in the paper's table; learning_starts are base values (x d by the agent).
by_env:
  Ant:
    d3: { acer.actor_lr: 1.0e-5, acer.critic_lr: 3.0e-5 }
    d10: { acer.actor_lr: 3.0e-6, acer.critic_lr: 1.0e-4 }
  HalfCheetah:
    d3: { acer.actor_lr: 3.0e-6, acer.critic_lr: 3.0e-5 }
    d10: { acer.actor_lr: 1.0e-5, acer.critic_lr: 1.0e-5 }
  Hopper:
    d3: { acer.actor_lr: 3.0e-5, acer.critic_lr: 3.0e-5, acer.b: 3, acer.beta: 0.1, acer.learning_starts: 10000 }
    d10: { acer.actor_lr: 3.0e-5, acer.critic_lr: 1.0e-5 }
  Walker2d:
    d3: { acer.actor_lr: 3.0e-5, acer.critic_lr: 3.0e-5, acer.b: 3, acer.beta: 0.1, acer.learning_starts: 10000 }
    d10: { acer.actor_lr: 1.0e-6, acer.critic_lr: 1.0e-5 }
