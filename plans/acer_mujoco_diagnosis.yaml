# Why the ACER family trails SAC on MuJoCo at 1e5 steps (docs/results-acer.md, "Diagnosis"): ACERAC with the
# TNNLS preset, one change at a time (and, last, two pairs of the changes that helped), on HalfCheetah and
# Hopper at d = 1, 2 seeds x 1e5 steps, 5 deterministic
# episodes every 1e4 steps. Variant "base" is the TNNLS preset unchanged (it also logs the diagnostics the
# agents record: rho, |d|, tanh saturation, out-of-box shares).
name: acer_mujoco_diagnosis
description: ACERAC (TNNLS preset) on HalfCheetah and Hopper, one change at a time, 2 seeds x 1e5 steps
algos: [acerac]
envs: [HalfCheetah, Hopper]
seeds: 2
budget:
  steps: 1e5
  eval_every: 10000
  eval_episodes: 5
preset: acerac/tnnls
set: {train.checkpoint_every: 20000}
variants:
  - {name: base, set: {}}
  - {name: obsnorm, set: {acerac.normalize_obs: true}}
  - {name: vel0.1, set: {env.velocity_scale: 0.1}}
  - {name: rawctrl, set: {env.ctrl_cost_on_raw_action: true}}
  - {name: rs0.1, set: {acerac.reward_scale: 0.1}}
  - {name: alr1e-4, set: {acerac.actor_lr: 1.0e-4}}
  - {name: alr3e-5, set: {acerac.actor_lr: 3.0e-5}}
  - {name: std0.3, set: {acerac.std: 0.3}}
  - {name: mem1e5, set: {acerac.memory_size: 100000}}
  # The replay ratio: twice the replayed windows per env step (batch 512), and half the updates (one every 2 steps).
  - {name: batch512, set: {acerac.batch_size: 512}}
  - {name: upd2, set: {acerac.update_every: 2}}
  # The two changes that each helped, together: an observation fix with reward scale 0.1.
  - {name: vel0.1-rs0.1, set: {env.velocity_scale: 0.1, acerac.reward_scale: 0.1}}
  - {name: obsnorm-rs0.1, set: {acerac.normalize_obs: true, acerac.reward_scale: 0.1}}
  # Reward scale 0.1 shrinks |d| 10x and so makes the bound penalty 10x heavier against the policy gradient:
  # beta x 10 with the rewards unchanged separates that from the critic's target scale.
  - {name: beta1, set: {acerac.beta: 1.0}}
  # A memory smaller than the run (mem1e5 never fills in 1e5 steps, so it is the base cells): replayed data at
  # most 3e4 steps old.
  - {name: mem3e4, set: {acerac.memory_size: 30000}}
