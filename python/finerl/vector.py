"""n copies of a finerl task stepped in C++ with Gymnasium's vector API (gymnasium >= 1.0 shapes and
autoreset semantics)."""
from __future__ import annotations

import numpy as np

from . import _finerl
from .envs import Env
from .spaces import batched, box


class VecEnv:
    """``reset(seed=None, options=None) -> (obs, infos)``, ``step(actions) -> (obs, rewards, terminated,
    truncated, infos)`` with arrays of n rows.

    Autoreset ``next_step`` (Gymnasium's default): a copy that ended at step t is reset at step t + 1 (its
    action there is ignored; reward 0, terminated = truncated = False). ``same_step``: it is reset within step
    t; ``infos["final_obs"]`` (object array, None where the copy did not end) holds the ended episode's last
    observation and ``infos["_final_obs"]`` marks those rows. ``threads`` > 1 steps the copies on that many
    threads (the numbers do not depend on it)."""

    def __init__(self, name, num_envs, time_divisor=1, *, threads=1, autoreset_mode="next_step",
                 max_episode_steps=-1, rescale_actions=True, goal_view="flat", velocity_scale=1.0,
                 ctrl_cost_on_raw_action=False, reset_keeps_control=True):
        self._vec = _finerl.VecEnv(name, num_envs, time_divisor, max_episode_steps, rescale_actions, goal_view,
                                   velocity_scale=velocity_scale, ctrl_cost_on_raw_action=ctrl_cost_on_raw_action,
                                   reset_keeps_control=reset_keeps_control, threads=threads,
                                   autoreset_mode=autoreset_mode)
        probe = Env(name, time_divisor, max_episode_steps=max_episode_steps, rescale_actions=rescale_actions,
                    goal_view=goal_view, velocity_scale=velocity_scale,
                    ctrl_cost_on_raw_action=ctrl_cost_on_raw_action, reset_keeps_control=reset_keeps_control)
        self.num_envs = num_envs
        self.single_observation_space = probe.observation_space
        self.single_action_space = probe.action_space
        self.observation_space = batched(probe.observation_space, num_envs)
        self.action_space = batched(probe.action_space, num_envs)
        self.spec = probe.spec
        # Each copy's observation scaling (None or float64 (obs_dim,)), as Env.obs_scale: every copy has the same.
        self.obs_scale = probe.obs_scale
        self.metadata = dict(probe.metadata, autoreset_mode=autoreset_mode)
        self.autoreset_mode = autoreset_mode
        self._seeds = None  # numpy Generator of reset seeds once seeded
        self.closed = False

    @property
    def threads(self) -> int:
        return self._vec.threads

    def reset(self, *, seed=None, options=None):
        """Resets every copy. ``seed``: an int (copy i gets seed + i, as Gymnasium), a list of n ints, or None
        (seeds drawn from the stream of the last seed, or from entropy)."""
        if seed is None:
            if self._seeds is None:
                self._seeds = np.random.default_rng()
            seeds = [int(s) for s in self._seeds.integers(0, 2**63, size=self.num_envs)]
        elif isinstance(seed, (list, tuple, np.ndarray)):
            seeds = [int(s) for s in seed]
            if len(seeds) != self.num_envs:
                raise ValueError(f"reset: {len(seeds)} seeds for {self.num_envs} envs")
            self._seeds = np.random.default_rng(seeds)
        else:
            seeds = [int(seed) + i for i in range(self.num_envs)]
            self._seeds = np.random.default_rng(int(seed))
        if any(s < 0 or s >= 2**64 for s in seeds):
            raise ValueError("reset: seeds must be in [0, 2^64)")
        return self._vec.reset(seeds), {}

    def step(self, actions):
        obs, rewards, terminated, truncated, final_obs, mask = self._vec.step(actions)
        infos = {}
        if final_obs is not None and mask.any():
            infos["final_obs"] = final_obs
            infos["_final_obs"] = mask
        return obs, rewards, terminated, truncated, infos

    def close(self):
        self.closed = True

    def __repr__(self):
        return f"<finerl.VecEnv {self.spec.id} d={self.spec.time_divisor} n={self.num_envs}>"


def make_vec_env(name, num_envs, time_divisor=1, **options) -> VecEnv:
    """n copies of a registered task in one vector env (``threads``, ``autoreset_mode`` and make_env's
    options)."""
    return VecEnv(name, num_envs, time_divisor, **options)
