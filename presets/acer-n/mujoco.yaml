name: mujoco
algo: acer-n
description: "acer-n on the MuJoCo tasks: the acer-n/iconip2023 settings with the observation's velocities x 0.1 (env.velocity_scale) and rewards x 0.1 in the losses (acer-n.reward_scale)"
# Made for MuJoCo (docs/results-acer.md, "Diagnosis" and "MuJoCo presets"): the two changes chosen for acerac on
# HalfCheetah and Hopper, applied unchanged. The papers tuned acer-n on PyBullet, whose observations are pre-scaled
# to about [-1, 1] and whose rewards are smaller; MuJoCo's raw velocities (+-10 and more) saturate the first tanh
# layer of the papers' normc-initialised networks. Everything else is the paper preset, scaled with d by the same
# rules (the reward scale is not scaled: the env divides rewards by d itself).
# n = 4: the SusACER paper (ICONIP 2023), Table 4 (shared SusACER/ACER parameters; ACER's n was tuned over
# {2, 4, 8, 16, 32}, Sec. 6). sigma 0.4, actor lr 3e-5: Table 4; critic lr 1e-4: the authors' code (the thesis copy
# of Table 4 is unreadable there). b 3 and beta 0.1 are not in the paper: the authors' code defaults (their
# constant-n ACER, "FastACER"). Memory 1e6, minibatch 256, learning start 1e4: Table 3. Results made before this
# change used n = 8 (docs/presets.md).
set:
  env.velocity_scale: 0.1
  acer-n.reward_scale: 0.1
  acer-n.n: 4
  acer-n.std: 0.4
  acer-n.b: 3
  acer-n.beta: 0.1
  acer-n.gamma: 0.99
  acer-n.actor_lr: 3.0e-5
  acer-n.critic_lr: 1.0e-4
  acer-n.memory_size: 1000000
  acer-n.learning_starts: 10000
  acer-n.batch_size: 256
