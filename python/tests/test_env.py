"""finerl.Env against the Gymnasium Env API (the env checker's rules written as tests) and against the same
episode driven from C++."""
import numpy as np
import pytest

import finerl


def test_registry_lists_the_tasks():
    names = finerl.list_envs()
    for n in ("Pendulum", "HalfCheetah", "Hopper", "Walker2d", "Ant", "Drawbridge", "Platforms"):
        assert n in names


def test_reset_and_step_signatures_and_dtypes():
    env = finerl.make_env("HalfCheetah", time_divisor=3)
    obs, info = env.reset(seed=1)
    assert isinstance(info, dict)
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape == (17,)
    assert env.observation_space.contains(obs)
    assert env.action_space.shape == (6,) and env.action_space.dtype == np.float32
    assert np.all(env.action_space.low == -1) and np.all(env.action_space.high == 1)
    out = env.step(env.action_space.sample())
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert obs.dtype == np.float32 and obs.shape == (17,)
    assert isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict) and all(isinstance(k, str) for k in info)
    assert env.observation_space.contains(obs)


def test_spec_metadata_and_time_divisor():
    base = finerl.make_env("HalfCheetah")
    fine = finerl.make_env("HalfCheetah", time_divisor=10)
    assert fine.dt == pytest.approx(base.dt / 10)
    assert fine.spec.max_episode_steps == 10 * base.spec.max_episode_steps == 10000
    assert fine.spec.id == "HalfCheetah" and fine.spec.time_divisor == 10
    assert fine.metadata["render_fps"] == round(1 / fine.dt)
    assert "rgb_array" in fine.metadata["render_modes"]


def rollout_python(env, actions, seed):
    obs, _ = env.reset(seed=seed)
    observations, rewards, terms, truncs = [obs], [], [], []
    for a in actions:
        obs, r, term, trunc, _ = env.step(a)
        observations.append(obs)
        rewards.append(r)
        terms.append(term)
        truncs.append(trunc)
        if term or trunc:
            break
    return np.array(observations), np.array(rewards), np.array(terms), np.array(truncs)


@pytest.mark.parametrize("name,d", [("HalfCheetah", 3), ("Hopper", 1), ("Pendulum", 10)])
def test_python_episode_equals_the_cpp_episode(name, d):
    env = finerl.make_env(name, time_divisor=d)
    actions = np.random.default_rng(0).uniform(-1, 1, size=(300, env.action_space.shape[0])).astype(np.float32)
    obs, rewards, terms, truncs = rollout_python(env, actions, seed=5)
    ref = finerl.rollout(name, actions, seed=5, time_divisor=d)
    np.testing.assert_array_equal(obs, ref["obs"])
    np.testing.assert_array_equal(rewards, ref["rewards"])
    np.testing.assert_array_equal(terms, ref["terminated"])
    np.testing.assert_array_equal(truncs, ref["truncated"])


def test_seeding_is_deterministic():
    a, b = finerl.make_env("Hopper"), finerl.make_env("Hopper")
    oa, _ = a.reset(seed=3)
    ob, _ = b.reset(seed=3)
    np.testing.assert_array_equal(oa, ob)
    oc, _ = b.reset(seed=4)
    assert not np.array_equal(oa, oc)
    # Resets without a seed continue a stream started by the last seed (gymnasium's np_random).
    a.reset(seed=9)
    b.reset(seed=9)
    for _ in range(3):
        np.testing.assert_array_equal(a.reset()[0], b.reset()[0])
    first, second = a.reset()[0], a.reset()[0]
    assert not np.array_equal(first, second)


