"""finerl.VecEnv: Gymnasium vector-API shapes, both autoreset modes against single envs, threads, errors."""
import numpy as np
import pytest

import finerl


def test_shapes_and_spaces():
    vec = finerl.make_vec_env("HalfCheetah", 4, time_divisor=3)
    assert vec.num_envs == 4
    assert vec.single_observation_space.shape == (17,) and vec.observation_space.shape == (4, 17)
    assert vec.single_action_space.shape == (6,) and vec.action_space.shape == (4, 6)
    obs, infos = vec.reset(seed=0)
    assert obs.shape == (4, 17) and obs.dtype == np.float32 and infos == {}
    obs, rewards, terminated, truncated, infos = vec.step(vec.action_space.sample())
    assert obs.shape == (4, 17) and rewards.shape == (4,) and rewards.dtype == np.float64
    assert terminated.dtype == np.bool_ and truncated.shape == (4,)


def test_reset_seeds_copy_i_with_seed_plus_i():
    vec = finerl.make_vec_env("Hopper", 3)
    obs, _ = vec.reset(seed=10)
    for i in range(3):
        single, _ = finerl.make_env("Hopper").reset(seed=10 + i)
        np.testing.assert_array_equal(obs[i], single)
    again, _ = vec.reset(seed=[10, 11, 12])
    np.testing.assert_array_equal(obs, again)


def run(vec, steps, seed=0):
    rng = np.random.default_rng(seed)
    obs, _ = vec.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        out.append(vec.step(rng.uniform(-1, 1, vec.action_space.shape).astype(np.float32)))
    return out


def test_next_step_autoreset():
    limit = 6
    vec = finerl.make_vec_env("Pendulum", 2, max_episode_steps=limit)
    single = [finerl.make_env("Pendulum", max_episode_steps=limit) for _ in range(2)]
    obs, _ = vec.reset(seed=3)
    for i, e in enumerate(single):
        e.reset(seed=3 + i)
    actions = np.full((2, 1), 0.25, np.float32)
    for t in range(limit):
        obs, rewards, terminated, truncated, _ = vec.step(actions)
        for i, e in enumerate(single):
            o, r, term, trunc, _ = e.step(actions[i])
            np.testing.assert_array_equal(obs[i], o)
            assert rewards[i] == r and terminated[i] == term and truncated[i] == trunc
    assert truncated.all()
    # The next step resets instead of stepping: reward 0, no flags, a first observation.
    obs, rewards, terminated, truncated, infos = vec.step(actions)
    assert (rewards == 0).all() and not terminated.any() and not truncated.any() and infos == {}
    # The reset observations are those of Env.reset() without a seed after reset(seed=3 + i): a vector env
    # equals gymnasium's SyncVectorEnv over finerl.Env copies.
    for i, e in enumerate(single):
        np.testing.assert_array_equal(obs[i], e.reset()[0])
    limit_obs = obs.copy()
    obs, rewards, *_ = vec.step(actions)
    assert not np.array_equal(obs, limit_obs) and (rewards != 0).all()


def test_same_step_autoreset_reports_the_final_observation():
    limit = 4
    nxt = finerl.make_vec_env("Pendulum", 3, max_episode_steps=limit)
    same = finerl.make_vec_env("Pendulum", 3, max_episode_steps=limit, autoreset_mode="same_step")
    assert same.metadata["autoreset_mode"] == "same_step"
    actions = np.full((3, 1), -0.5, np.float32)
    nxt.reset(seed=1)
    same.reset(seed=1)
    for t in range(limit):
        on, rn, *_ = nxt.step(actions)
        os_, rs, term, trunc, infos = same.step(actions)
        np.testing.assert_array_equal(rn, rs)
        if t < limit - 1:
            np.testing.assert_array_equal(on, os_)
            assert infos == {}
    assert trunc.all() and infos["_final_obs"].all()
    for i in range(3):
        np.testing.assert_array_equal(infos["final_obs"][i], on[i])  # the true last observation
    reset_obs, *_ = nxt.step(actions)  # next_step's reset observations = same_step's obs at the end
    np.testing.assert_array_equal(reset_obs, os_)


