"""finerl: reinforcement learning for continuous control in fine time discretization (C++ core).

Tasks with the Gymnasium API (``make_env``, ``make_vec_env``), finerl's agents (``Agent``), and finerl's
error types as Python exceptions (ConfigError and UsageError are ValueErrors, the others RuntimeErrors).
See docs/python.md.
"""
from ._finerl import (
    CheckpointError,
    ConfigError,
    DivergedError,
    EnvError,
    Error,
    IoError,
    UsageError,
    list_envs,
)
from . import _finerl
from .agent import Agent
from .envs import Env, EnvSpec, make_env, rollout
from .spaces import HAVE_GYMNASIUM, Box
from .vector import VecEnv, make_vec_env

__version__ = "0.1.0"


def list_algos() -> list[str]:
    """Names of the registered agents."""
    return [name for name, _ in _finerl.list_algos()]


def list_presets() -> list[str]:
    """Names of the presets ('<algo>/<name>')."""
    return [name for name, _, _ in _finerl.list_presets()]


__all__ = [
    "Agent", "Box", "CheckpointError", "ConfigError", "DivergedError", "Env", "EnvError", "EnvSpec", "Error",
    "HAVE_GYMNASIUM", "IoError", "UsageError", "VecEnv", "list_algos", "list_envs", "list_presets",
    "make_env", "make_vec_env", "rollout",
]