def test_terminated_versus_truncated():
    env = finerl.make_env("Pendulum", max_episode_steps=5)
    env.reset(seed=0)
    flags = [env.step(np.zeros(1, np.float32))[2:4] for _ in range(5)]
    assert flags[:4] == [(False, False)] * 4 and flags[4] == (False, True)
    with pytest.raises(finerl.EnvError):  # a step after the end needs a reset first
        env.step(np.zeros(1, np.float32))
    hopper = finerl.make_env("Hopper")
    hopper.reset(seed=0)
    rng = np.random.default_rng(1)
    for t in range(1000):
        _, _, term, trunc, _ = hopper.step(rng.uniform(-1, 1, 3).astype(np.float32))
        if term or trunc:
            break
    assert term and not trunc and t < 999  # a random Hopper falls: a true terminal state


def test_state_round_trip():
    env = finerl.make_env("Walker2d")
    env.reset(seed=2)
    for _ in range(10):
        env.step(np.full(6, 0.3, np.float32))
    state = env.get_state()
    assert state.dtype == np.float64
    after = [env.step(np.full(6, -0.2, np.float32))[0] for _ in range(5)]
    env.set_state(state)
    again = [env.step(np.full(6, -0.2, np.float32))[0] for _ in range(5)]
    np.testing.assert_array_equal(np.array(after), np.array(again))


def test_actions_of_other_float_types_and_lists_are_converted():
    env = finerl.make_env("Pendulum")
    env.reset(seed=0)
    o32 = env.step(np.array([0.5], np.float32))[0]
    env.reset(seed=0)
    o64 = env.step(np.array([0.5], np.float64))[0]
    env.reset(seed=0)
    olist = env.step([0.5])[0]
    np.testing.assert_array_equal(o32, o64)
    np.testing.assert_array_equal(o32, olist)


def test_bad_actions_and_options_are_python_errors():
    env = finerl.make_env("HalfCheetah")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action has shape \(5,\), expected \(6,\)"):
        env.step(np.zeros(5, np.float32))
    with pytest.raises(ValueError, match="must hold floats"):
        env.step(np.zeros(6, np.int64))
    with pytest.raises(ValueError, match="must hold floats"):
        env.step(["a"] * 6)
    with pytest.raises(ValueError, match=r"action has shape \(2, 6\)"):
        env.step(np.zeros((2, 6), np.float32))
    with pytest.raises(finerl.EnvError) as e:
        env.step(np.array([0, 0, np.nan, 0, 0, 0], np.float32))
    assert isinstance(e.value, RuntimeError) and "HalfCheetah" in str(e.value)
    with pytest.raises(finerl.UsageError, match="Pendulum"):  # unknown names list the known ones
        finerl.make_env("Pendullum")
    with pytest.raises(finerl.ConfigError, match=r"env.time_divisor = 0 is out of range"):
        finerl.make_env("Hopper", time_divisor=0)
    with pytest.raises(ValueError, match="render_mode"):
        finerl.make_env("Hopper", render_mode="human")
    with pytest.raises(ValueError, match=r"seed = -1 is out of range"):
        env.reset(seed=-1)
    assert issubclass(finerl.ConfigError, ValueError) and issubclass(finerl.UsageError, ValueError)
    assert issubclass(finerl.CheckpointError, RuntimeError) and issubclass(finerl.ConfigError, finerl.Error)


def test_render_returns_an_rgb_array():
    env = finerl.make_env("HalfCheetah", render_mode="rgb_array", width=64, height=48)
    env.reset(seed=0)
    try:
        frame = env.render()
    except finerl.UsageError as e:  # a machine without OSMesa
        pytest.skip(str(e))
    assert frame.shape == (48, 64, 3) and frame.dtype == np.uint8 and frame.std() > 0
    assert finerl.make_env("HalfCheetah").render() is None  # render_mode None: nothing, as gymnasium


def test_goal_tasks_and_their_views():
    flat = finerl.make_env("Drawbridge")
    hier = finerl.make_env("Drawbridge", goal_view="hierarchy")
    assert hier.observation_space.shape[0] > flat.observation_space.shape[0]
    _, _, _, _, info = flat.step(flat.action_space.sample()) if flat.reset(seed=0) else None
    assert "success" in info
    with pytest.raises(finerl.UsageError, match="env.goal_view"):
        finerl.make_env("Hopper", goal_view="hierarchy")