def test_threads_give_the_same_numbers():
    a = run(finerl.make_vec_env("HalfCheetah", 8, max_episode_steps=40), 100)
    b = run(finerl.make_vec_env("HalfCheetah", 8, max_episode_steps=40, threads=2), 100)
    np.testing.assert_array_equal(a[0], b[0])
    for x, y in zip(a[1:], b[1:]):
        for u, v in zip(x[:4], y[:4]):
            np.testing.assert_array_equal(u, v)


def test_errors():
    with pytest.raises(finerl.UsageError, match=r"num_envs = 0 is out of range"):
        finerl.make_vec_env("Pendulum", 0)
    with pytest.raises(finerl.UsageError, match="autoreset_mode"):
        finerl.make_vec_env("Pendulum", 2, autoreset_mode="sometimes")
    vec = finerl.make_vec_env("Pendulum", 2)
    with pytest.raises(finerl.UsageError, match="before reset"):
        vec.step(np.zeros((2, 1), np.float32))
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"actions has shape \(2,\), expected \(2, 1\)"):
        vec.step(np.zeros(2, np.float32))
    with pytest.raises(ValueError, match="2 seeds"):
        finerl.make_vec_env("Pendulum", 3).reset(seed=[1, 2])


@pytest.mark.parametrize("options", [{"velocity_scale": 0.1}, {"ctrl_cost_on_raw_action": True}])
def test_mujoco_options_reach_every_copy(options):
    name = "Hopper" if "velocity_scale" in options else "HalfCheetah"
    vec = finerl.make_vec_env(name, 2, threads=2, **options)
    single = [finerl.make_env(name, **options) for _ in range(2)]
    assert vec.spec.kwargs.items() >= options.items()  # vec.spec.make() builds the same single env
    if "velocity_scale" in options:
        np.testing.assert_array_equal(vec.obs_scale, single[0].obs_scale)
    else:
        assert vec.obs_scale is None
    obs, _ = vec.reset(seed=7)
    for i, e in enumerate(single):
        np.testing.assert_array_equal(obs[i], e.reset(seed=7 + i)[0])
    # Out of the box, so that the control cost on the raw action differs from the applied one.
    actions = np.random.default_rng(1).uniform(-2, 2, size=(20, *vec.action_space.shape)).astype(np.float32)
    for a in actions:
        obs, rewards, terminated, truncated, _ = vec.step(a)
        for i, e in enumerate(single):
            o, r, term, trunc, _ = e.step(a[i])
            np.testing.assert_array_equal(obs[i], o)
            assert rewards[i] == r and terminated[i] == term and truncated[i] == trunc
        if terminated.any() or truncated.any():
            break
    with pytest.raises(finerl.UsageError, match="applies to the MuJoCo tasks"):
        finerl.make_vec_env("Pendulum", 2, **options)


@pytest.mark.parametrize("name", ["PendulumHAC", "UR5Reacher"])
@pytest.mark.parametrize("keep", [False, True])
def test_reset_keeps_control_reaches_every_copy(name, keep):
    vec = finerl.make_vec_env(name, 2, threads=2, reset_keeps_control=keep)
    single = [finerl.make_env(name, reset_keeps_control=keep) for _ in range(2)]
    assert vec.spec.kwargs["reset_keeps_control"] is keep
    first, _ = vec.reset(seed=7)
    for i, e in enumerate(single):
        np.testing.assert_array_equal(first[i], e.reset(seed=7 + i)[0])
    push = np.ones(vec.action_space.shape, np.float32)  # the largest action, left over at the next reset
    for _ in range(20):
        obs, rewards, terminated, truncated, _ = vec.step(push)
        for i, e in enumerate(single):
            o, r, term, trunc, _ = e.step(push[i])
            np.testing.assert_array_equal(obs[i], o)
            assert rewards[i] == r and terminated[i] == term and truncated[i] == trunc
        assert not (terminated.any() or truncated.any())
    again, _ = vec.reset(seed=7)
    for i, e in enumerate(single):
        np.testing.assert_array_equal(again[i], e.reset(seed=7 + i)[0])
    if keep:  # the reference's reset: the leftover control changes the first state
        assert not np.array_equal(again, first)
    else:  # zero control: the seed alone fixes it
        np.testing.assert_array_equal(again, first)


def test_reset_keeps_control_is_refused_for_other_envs():
    with pytest.raises(finerl.UsageError, match="env.reset_keeps_control applies to PendulumHAC and UR5Reacher"):
        finerl.make_vec_env("Hopper", 2, reset_keeps_control=False)
