"""finerl's tasks behind the Gymnasium Env API (a gymnasium.Env subclass when gymnasium is importable)."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import _finerl
from .spaces import HAVE_GYMNASIUM, box

if HAVE_GYMNASIUM:  # pragma: no cover - depends on the machine
    import gymnasium as _gym

    _EnvBase = _gym.Env
else:
    _EnvBase = object


@dataclass
class EnvSpec:
    """What identifies a finerl task instance: Gymnasium's EnvSpec fields, plus the control period ``dt``
    (seconds: the base period divided by ``time_divisor``). ``kwargs`` are make_env's options."""

    id: str
    max_episode_steps: int | None
    time_divisor: int
    dt: float
    kwargs: dict = field(default_factory=dict)
    entry_point: str = "finerl:make_env"
    reward_threshold: float | None = None
    nondeterministic: bool = False  # a seed fully determines an episode
    order_enforce: bool = True      # a step before reset or after the end is an error
    disable_env_checker: bool = False

    def make(self, **kwargs) -> "Env":
        """A new instance of this task, with ``kwargs`` over the original options (as gymnasium's
        EnvSpec.make)."""
        return make_env(self.id, **{**self.kwargs, **kwargs})


class Env(_EnvBase):
    """One finerl task (``finerl.make_env``). Observations are float32 numpy arrays of shape (obs_dim,);
    actions are float arrays of shape (act_dim,), in [-1, 1] unless ``rescale_actions=False``."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, name, time_divisor=1, *, max_episode_steps=-1, rescale_actions=True,
                 goal_view="flat", velocity_scale=1.0, ctrl_cost_on_raw_action=False, reset_keeps_control=True,
                 render_mode=None, width=480, height=480):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode = {render_mode!r}: must be None or 'rgb_array'")
        self._env = _finerl.Env(name, time_divisor, max_episode_steps, rescale_actions, goal_view,
                                velocity_scale=velocity_scale, ctrl_cost_on_raw_action=ctrl_cost_on_raw_action,
                                reset_keeps_control=reset_keeps_control, render_width=width, render_height=height)
        self.render_mode = render_mode
        self.observation_space = box(self._env.observation_low, self._env.observation_high)
        self.action_space = box(self._env.action_low, self._env.action_high)
        dt = self._env.dt
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": max(1, round(1.0 / dt)), "dt": dt,
                         "time_divisor": self._env.time_divisor}
        limit = self._env.max_episode_steps
        self.spec = EnvSpec(self._env.id, limit if limit > 0 else None, self._env.time_divisor, dt,
                            {"time_divisor": time_divisor, "max_episode_steps": max_episode_steps,
                             "rescale_actions": rescale_actions, "goal_view": goal_view,
                             "velocity_scale": velocity_scale,
                             "ctrl_cost_on_raw_action": ctrl_cost_on_raw_action,
                             "reset_keeps_control": reset_keeps_control})
        self._np_random_fallback = None

    @property
    def dt(self) -> float:
        """Control period in seconds."""
        return self._env.dt

    @property
    def time_divisor(self) -> int:
        return self._env.time_divisor

    @property
    def obs_scale(self) -> np.ndarray | None:
        """The factor each observation entry was multiplied by (float64, shape (obs_dim,)), or None when the
        env does not scale its observation. Set by ``velocity_scale``: the unscaled observation is ``obs /
        obs_scale`` (to float32 rounding), which is what a policy exported by ``finerl export`` takes (docs/deploy.md)."""
        scale = self._env.obs_scale
        return scale if scale.size else None

    def reset(self, *, seed=None, options=None):
        """Starts an episode: ``(obs, info)``. A seed fully determines the initial state; later resets
        without a seed draw theirs from a stream started by the last seed."""
        if HAVE_GYMNASIUM:  # seeds self.np_random as gymnasium.Env.reset does
            super().reset(seed=seed)
        return self._env.reset(seed)

    def step(self, action):
        """``(obs, reward, terminated, truncated, info)``; info holds the task's named terms (reward
        parts, success ...)."""
        return self._env.step(action)

    def render(self):
        """An RGB frame (height, width, 3) uint8 when ``render_mode='rgb_array'``, else None."""
        if self.render_mode is None:
            return None
        return self._env.render()

    def close(self):
        pass

    def get_state(self) -> np.ndarray:
        """Exact mid-episode state (physics and counters), float64."""
        return self._env.get_state()

    def set_state(self, state):
        """Restores a state of ``get_state()`` bit for bit."""
        self._env.set_state(state)

    @property
    def unwrapped(self):
        return self

    if not HAVE_GYMNASIUM:
        @property
        def np_random(self):
            if self._np_random_fallback is None:
                self._np_random_fallback = np.random.default_rng()
            return self._np_random_fallback

    def __repr__(self):
        return f"<finerl.Env {self._env.id} d={self._env.time_divisor}>"


def make_env(name, time_divisor=1, **options) -> Env:
    """A registered task (``finerl.list_envs()``) at time divisor d. Options: ``max_episode_steps`` (-1: the
    task's limit x d, 0: none), ``rescale_actions`` (True: actions in [-1, 1]), ``goal_view`` ('flat' |
    'hierarchy', goal tasks), ``velocity_scale`` (MuJoCo tasks: the observation's velocities x k, default 1),
    ``ctrl_cost_on_raw_action`` (MuJoCo tasks: the control cost charges the unclipped action),
    ``reset_keeps_control`` (PendulumHAC and UR5Reacher: True, the default, the reference's reset, whose one
    physics step applies the previous episode's last control; False: zero control, so the seed alone fixes the
    first observation, as Gymnasium asks), ``render_mode`` (None | 'rgb_array'), ``width``, ``height``."""
    return Env(name, time_divisor, **options)


def rollout(name, actions, seed=0, time_divisor=1, **options) -> dict:
    """The same episode driven entirely from C++: reset(seed), then the rows of ``actions`` until the episode
    ends. Returns obs (steps + 1, obs_dim), rewards, terminated, truncated and the C++ loop's seconds."""
    return _finerl.rollout(name, np.asarray(actions), seed, time_divisor, **options)
