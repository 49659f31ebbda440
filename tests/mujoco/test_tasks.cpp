// Ant, HalfCheetah, Hopper, Walker2d: dimensions, model facts, observation layout, reward terms recomputed
// from mjData, termination, reset noise, determinism, exact state restore, blow-ups, the task table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "common.hpp"
#include "finerl/core/error.hpp"
#include "finerl/env/mujoco/tasks.hpp"
#include "finerl/env/registry.hpp"

namespace finerl::test {
namespace {

std::string joint_name(const mjModel* m, int j) {
  return mj_id2name(m, mjOBJ_JOINT, j);
}

TEST(MujocoTasks, DimensionsAndBounds) {
  struct Expect {
    int obs, act, nq, nv, nbody, frame_skip;
    double timestep, dt;
    int integrator;
  };
  const std::vector<Expect> expect = {{27, 8, 15, 14, 14, 5, 0.01, 0.05, mjINT_RK4},
                                      {17, 6, 9, 9, 8, 5, 0.01, 0.05, mjINT_EULER},
                                      {11, 3, 6, 6, 5, 4, 0.002, 0.008, mjINT_RK4},
                                      {17, 6, 9, 9, 8, 4, 0.002, 0.008, mjINT_RK4}};
  const auto tasks = all_tasks();
  for (size_t t = 0; t < tasks.size(); ++t) {
    SCOPED_TRACE(tasks[t].name);
    auto env = tasks[t].make({});
    const auto& e = expect[t];
    const auto& s = env->spec();
    EXPECT_EQ(s.id, tasks[t].name);
    EXPECT_EQ(s.observation.dim(), static_cast<size_t>(e.obs));
    EXPECT_EQ(s.action.dim(), static_cast<size_t>(e.act));
    for (size_t i = 0; i < s.action.dim(); ++i) {
      EXPECT_EQ(s.action.low[i], -1.0f);
      EXPECT_EQ(s.action.high[i], 1.0f);
    }
    EXPECT_EQ(env->model()->nq, e.nq);
    EXPECT_EQ(env->model()->nv, e.nv);
    EXPECT_EQ(env->model()->nu, e.act);
    EXPECT_EQ(env->model()->nbody, e.nbody);
    EXPECT_EQ(env->frame_skip(), e.frame_skip);
    EXPECT_DOUBLE_EQ(env->model()->opt.timestep, e.timestep);
    EXPECT_EQ(env->model()->opt.integrator, e.integrator);
    EXPECT_DOUBLE_EQ(s.dt, e.dt);
    EXPECT_EQ(s.max_episode_steps, 1000);
    EXPECT_EQ(s.time_divisor, 1);
    EXPECT_EQ(env->reset(0).size(), static_cast<size_t>(e.obs));
  }
}

TEST(MujocoTasks, ModelFacts) {
  auto total_mass = [](const mjModel* m) {
    double s = 0;
    for (int b = 0; b < m->nbody; ++b) s += m->body_mass[b];
    return s;
  };
  auto ant = make_ant();
  EXPECT_NEAR(total_mass(ant->model()), 0.91088, 1e-5);  // Gymnasium docs: 910.88 g, torso 327.25 g
  EXPECT_NEAR(ant->model()->body_mass[1], 0.32725, 1e-5);
  // Ant actions are hip_4, ankle_4, hip_1, ankle_1, hip_2, ankle_2, hip_3, ankle_3 (not the qpos order).
  const std::vector<std::string> ant_order = {"hip_4", "ankle_4", "hip_1", "ankle_1",
                                              "hip_2", "ankle_2", "hip_3", "ankle_3"};
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(joint_name(ant->model(), ant->model()->actuator_trnid[2 * i]), ant_order[i]);
    EXPECT_EQ(ant->model()->actuator_gear[6 * i], 150.0);
  }
  auto hc = make_half_cheetah();
  EXPECT_NEAR(total_mass(hc->model()), 14.0, 1e-9);
  const double hc_gear[] = {120, 90, 60, 120, 60, 30};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(hc->model()->actuator_gear[6 * i], hc_gear[i]);
  auto hop = make_hopper();
  for (int i = 0; i < 3; ++i) EXPECT_EQ(hop->model()->actuator_gear[6 * i], 200.0);
  EXPECT_EQ(hop->model()->geom_friction[3 * mj_name2id(hop->model(), mjOBJ_GEOM, "foot_geom")], 2.0);
  EXPECT_DOUBLE_EQ(hop->model()->qpos0[1], 1.25);  // rootz ref: qpos[1] is the torso height
  auto w = make_walker2d();
  for (int i = 0; i < 6; ++i) EXPECT_EQ(w->model()->actuator_gear[6 * i], 100.0);
  EXPECT_EQ(w->model()->geom_friction[3 * mj_name2id(w->model(), mjOBJ_GEOM, "foot_geom")], 0.9);
  EXPECT_EQ(w->model()->geom_friction[3 * mj_name2id(w->model(), mjOBJ_GEOM, "foot_left_geom")], 1.9);
  const std::vector<std::string> walker_order = {"thigh_joint",      "leg_joint",      "foot_joint",
                                                 "thigh_left_joint", "leg_left_joint", "foot_left_joint"};
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(joint_name(w->model(), w->model()->actuator_trnid[2 * i]), walker_order[i]);
}

// The observation as v4 defines it, from mjData.
std::vector<double> expected_obs(const std::string& task, const mjModel* m, const mjData* d) {
  std::vector<double> o;
  const int skip = task == "Ant" ? 2 : 1;
  const bool clip = task == "Hopper" || task == "Walker2d";
  for (int i = skip; i < m->nq; ++i) o.push_back(d->qpos[i]);
  for (int i = 0; i < m->nv; ++i) o.push_back(clip ? std::clamp(d->qvel[i], -10.0, 10.0) : d->qvel[i]);
  return o;
}

// The v4 termination predicate, written independently of the envs.
bool expected_terminated(const std::string& task, const mjModel* m, const mjData* d) {
  if (task == "HalfCheetah") return false;
  if (task == "Ant") return !(d->qpos[2] >= 0.2 && d->qpos[2] <= 1.0);
  if (task == "Walker2d") return !(d->qpos[1] > 0.8 && d->qpos[1] < 2.0 && std::abs(d->qpos[2]) < 1.0);
  bool ok = d->qpos[1] > 0.7 && std::abs(d->qpos[2]) < 0.2;
  for (int i = 2; i < m->nq; ++i) ok = ok && std::abs(d->qpos[i]) < 100.0;
  for (int i = 0; i < m->nv; ++i) ok = ok && std::abs(d->qvel[i]) < 100.0;
  return !ok;
}

TEST(MujocoTasks, RewardTermsObservationAndTerminationRecomputed) {
  const double ctrl_w[] = {0.5, 0.1, 1e-3, 1e-3};
  const auto tasks = all_tasks();
  for (size_t t = 0; t < tasks.size(); ++t) {
    SCOPED_TRACE(tasks[t].name);
    auto env = tasks[t].make({});
    Rng rng(123 + t);
    env->reset(5);
    int steps = 0, terminations = 0;
    while (steps < 300) {
      const double x0 = env->data()->qpos[0];
      const auto a = random_action(rng, env->spec().action.dim(), 1.5);  // beyond the box: the env clips
      const auto r = env->step(a);
      ++steps;
      const mjData* d = env->data();
      double ctrl_cost = 0;
      for (size_t i = 0; i < a.size(); ++i) {
        const double ai = std::clamp(static_cast<double>(a[i]), -1.0, 1.0);
        EXPECT_EQ(env->applied_action()[i], ai);
        EXPECT_EQ(d->ctrl[i], ai);
        ctrl_cost += ctrl_w[t] * ai * ai;
      }
      const double vx = (d->qpos[0] - x0) / env->spec().dt;
      const double healthy = tasks[t].name == "HalfCheetah" ? 0.0 : 1.0;
      EXPECT_NEAR(env->info_value("reward_forward"), vx, 1e-9);
      EXPECT_NEAR(env->info_value("x_velocity"), vx, 1e-9);
      EXPECT_NEAR(env->info_value("x_position"), d->qpos[0], 1e-12);
      EXPECT_NEAR(env->info_value("reward_ctrl"), -ctrl_cost, 1e-12);
      if (healthy > 0) {
        EXPECT_EQ(env->info_value("reward_healthy"), 1.0);
      }
      EXPECT_NEAR(r.reward, vx + healthy - ctrl_cost, 1e-9);
      EXPECT_FALSE(r.unstable);
      EXPECT_FALSE(r.truncated);  // the time limit is the registry's TimeLimit wrapper
      EXPECT_EQ(r.terminated, expected_terminated(tasks[t].name, env->model(), d));
      const auto obs = expected_obs(tasks[t].name, env->model(), d);
      ASSERT_EQ(r.obs.size(), obs.size());
      for (size_t i = 0; i < obs.size(); ++i) EXPECT_EQ(r.obs[i], static_cast<float>(obs[i])) << "obs " << i;
      if (r.terminated) {
        ++terminations;
        env->reset(1000 + steps);
      }
    }
    if (tasks[t].name == "HalfCheetah") {
      EXPECT_EQ(terminations, 0);
    }
  }
}

// env.ctrl_cost_on_raw_action: the control cost charges the action as given (PyBullet's convention), the
// simulation still applies the clipped one.
TEST(MujocoTasks, ControlCostOnRawActionOption) {
  const double ctrl_w[] = {0.5, 0.1, 1e-3, 1e-3};
  const auto tasks = all_tasks();
  for (size_t t = 0; t < tasks.size(); ++t) {
    SCOPED_TRACE(tasks[t].name);
    auto clipped = tasks[t].make({});
    auto raw = tasks[t].make({.ctrl_cost_on_raw_action = true});
    clipped->reset(5);
    raw->reset(5);
    Rng rng(7 + t);
    for (int k = 0; k < 20; ++k) {
      const auto a = random_action(rng, raw->spec().action.dim(), 2.0);
      const auto rc = clipped->step(a);
      const auto rr = raw->step(a);
      double raw_cost = 0.0, clipped_cost = 0.0;
      for (float ai : a) {
        raw_cost += ctrl_w[t] * ai * ai;
        clipped_cost += ctrl_w[t] * std::clamp(static_cast<double>(ai), -1.0, 1.0) *
                        std::clamp(static_cast<double>(ai), -1.0, 1.0);
      }
      EXPECT_NEAR(raw->info_value("reward_ctrl"), -raw_cost, 1e-9);
      EXPECT_NEAR(rr.reward - rc.reward, clipped_cost - raw_cost, 1e-9);
      EXPECT_EQ(std::vector<double>(raw->applied_action().begin(), raw->applied_action().end()),
                std::vector<double>(clipped->applied_action().begin(), clipped->applied_action().end()));
      EXPECT_EQ(rr.obs.size(), rc.obs.size());
      for (size_t i = 0; i < rr.obs.size(); ++i) EXPECT_EQ(rr.obs[i], rc.obs[i]);  // same physics
      if (rr.terminated) break;
    }
  }
  EXPECT_THROW(make_env("Pendulum", {.ctrl_cost_on_raw_action = true}), UsageError);
  EXPECT_NO_THROW(make_env("Hopper", {.ctrl_cost_on_raw_action = true}));
}

// env.velocity_scale multiplies exactly the qvel entries of the observation; the physics is unchanged.
TEST(MujocoTasks, VelocityScaleOption) {
  const int velocity_begin[] = {13, 8, 5, 8};  // nq - 2 (Ant), nq - 1 (the others)
  const auto tasks = all_tasks();
  for (size_t t = 0; t < tasks.size(); ++t) {
    SCOPED_TRACE(tasks[t].name);
    auto plain = tasks[t].make({});
    auto scaled = tasks[t].make({.velocity_scale = 0.1});
    const int nv = plain->model()->nv, vb = velocity_begin[t];
    Rng rng(9 + t);
    auto check = [&](std::span<const float> a, std::span<const float> b) {
      ASSERT_EQ(a.size(), b.size());
      for (int i = 0; i < static_cast<int>(a.size()); ++i) {
        const bool velocity = i >= vb && i < vb + nv;
        const float x = a[static_cast<size_t>(i)], y = b[static_cast<size_t>(i)];
        if (velocity)
          EXPECT_NEAR(y, 0.1f * x, 1e-6f * (1.0f + std::abs(x))) << "obs " << i;
        else
          EXPECT_EQ(y, x) << "obs " << i;
      }
    };
    const auto o1 = plain->reset(3);
    const std::vector<float> first(o1.begin(), o1.end());
    check(first, scaled->reset(3));
    for (int k = 0; k < 10; ++k) {
      const auto a = random_action(rng, plain->spec().action.dim());
      const auto r1 = plain->step(a);
      const std::vector<float> obs(r1.obs.begin(), r1.obs.end());
      const auto r2 = scaled->step(a);
      EXPECT_EQ(r1.reward, r2.reward);
      check(obs, r2.obs);
    }
  }
  EXPECT_THROW(make_env("Pendulum", {.velocity_scale = 0.1}), UsageError);
  EXPECT_THROW(make_env("Hopper", {.velocity_scale = 0.0}), ConfigError);
}

TEST(MujocoTasks, AntContactForcesOption) {
  auto env = make_ant({}, {.use_contact_forces = true});
  EXPECT_EQ(env->spec().observation.dim(), 111u);
  Rng rng(3);
  env->reset(3);
  double max_abs_cfrc = 0;
  for (int k = 0; k < 40; ++k) {
    const auto a = random_action(rng, 8);
    const double x0 = env->data()->qpos[0];
    const auto r = env->step(a);
    const mjData* d = env->data();
    double contact = 0, ctrl = 0;
    for (int i = 0; i < 6 * 14; ++i) {
      const double f = std::clamp(d->cfrc_ext[i], -1.0, 1.0);
      contact += 5e-4 * f * f;
      max_abs_cfrc = std::max(max_abs_cfrc, std::abs(d->cfrc_ext[i]));
      EXPECT_EQ(r.obs[27 + i], static_cast<float>(f));
    }
    for (float ai : a) ctrl += 0.5 * ai * ai;
    EXPECT_NEAR(env->info_value("reward_contact"), -contact, 1e-12);
    EXPECT_NEAR(r.reward, (d->qpos[0] - x0) / 0.05 + 1.0 - ctrl - contact, 1e-9);
  }
  EXPECT_GT(max_abs_cfrc, 0.1);  // mj_rnePostConstraint ran: the feet touch the floor
}

// Puts the robot in a chosen state with zero velocity and takes one zero-action step.
bool terminated_from(MujocoEnv& env,
                     const std::function<void(std::vector<double>& qpos, std::vector<double>& qvel)>& f) {
  env.reset(0);
  auto s = env.get_state();
  const int nq = env.model()->nq, nv = env.model()->nv;
  std::vector<double> qpos(env.model()->qpos0, env.model()->qpos0 + nq), qvel(nv, 0.0);
  f(qpos, qvel);
  std::copy(qpos.begin(), qpos.end(), s.begin() + 4);
  std::copy(qvel.begin(), qvel.end(), s.begin() + 4 + nq);
  env.set_state(s);
  const std::vector<float> zero(env.spec().action.dim(), 0.0f);
  return env.step(zero).terminated;
}

TEST(MujocoTasks, TerminationBoundaries) {
  // States on both sides of each v4 bound, in the air (no contact) so one step barely moves them.
  auto hop = make_hopper();
  EXPECT_FALSE(terminated_from(*hop, [](auto& q, auto&) { q[1] = 1.5; }));
  EXPECT_TRUE(terminated_from(*hop, [](auto& q, auto&) { q[1] = 1.5, q[2] = 0.21; }));
  EXPECT_FALSE(terminated_from(*hop, [](auto& q, auto&) { q[1] = 1.5, q[2] = 0.19; }));
  EXPECT_TRUE(terminated_from(*hop, [](auto& q, auto&) { q[1] = 1.5, q[2] = -0.21; }));
  EXPECT_TRUE(terminated_from(*hop, [](auto& q, auto& v) { q[1] = 1.5, v[0] = 101.0; }));  // |qvel| < 100
  EXPECT_FALSE(terminated_from(*hop, [](auto& q, auto& v) { q[1] = 1.5, v[0] = 99.0; }));
  auto w = make_walker2d();
  EXPECT_FALSE(terminated_from(*w, [](auto& q, auto&) { q[1] = 1.98; }));
  EXPECT_TRUE(terminated_from(*w, [](auto& q, auto&) { q[1] = 2.02; }));  // z < 2
  EXPECT_TRUE(terminated_from(*w, [](auto& q, auto&) { q[1] = 1.5, q[2] = 1.02; }));
  EXPECT_FALSE(terminated_from(*w, [](auto& q, auto&) { q[1] = 1.5, q[2] = 0.98; }));
  EXPECT_TRUE(terminated_from(*w, [](auto& q, auto&) { q[1] = 1.5, q[2] = -1.02; }));
  auto ant = make_ant();
  EXPECT_FALSE(terminated_from(*ant, [](auto& q, auto&) { q[2] = 0.95; }));
  EXPECT_TRUE(terminated_from(*ant, [](auto& q, auto&) { q[2] = 1.05; }));  // z <= 1
  auto hc = make_half_cheetah();
  EXPECT_FALSE(terminated_from(*hc, [](auto& q, auto&) { q[1] = 5.0, q[2] = 3.0; }));  // never terminates
}

TEST(MujocoTasks, ResetNoiseStatistics) {
  // Hopper/Walker: qpos, qvel + U(±5e-3); Ant/HalfCheetah: qpos + U(±0.1), qvel + 0.1·N(0, 1).
  const int n = 3000;
  for (const auto& task : all_tasks()) {
    SCOPED_TRACE(task.name);
    auto env = task.make({});
    const mjModel* m = env->model();
    const bool small = task.name == "Hopper" || task.name == "Walker2d";
    const double a = small ? 5e-3 : 0.1;
    std::vector<double> sp(m->nq, 0), sp2(m->nq, 0), sv(m->nv, 0), sv2(m->nv, 0), lo(m->nq, 1), hi(m->nq, -1);
    for (int k = 0; k < n; ++k) {
      env->reset(static_cast<uint64_t>(k));
      for (int i = 0; i < m->nq; ++i) {
        const double x = env->data()->qpos[i] - m->qpos0[i];
        sp[i] += x, sp2[i] += x * x, lo[i] = std::min(lo[i], x), hi[i] = std::max(hi[i], x);
      }
      for (int i = 0; i < m->nv; ++i)
        sv[i] += env->data()->qvel[i], sv2[i] += env->data()->qvel[i] * env->data()->qvel[i];
    }
    const double var_u = a * a / 3.0;  // variance of U(-a, a)
    for (int i = 0; i < m->nq; ++i) {
      if (task.name == "Ant" && i >= 3 && i < 7) continue;  // the quaternion: MuJoCo normalises it (below)
      EXPECT_GE(lo[i], -a);
      EXPECT_LE(hi[i], a);
      EXPECT_LT(lo[i], -0.99 * a);
      EXPECT_GT(hi[i], 0.99 * a);
      EXPECT_NEAR(sp[i] / n, 0.0, 5 * std::sqrt(var_u / n));
      EXPECT_NEAR(sp2[i] / n, var_u, 5 * var_u * std::sqrt(0.8 / n));  // uniform: Var(x²) = 0.8 σ⁴
    }
    if (task.name == "Ant") {
      const double* q = env->data()->qpos + 3;
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
    }
    const double var_v = small ? var_u : 0.01;
    const double var_v_sd = small ? var_u * std::sqrt(0.8 / n) : var_v * std::sqrt(2.0 / n);
    for (int i = 0; i < m->nv; ++i) {
      EXPECT_NEAR(sv[i] / n, 0.0, 5 * std::sqrt(var_v / n));
      EXPECT_NEAR(sv2[i] / n, var_v, 5 * var_v_sd);
    }
  }
}

TEST(MujocoTasks, DeterministicForSeed) {
  for (const auto& task : all_tasks()) {
    SCOPED_TRACE(task.name);
    auto run = [&](uint64_t seed) {
      auto env = task.make({});
      Rng rng(9);
      std::vector<float> trace;
      auto o = env->reset(seed);
      trace.assign(o.begin(), o.end());
      for (int k = 0; k < 30; ++k) {
        const auto r = env->step(random_action(rng, env->spec().action.dim()));
        trace.insert(trace.end(), r.obs.begin(), r.obs.end());
        trace.push_back(static_cast<float>(r.reward));
      }
      return trace;
    };
    const auto a = run(42), b = run(42), c = run(43);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(float)));
    EXPECT_NE(a, c);
  }
}

