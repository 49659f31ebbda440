# The TNNLS paper's fine-time-discretization claim (Lyskawa, Wawrzynski, "ACERAC: Efficient Reinforcement Learning
# in Fine Time Discretization", IEEE TNNLS 2024; thesis ch. 3: as control gets finer, ACERAC keeps learning while
# SAC, PPO, ACER and CDAU degrade, most at d = 10) at this machine's budget: 1e5 base steps = 1e5 * d env steps
# (the same physical time, 5000 s on HalfCheetah, and the same number of updates at every d), 3 seeds, 5
# deterministic episodes every 1e4 * d steps. The paper ran 3e6 base steps and 5 seeds (plans/tnnls.yaml).
# Variant "tnnls": every agent with its TNNLS preset; variant "mujoco" (ACER and ACERAC only): their MuJoCo presets'
# settings (docs/presets.md, docs/results-acer.md "MuJoCo presets"). 252 cells (7 agent-variants x 4 tasks x 3 d x
# 3 seeds); not all are run: docs/results-fine.md lists the cells run, in order, with their --cell lists. Cells
# with the resolved configuration of a cell of plans/acer_mujoco_diagnosis.yaml or
# plans/acer_family_mujoco_presets.yaml (ACERAC and ACER at d = 1 on HalfCheetah and Hopper, seeds 0 and 1) are
# copies of those runs, each with a notes.txt that says so.
name: tnnls_fine
description: TNNLS fine-discretization claim at 1e5 base steps (acerac, acer, sac, ppo, cdau x 4 tasks x d 1/3/10 x 3 seeds)
algos: [acerac, acer, sac, ppo, cdau]
envs: [Hopper, Walker2d, HalfCheetah, Ant]
time_divisors: [1, 3, 10]
seeds: 3
budget:
  steps: 1e5
  eval_every: 10000
  eval_episodes: 5
preset: "{algo}/tnnls"
set: {train.checkpoint_every: 20000}
overrides:
  # 1e6-step cells: a checkpoint (with the replay buffer) every 1e5 env steps, not 50 of them.
  - when: {d: 10}
    set: {train.checkpoint_every: 100000}
  # The mujoco variant: the <algo>/mujoco presets' two changes (velocities x 0.1 below, rewards x 0.1 here).
  - when: {variant: mujoco, algo: acerac}
    set: {acerac.reward_scale: 0.1}
  - when: {variant: mujoco, algo: acer}
    set: {acer.reward_scale: 0.1}
variants:
  - {name: tnnls, set: {}}
  - {name: mujoco, set: {env.velocity_scale: 0.1}}
variant_algos: [acerac, acer]
