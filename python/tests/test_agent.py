"""finerl.Agent: the CLI's runs from Python (same numbers, same files both ways), callbacks, predict,
save/load, training on a Python env object, errors."""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import finerl

CLI = os.environ.get("FINERL_CLI", "finerl")
SAC_SMALL = {"sac.hidden": [32, 32], "sac.batch_size": 64, "sac.learning_starts": 300,
             "train.eval_every": 500, "train.eval_episodes": 2}


def metrics(run_dir):
    """metrics.csv without the wall-clock columns (they differ between identical runs)."""
    with open(os.path.join(run_dir, "metrics.csv")) as f:
        rows = list(csv.DictReader(f))
    return [{k: v for k, v in r.items() if k not in ("steps_per_s", "wall_time_s")} for r in rows]


def cli(*args):
    subprocess.run([CLI, *args], check=True, capture_output=True, text=True)


def sets(config):
    out = []
    for k, v in config.items():
        out += ["--set", f"{k}=[{', '.join(map(str, v))}]" if isinstance(v, list) else f"{k}={v}"]
    return out


def test_learn_writes_the_cli_run_folder_with_the_cli_numbers(tmp_path):
    py_dir, cli_dir = tmp_path / "py", tmp_path / "cli"
    agent = finerl.Agent("sac", "Pendulum", SAC_SMALL, seed=3, out=py_dir, threads=1)
    agent.learn(1500)
    assert agent.env_step == 1500
    for f in ("config.yaml", "metrics.csv", "metrics.jsonl", "status.json", "checkpoints/latest.ckpt"):
        assert (py_dir / f).exists(), f
    assert json.loads((py_dir / "status.json").read_text())["state"] == "finished"
    cli("train", "--algo", "sac", "--env", "Pendulum", "--steps", "1500", "--seed", "3", "--threads", "1",
        "--out", str(cli_dir), *sets(SAC_SMALL))
    assert metrics(py_dir) == metrics(cli_dir)
    assert [int(r["env_step"]) for r in metrics(py_dir)] == [0, 500, 1000, 1500]


def test_python_continues_a_cli_run_and_the_cli_continues_a_python_run(tmp_path):
    straight, a, b = tmp_path / "straight", tmp_path / "a", tmp_path / "b"
    common = ["--algo", "sac", "--env", "Pendulum", "--seed", "1", "--threads", "1", *sets(SAC_SMALL)]
    cli("train", *common, "--steps", "2000", "--out", str(straight))
    # CLI first half, Python second half.
    cli("train", *common, "--steps", "1000", "--out", str(a))
    agent = finerl.Agent.from_run(a)
    assert agent.env_step == 1000
    agent.learn(1000)
    assert metrics(a) == metrics(straight)
    # Python first half, CLI second half.
    finerl.Agent("sac", "Pendulum", SAC_SMALL, seed=1, threads=1, out=b).learn(1000)
    cli("train", "--resume", str(b), "--steps", "2000")
    assert metrics(b) == metrics(straight)


def test_learning_twice_equals_learning_once(tmp_path):
    once = finerl.Agent("sac", "Pendulum", SAC_SMALL, seed=2, out=tmp_path / "once").learn(1500)
    twice = finerl.Agent("sac", "Pendulum", SAC_SMALL, seed=2, out=tmp_path / "twice")
    twice.learn(1000).learn(500)
    assert metrics(tmp_path / "twice") == metrics(tmp_path / "once")
    assert once.env_step == twice.env_step == 1500


def test_callback_sees_rows_and_can_stop_training():
    seen = []

    def callback(row):
        seen.append(row)
        return row["env_step"] < 1000

    agent = finerl.Agent("random", "Pendulum", {"train.eval_every": 500, "train.eval_episodes": 1})
    agent.learn(5000, callback=callback)
    assert [r["env_step"] for r in seen] == [0, 500, 1000]
    assert agent.env_step == 1000
    assert {"eval_return_mean", "episodes", "physical_time"} <= set(seen[0])
    assert [r["env_step"] for r in agent.metrics] == [0, 500, 1000]


def test_a_raising_callback_propagates_and_fails_the_run(tmp_path):
    class Boom(Exception):
        pass

    def callback(row):
        if row["env_step"] > 0:
            raise Boom("stop here")

    agent = finerl.Agent("random", "Pendulum", {"train.eval_every": 500}, out=tmp_path / "run")
    with pytest.raises(Boom, match="stop here"):
        agent.learn(2000, callback=callback)
    status = json.loads((tmp_path / "run" / "status.json").read_text())
    assert status["state"] == "failed" and "stop here" in status["error"]