TEST(MujocoTasks, StateRoundTripIsBitExact) {
  for (const auto& task : all_tasks()) {
    SCOPED_TRACE(task.name);
    auto a = task.make({}), b = task.make({});
    Rng rng(17);
    a->reset(7);
    for (int k = 0; k < 40; ++k) a->step(random_action(rng, a->spec().action.dim()));
    const auto state = a->get_state();
    std::vector<std::vector<float>> actions;
    for (int k = 0; k < 60; ++k) actions.push_back(random_action(rng, a->spec().action.dim()));
    b->reset(99);  // a different episode, then the saved state
    b->step(actions[0]);
    b->set_state(state);
    EXPECT_EQ(b->get_state(), state);
    for (const auto& act : actions) {
      const auto ra = a->step(act);
      const std::vector<float> obs_a(ra.obs.begin(), ra.obs.end());
      const auto rb = b->step(act);
      ASSERT_EQ(0, std::memcmp(obs_a.data(), rb.obs.data(), obs_a.size() * sizeof(float)));
      ASSERT_EQ(ra.reward, rb.reward);
      ASSERT_EQ(ra.terminated, rb.terminated);
    }
    EXPECT_EQ(a->get_state(), b->get_state());
  }
}

TEST(MujocoTasks, SetStateRejectsForeignState) {
  auto hop = make_hopper();
  auto w = make_walker2d();
  w->reset(0);
  hop->reset(0);
  EXPECT_THROW(hop->set_state(w->get_state()), EnvError);
  auto s = hop->get_state();
  auto t = s;
  t.pop_back();
  EXPECT_THROW(hop->set_state(t), EnvError);
  t = s;
  t[5] = NAN;
  EXPECT_THROW(hop->set_state(t), EnvError);
  t = s;
  t[0] = 1.0;  // format tag
  EXPECT_THROW(hop->set_state(t), EnvError);
}

