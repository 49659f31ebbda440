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


def test_velocity_scale_multiplies_exactly_the_velocity_entries():
    # Hopper's observation: qpos[1:] (5 entries), then qvel (6); velocity_scale multiplies the qvel block only
    # and leaves the physics and rewards alone (docs/envs.md).
    plain = finerl.make_env("Hopper")
    scaled = finerl.make_env("Hopper", velocity_scale=0.1)
    assert plain.obs_scale is None
    assert scaled.obs_scale.dtype == np.float64
    np.testing.assert_array_equal(scaled.obs_scale, [1.0] * 5 + [0.1] * 6)

    def check(raw, obs):
        np.testing.assert_array_equal(obs[:5], raw[:5])
        # Scaled in double before the float32 cast, so equal to float32 rounding.
        np.testing.assert_allclose(obs[5:], 0.1 * raw[5:].astype(np.float64), rtol=1e-6, atol=1e-9)

    o_plain, _ = plain.reset(seed=3)
    o_scaled, _ = scaled.reset(seed=3)
    check(o_plain, o_scaled)
    actions = np.random.default_rng(4).uniform(-1, 1, size=(50, 3)).astype(np.float32)
    observations = [o_scaled]
    for a in actions:
        o_plain, r_plain, term_plain, trunc_plain, _ = plain.step(a)
        o_scaled, r_scaled, term_scaled, trunc_scaled, _ = scaled.step(a)
        check(o_plain, o_scaled)
        assert r_scaled == r_plain and (term_scaled, trunc_scaled) == (term_plain, trunc_plain)
        observations.append(o_scaled)
        if term_plain or trunc_plain:
            break
    assert np.abs(np.array(observations)[:, 5:]).max() > 0.1  # the velocities are not trivially small
    # The C++ loop with the same option gives the same episode.
    ref = finerl.rollout("Hopper", actions, seed=3, velocity_scale=0.1)
    np.testing.assert_array_equal(np.array(observations), ref["obs"])
    # spec.make() reproduces the option.
    assert scaled.spec.kwargs["velocity_scale"] == 0.1
    again = scaled.spec.make()
    np.testing.assert_array_equal(again.obs_scale, scaled.obs_scale)
    np.testing.assert_array_equal(again.reset(seed=3)[0], scaled.reset(seed=3)[0])


def test_mujoco_options_are_refused_elsewhere_and_checked():
    with pytest.raises(finerl.UsageError, match="env.velocity_scale applies to the MuJoCo tasks"):
        finerl.make_env("Pendulum", velocity_scale=0.1)
    with pytest.raises(finerl.UsageError, match="env.ctrl_cost_on_raw_action applies to the MuJoCo tasks"):
        finerl.make_env("Pendulum", ctrl_cost_on_raw_action=True)
    assert finerl.make_env("Pendulum", velocity_scale=1.0).obs_scale is None  # the default is no option
    with pytest.raises(finerl.ConfigError, match=r"env.velocity_scale = 0 is out of range"):
        finerl.make_env("Hopper", velocity_scale=0)
    with pytest.raises(finerl.ConfigError, match=r"env.velocity_scale = -0.5 is out of range"):
        finerl.make_env("Hopper", velocity_scale=-0.5)
    with pytest.raises(finerl.ConfigError, match=r"env.velocity_scale = .nan is not a finite number"):
        finerl.make_env("Hopper", velocity_scale=float("nan"))
    with pytest.raises(finerl.UsageError, match="env.velocity_scale"):
        finerl.rollout("Pendulum", np.zeros((1, 1), np.float32), velocity_scale=0.1)
    # A small factor reaches the env exactly (not printed to 6 decimals on the way).
    np.testing.assert_array_equal(finerl.make_env("Hopper", velocity_scale=1e-7).obs_scale[5:], [1e-7] * 6)