def test_predict_single_and_batch_and_save_load(tmp_path):
    agent = finerl.Agent("sac", "Pendulum", SAC_SMALL, seed=4).learn(800)
    obs = np.random.default_rng(0).normal(size=(5, 3)).astype(np.float32)
    batch = agent.predict(obs)
    assert batch.shape == (5, 1) and batch.dtype == np.float32 and np.all(np.abs(batch) <= 1)
    for i in range(5):
        np.testing.assert_array_equal(agent.predict(obs[i]), batch[i])
    path = tmp_path / "agent.ckpt"
    agent.save(path)
    other = finerl.Agent("sac", "Pendulum", SAC_SMALL, seed=4)
    assert not np.array_equal(other.predict(obs), batch)
    other.load(path)
    np.testing.assert_array_equal(other.predict(obs), batch)
    assert other.env_step == 800
    np.testing.assert_equal(other.evaluate(3), agent.evaluate(3))  # NaN success rates compare equal
    with pytest.raises(ValueError, match=r"observation has shape \(2,\), expected \(3,\)"):
        agent.predict(np.zeros(2, np.float32))


def test_best_policy_of_a_run_folder(tmp_path):
    finerl.Agent("sac", "Pendulum", SAC_SMALL, seed=5, out=tmp_path / "run").learn(1000)
    best = finerl.Agent.from_run(tmp_path / "run", checkpoint="best")
    result = best.evaluate(2)
    assert set(result) >= {"return_mean", "return_std", "returns"} and len(result["returns"]) == 2
    with pytest.raises(finerl.UsageError, match="policy file"):
        best.learn(100)


class PythonPendulum:
    """A Gymnasium-API env written in Python (wrapping finerl's Pendulum, so that its numbers are known)."""

    def __init__(self):
        self.inner = finerl.make_env("Pendulum")
        self.observation_space = self.inner.observation_space
        self.action_space = self.inner.action_space
        self.spec = self.inner.spec
        self.dt = self.inner.dt
        self.steps = 0

    def reset(self, seed=None, options=None):
        return self.inner.reset(seed=seed)

    def step(self, action):
        self.steps += 1
        return self.inner.step(np.asarray(action, dtype=np.float64))  # a float64 action, as Python envs do


def test_training_on_a_python_env_gives_the_registered_tasks_numbers(tmp_path):
    config = {"train.eval_every": 500, "train.eval_episodes": 2}
    native = finerl.Agent("sac", "Pendulum", dict(SAC_SMALL, **config), seed=6, out=tmp_path / "native")
    native.learn(1000)
    env = PythonPendulum()
    python = finerl.Agent("sac", env, dict(SAC_SMALL, **config), seed=6, out=tmp_path / "python",
                          eval_env=PythonPendulum())
    assert python.env_name == "python:Pendulum"
    python.learn(1000)
    assert env.steps == 1000
    assert metrics(tmp_path / "python") == metrics(tmp_path / "native")


def test_bad_input_is_a_clear_python_error(tmp_path):
    with pytest.raises(finerl.UsageError, match="sac"):
        finerl.Agent("sacc", "Pendulum")
    with pytest.raises(finerl.ConfigError, match="sac.hiden"):
        finerl.Agent("sac", "Pendulum", {"sac.hiden": [8]})
    with pytest.raises(finerl.ConfigError, match=r"sac.gamma"):
        finerl.Agent("sac", "Pendulum", {"sac": {"gamma": 2.0}})
    with pytest.raises(TypeError):
        finerl.Agent("sac", "Pendulum", ["sac.gamma=0.9"])
    finerl.Agent("random", "Pendulum", out=tmp_path / "run").learn(200)
    with pytest.raises(finerl.UsageError, match="already holds a run"):
        finerl.Agent("random", "Pendulum", out=tmp_path / "run")
    finerl.Agent("random", "Pendulum", out=tmp_path / "run", force=True)
    bad = tmp_path / "bad.ckpt"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(finerl.CheckpointError):
        finerl.Agent("random", "Pendulum").load(bad)
    ckpt = tmp_path / "sac.ckpt"
    finerl.Agent("sac", "Pendulum", SAC_SMALL).save(ckpt)
    with pytest.raises(finerl.CheckpointError, match="algorithm"):
        finerl.Agent("random", "Pendulum").load(ckpt)
    with pytest.raises(ValueError, match="total_steps"):
        finerl.Agent("random", "Pendulum").learn(0)
    assert "sac" in finerl.list_algos() and "acerac/tnnls" in finerl.list_presets()


def test_ctrl_c_stops_learn_with_a_checkpoint_and_raises_keyboard_interrupt(tmp_path):
    import signal

    def callback(row):
        if row["env_step"] == 500:
            os.kill(os.getpid(), signal.SIGINT)  # as a Ctrl-C during training

    agent = finerl.Agent("random", "Pendulum", {"train.eval_every": 500}, out=tmp_path / "run")
    with pytest.raises(KeyboardInterrupt):
        agent.learn(3000, callback=callback)
    assert agent.env_step == 500  # the trainer polls after every step: it stops at the step of the signal
    status = json.loads((tmp_path / "run" / "status.json").read_text())
    assert status["state"] == "interrupted"
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # Python's handler is back
    resumed = finerl.Agent.from_run(tmp_path / "run")
    assert resumed.env_step == 500
    resumed.learn(500)
    assert resumed.env_step == 1000
