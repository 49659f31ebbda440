name: mujoco
algo: acerac
description: "acerac on the MuJoCo tasks: the acerac/tnnls settings with the observation's velocities x 0.1 (env.velocity_scale) and rewards x 0.1 in the losses (acerac.reward_scale)"
# Made for MuJoCo (docs/results-acer.md, "Diagnosis" and "MuJoCo presets"): the papers tuned acerac on PyBullet,
# whose observations are pre-scaled to about [-1, 1] and whose rewards are smaller; MuJoCo's raw velocities
# (+-10 and more) saturate the first tanh layer of the papers' normc-initialised networks, and its rewards make
# the advantage that weighs the policy gradient large against the bound penalty. Chosen on HalfCheetah and
# Hopper; everything else is the paper preset, scaled with d by the same rules (the reward scale is not scaled:
# the env divides rewards by d itself).
set:
  env.velocity_scale: 0.1
  acerac.reward_scale: 0.1
  acerac.n: 2
  acerac.alpha: 0.5
  acerac.std: 0.4
  acerac.b: 2
  acerac.beta: 0.1
  acerac.gamma: 0.99
  acerac.actor_lr: 1.0e-5
  acerac.critic_lr: 1.0e-4
  acerac.memory_size: 1000000
  acerac.learning_starts: 10000
  acerac.batch_size: 256
  acerac.update_every: 1