def test_ctrl_cost_on_raw_action_charges_the_unclipped_action():
    clipped = finerl.make_env("HalfCheetah")
    raw = finerl.make_env("HalfCheetah", ctrl_cost_on_raw_action=True)
    clipped.reset(seed=2)
    raw.reset(seed=2)
    inside = np.full(6, 0.5, np.float32)
    oc, r_inside, *_ = clipped.step(inside)
    orw, rr, *_ = raw.step(inside)
    assert rr == r_inside  # an action in the box is charged the same
    np.testing.assert_array_equal(orw, oc)
    outside = np.full(6, 2.0, np.float32)  # the box is [-1, 1]: the simulation applies 1.0
    state = raw.get_state()
    oc, rc, *_, info_c = clipped.step(outside)
    orw, rr, *_, info_r = raw.step(outside)
    np.testing.assert_array_equal(orw, oc)  # the same physics
    assert rr < rc
    # HalfCheetah's control weight 0.1 (d = 1): 0.1 * 6 * (2^2 - 1^2) more cost.
    assert rr - rc == pytest.approx(-1.8, abs=1e-9)
    assert info_r["reward_ctrl"] == pytest.approx(-2.4, abs=1e-9)
    assert info_c["reward_ctrl"] == pytest.approx(-0.6, abs=1e-9)
    # spec.make() and rollout keep the option.
    assert raw.spec.kwargs["ctrl_cost_on_raw_action"] is True
    again = raw.spec.make()
    again.reset(seed=2)
    again.set_state(state)
    assert again.step(outside)[1] == rr
    ref = finerl.rollout("HalfCheetah", np.stack([inside, outside]), seed=2, ctrl_cost_on_raw_action=True)
    np.testing.assert_array_equal(ref["rewards"], [r_inside, rr])


def first_obs_after_a_pushed_episode(name, seed, **options):
    """reset(seed) of an env whose previous episode was driven with the largest action (1 in the agent's box),
    to its end or for 200 steps."""
    env = finerl.make_env(name, **options)
    env.reset(seed=1)
    push = np.ones(env.action_space.shape, np.float32)
    for _ in range(200):
        _, _, terminated, truncated, _ = env.step(push)
        if terminated or truncated:
            break
    return env.reset(seed=seed)[0], env


@pytest.mark.parametrize("name", ["PendulumHAC", "UR5Reacher"])
def test_reset_keeps_control_false_makes_the_seed_alone_fix_the_first_observation(name):
    fresh, _ = finerl.make_env(name, reset_keeps_control=False).reset(seed=9)
    # A fresh env has no leftover control, so both settings start the same.
    np.testing.assert_array_equal(fresh, finerl.make_env(name).reset(seed=9)[0])
    zeroed, env = first_obs_after_a_pushed_episode(name, 9, reset_keeps_control=False)
    np.testing.assert_array_equal(zeroed, fresh)
    # The default (the reference's reset) steps the physics with the leftover control: another first state.
    kept, _ = first_obs_after_a_pushed_episode(name, 9)
    assert not np.array_equal(kept, fresh)
    # spec.make() and rollout keep the option.
    assert env.spec.kwargs["reset_keeps_control"] is False
    assert finerl.make_env(name).spec.kwargs["reset_keeps_control"] is True
    again = env.spec.make()
    again.reset(seed=1)
    again.step(np.ones(again.action_space.shape, np.float32))
    np.testing.assert_array_equal(again.reset(seed=9)[0], fresh)
    actions = np.ones((3, *env.action_space.shape), np.float32)
    ref = finerl.rollout(name, actions, seed=9, reset_keeps_control=False)
    np.testing.assert_array_equal(ref["obs"][0], fresh)


def test_reset_keeps_control_is_refused_for_other_envs():
    message = "env.reset_keeps_control applies to PendulumHAC and UR5Reacher"
    with pytest.raises(finerl.UsageError, match=message) as e:
        finerl.make_env("Hopper", reset_keeps_control=False)
    assert isinstance(e.value, ValueError) and "not to Hopper" in str(e.value)
    with pytest.raises(finerl.UsageError, match="env.reset_keeps_control"):
        finerl.rollout("Pendulum", np.zeros((1, 1), np.float32), reset_keeps_control=False)
    finerl.make_env("Hopper", reset_keeps_control=True)  # the default is no option
