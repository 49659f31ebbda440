"""finerl's agents from Python: runs built by the CLI's rules, trained by the C++ trainer, with the CLI's run
folders and checkpoint files."""
from __future__ import annotations

import copy
import math
import os

import numpy as np

from . import _finerl


def _yaml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v) if math.isfinite(v) else (".nan" if math.isnan(v) else (".inf" if v > 0 else "-.inf"))
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_yaml_value(x) for x in v) + "]"
    return str(v)


def _assignments(config) -> list[str]:
    """'key=value' strings (the CLI's --set) from a dict with dotted keys and/or nested dicts."""
    out = []

    def walk(prefix, d):
        for k, v in d.items():
            key = f"{prefix}.{k}" if prefix else str(k)
            if isinstance(v, dict):
                walk(key, v)
            else:
                out.append(f"{key}={_yaml_value(v)}")

    if config is None:
        return out
    if not isinstance(config, dict):
        raise TypeError("config must be a dict of config keys (e.g. {'acerac.alpha': 0.8} or "
                        "{'acerac': {'alpha': 0.8}})")
    walk("", config)
    return out


class Agent:
    """An agent of finerl's registry (``finerl.list_algos()``) on a task.

    ``env``: a registered task name, an object with the Gymnasium Env API (then ``eval_env`` is a second
    instance for the test episodes; by default a deep copy), or a callable that makes one (called twice).
    ``config``: config keys as in ``--set`` ({'acerac.alpha': 0.8, 'train': {'eval_every': 5000}}).
    ``out``: a run folder to write as ``finerl train --out`` does (metrics.csv, checkpoints, config.yaml);
    None writes nothing. The other arguments are those of ``finerl train``."""

    def __init__(self, algo, env="Pendulum", config=None, *, seed=0, time_divisor=None, preset=None,
                 config_file=None, threads=None, out=None, force=False, eval_env=None, _native=None):
        if _native is not None:
            self._agent = _native
            return
        py_env = py_eval_env = None
        if not isinstance(env, str):
            if callable(env) and not hasattr(env, "step"):
                py_env, py_eval_env = env(), (eval_env if eval_env is not None else env())
            else:
                py_env = env
                py_eval_env = eval_env if eval_env is not None else copy.deepcopy(env)
            env = ""
        self._agent = _finerl.Agent(algo, env, _assignments(config), int(seed), time_divisor, preset or "",
                                    os.fspath(config_file) if config_file else "", threads,
                                    os.fspath(out) if out else "", bool(force), py_env, py_eval_env)
        self._envs = (py_env, py_eval_env)  # the Python envs live as long as the agent

    @classmethod
    def from_run(cls, run_dir, checkpoint="latest") -> "Agent":
        """The agent of a run folder (CLI or Python). ``latest``: the whole state; learn() continues the run
        and writes into the folder (as ``finerl train --resume``). ``best``: the best policy, for predict /
        evaluate only."""
        return cls(None, _native=_finerl.Agent(os.fspath(run_dir), checkpoint))

    def learn(self, total_steps, callback=None) -> "Agent":
        """Trains ``total_steps`` more env steps with the papers' protocol (periodic deterministic tests).
        ``callback(row)`` gets every evaluation row (a dict of metrics.csv's columns); returning False stops
        training (with a checkpoint). Ctrl-C also stops with a checkpoint, then raises KeyboardInterrupt."""
        self._agent.learn(int(total_steps), callback)
        return self

    def predict(self, observation, deterministic=True) -> np.ndarray:
        """The action for an observation (obs_dim,) or a batch (n, obs_dim), in the agent's box [-1, 1]
        (what envs made with rescale_actions=True take). deterministic=False samples the behaviour policy
        (and advances its noise: ACERAC's AR(1) noise, SusACER's sustain). Flat agents only: a hierarchy's
        test-time controller needs episode starts and observations, see evaluate()."""
        return self._agent.predict(observation, deterministic)

    def evaluate(self, episodes=10, seed=12345) -> dict:
        """Deterministic test episodes (``finerl eval``'s protocol and seeds): return_mean, return_std,
        length_mean, success_rate, smoothness, hf_share, returns."""
        return self._agent.evaluate(episodes, seed)

    def save(self, path):
        """The whole run state in the CLI's checkpoint format (checkpoints/latest.ckpt)."""
        self._agent.save(os.fspath(path))

    def load(self, path):
        """A checkpoint (whole state) or a policy file (best.ckpt) of the same algorithm, task and config."""
        self._agent.load(os.fspath(path))

    @property
    def metrics(self) -> list[dict]:
        """The evaluation rows so far (as metrics.csv)."""
        return self._agent.metrics

    def __getattr__(self, name):
        if name in ("algo", "env_name", "seed", "time_divisor", "env_step", "episodes", "observation_dim",
                    "action_dim", "config_yaml", "out"):
            return getattr(self.__dict__["_agent"], name)
        raise AttributeError(name)

    def __repr__(self):
        return f"<finerl.Agent {self.algo} on {self.env_name} d={self.time_divisor}, {self.env_step} steps>"
