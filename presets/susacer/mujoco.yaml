name: mujoco
algo: susacer
description: "susacer on the MuJoCo tasks: the susacer/iconip2023 settings with the observation's velocities x 0.1 (env.velocity_scale) and rewards x 0.1 in the losses (susacer.reward_scale)"
# Made for MuJoCo (docs/results-acer.md, "Diagnosis" and "MuJoCo presets"): the two changes chosen for acerac on
# HalfCheetah and Hopper, applied unchanged. The papers tuned susacer on PyBullet, whose observations are pre-scaled
# to about [-1, 1] and whose rewards are smaller; MuJoCo's raw velocities (+-10 and more) saturate the first tanh
# layer of the papers' normc-initialised networks. Everything else is the paper preset, scaled with d by the same
# rules (the reward scale is not scaled: the env divides rewards by d itself).
# n = 4 and L_max = n (SusACER is built with L_max = susacer.n): the SusACER paper (ICONIP 2023), Table 4
# (trajectory length n 4, shared with ACER) and Sec. 6 ("we limit the maximum sustain length to the length of
# the trajectory"). sigma 0.4, actor lr 3e-5: Table 4; critic lr 1e-4: the authors' code (the thesis copy of
# Table 4 is unreadable there). b 3 and beta 0.1 are not in the paper: the authors' code defaults. Memory 1e6,
# minibatch 256, learning start 1e4: Table 3. Results made before this change used n = 8 (docs/presets.md).
set:
  env.velocity_scale: 0.1
  susacer.reward_scale: 0.1
  susacer.n: 4
  susacer.std: 0.4
  susacer.b: 3
  susacer.beta: 0.1
  susacer.gamma: 0.99
  susacer.actor_lr: 3.0e-5
  susacer.critic_lr: 1.0e-4
  susacer.memory_size: 1000000
  susacer.learning_starts: 10000
  susacer.batch_size: 256
  susacer.e0: 4
  susacer.t_e: 100000
by_env:
  Ant:
    all: { susacer.e0: 4, susacer.t_e: 30000 }
  HalfCheetah:
    all: { susacer.e0: 4, susacer.t_e: 300000 }
  Hopper:
    all: { susacer.e0: 2, susacer.t_e: 300000 }
  Walker2d:
    all: { susacer.e0: 2, susacer.t_e: 100000 }