TEST(MujocoTasks, NonFiniteOrMisSizedActionThrows) {
  auto env = make_half_cheetah();
  env->reset(0);
  std::vector<float> a(6, 0.0f);
  a[3] = NAN;
  try {
    env->step(a);
    FAIL() << "NaN action accepted";
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("action[3]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("HalfCheetah"), std::string::npos) << e.what();
  }
  a[3] = INFINITY;
  EXPECT_THROW(env->step(a), EnvError);
  EXPECT_THROW(env->step(std::vector<float>(5, 0.0f)), EnvError);
}

TEST(MujocoTasks, BlownUpSimulationEndsEpisodeWithFiniteObs) {
  for (const auto& task : all_tasks()) {
    SCOPED_TRACE(task.name);
    auto env = task.make({});
    // A position or velocity MuJoCo rejects (|x| > 1e10): MuJoCo warns and resets its data mid-step.
    for (int index : {4 + 1, 4 + env->model()->nq + 1}) {
      env->reset(1);
      auto s = env->get_state();
      s[index] = 1e12;
      env->set_state(s);
      const auto r = env->step(std::vector<float>(env->spec().action.dim(), 0.5f));
      EXPECT_TRUE(r.unstable);
      EXPECT_TRUE(r.terminated);
      EXPECT_EQ(r.reward, 0.0);
      for (float x : r.obs) EXPECT_TRUE(std::isfinite(x));
      for (const auto& t : env->info()) EXPECT_TRUE(std::isfinite(t.value));
      // The next episode is normal again.
      env->reset(2);
      EXPECT_FALSE(env->step(std::vector<float>(env->spec().action.dim(), 0.0f)).unstable);
    }
  }
}

TEST(MujocoTasks, TaskTable) {
  const auto tasks = mujoco_tasks();
  ASSERT_EQ(tasks.size(), 4u);
  const std::vector<std::string> names = {"Ant", "HalfCheetah", "Hopper", "Walker2d"};
  for (size_t i = 0; i < tasks.size(); ++i) {
    EXPECT_EQ(tasks[i].name, names[i]);
    ASSERT_EQ(tasks[i].aliases.size(), 1u);
    EXPECT_EQ(tasks[i].aliases[0], names[i] + "-v4");
    auto env = tasks[i].make({.time_divisor = 3});
    EXPECT_EQ(env->spec().id, names[i]);
    EXPECT_EQ(env->spec().time_divisor, 3);
    EXPECT_EQ(env->spec().max_episode_steps, 3000);
  }
}

TEST(MujocoTasks, OptionValidation) {
  EXPECT_THROW(make_hopper({.time_divisor = 0}), ConfigError);
  EXPECT_THROW(make_hopper({.time_divisor = -2}), ConfigError);
  EXPECT_EQ(make_hopper({.max_episode_steps = 0})->spec().max_episode_steps, 0);
  EXPECT_EQ(make_hopper({.time_divisor = 2, .max_episode_steps = 50})->spec().max_episode_steps, 50);
}

}  // namespace
}  // namespace finerl::test

namespace finerl::test {
namespace {

TEST(MujocoTasks, RegistryWrapsTheTasks) {
  const auto names = list_envs();
  for (const char* n : {"Ant", "HalfCheetah", "Hopper", "Walker2d"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  auto env = make_env("Hopper-v4", {.time_divisor = 2, .max_episode_steps = 5});
  EXPECT_EQ(env->spec().id, "Hopper");
  EXPECT_DOUBLE_EQ(env->spec().dt, 0.004);
  EXPECT_EQ(env->spec().max_episode_steps, 5);
  env->reset(0);
  StepResult r;
  for (int k = 0; k < 5; ++k) r = env->step(std::vector<float>(3, 0.0f));
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(make_env("Walker2d")->spec().max_episode_steps, 1000);
  EXPECT_EQ(make_env("Ant", {.time_divisor = 10})->spec().max_episode_steps, 10000);
  auto hc = make_env("HalfCheetah");
  hc->reset(0);
  std::vector<float> a(6, 0.0f);
  a[0] = NAN;
  EXPECT_THROW(hc->step(a), EnvError);
}

}  // namespace
}  // namespace finerl::test
