// Goal tasks on MuJoCo's dynamics: PendulumHAC's closed-form Euler step against hand-written substeps and
// against the same pendulum written as MJCF and stepped by MuJoCo 2.2.2's mj_step (docs/envs-goal.md).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/goal/pendulum_hac.hpp"
#include "finerl/env/goal/tasks.hpp"
#include "finerl/env/mujoco/mujoco_env.hpp"  // load_mjcf_string

namespace finerl::goal {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PendulumHAC, SubstepsMatchTheFormulaWrittenOutByHand) {
  // q = 1, qd = 0.5, u = 0.7: qacc = (0.7 + 4.905 sin q - 0.1 qd) / (0.251 + 0.002 * 0.1); qd += 0.002 qacc;
  // q += 0.002 qd (the new qd), three times.
  double q = 1.0, qd = 0.5;
  double hq = 1.0, hqd = 0.5;
  for (int i = 0; i < 3; ++i) {
    PendulumHAC::substep(q, qd, 0.7);
    const double qacc = (0.7 + 4.905 * std::sin(hq) - 0.1 * hqd) / 0.2512;
    hqd = hqd + 0.002 * qacc;
    hq = hq + 0.002 * hqd;
    EXPECT_NEAR(q, hq, 1e-15) << i;
    EXPECT_NEAR(qd, hqd, 1e-15) << i;
  }
  // The first substep in numbers: qacc = (0.7 + 4.905 * 0.8414709848078965 - 0.05) / 0.2512 = 19.0190...,
  // qd = 0.5 + 0.0380381 = 0.5380381, q = 1 + 0.0010760762.
  double q1 = 1.0, qd1 = 0.5;
  PendulumHAC::substep(q1, qd1, 0.7);
  EXPECT_NEAR(qd1, 0.5 + 0.002 * (0.65 + 4.905 * 0.8414709848078965) / 0.2512, 1e-15);
  EXPECT_NEAR(q1, 1.0 + 0.002 * qd1, 1e-15);
  // Control is clamped to [-2, 2]; gravity pushes away from the top (q = 0 upright): at q = 0.1, u = 0 the pole
  // accelerates toward larger q.
  double qa = 0.3, qda = 0.0, qb = 0.3, qdb = 0.0;
  PendulumHAC::substep(qa, qda, 5.0);
  PendulumHAC::substep(qb, qdb, 2.0);
  EXPECT_EQ(qa, qb);
  EXPECT_EQ(qda, qdb);
  double qg = 0.1, qdg = 0.0;
  PendulumHAC::substep(qg, qdg, 0.0);
  EXPECT_GT(qdg, 0.0);
}

TEST(PendulumHAC, EnvStepIsTenSubstepsAndObservesCosSinVelocity) {
  PendulumHAC t;
  t.set_state(std::vector<double>{2.5, -1.0, 0.0, 0.0, 0.1, 0.2});
  double q = 2.5, qd = -1.0;
  for (int n = 0; n < 50; ++n) {
    const float a = static_cast<float>(2.5 * std::sin(0.3 * n));  // beyond the box at times: clamped
    const GoalStep r = t.step(std::vector<float>{a});
    for (int i = 0; i < 10; ++i) {
      const double u = std::clamp(static_cast<double>(a), -2.0, 2.0);
      const double qacc = (u + 4.905 * std::sin(q) - 0.1 * qd) / (0.251 + 0.002 * 0.1);
      qd += 0.002 * qacc;
      q += 0.002 * qd;
    }
    ASSERT_EQ(t.angle(), q) << n;  // bit for bit: the same double arithmetic
    ASSERT_EQ(t.velocity(), qd) << n;
    ASSERT_EQ(t.observation()[0], static_cast<float>(std::cos(q)));
    ASSERT_EQ(t.observation()[1], static_cast<float>(std::sin(q)));
    ASSERT_EQ(t.observation()[2], static_cast<float>(qd));
    ASSERT_EQ(t.achieved_goal()[0], static_cast<float>(PendulumHAC::bound(q)));
    ASSERT_EQ(t.achieved_goal()[1], static_cast<float>(std::clamp(qd, -15.0, 15.0)));
    ASSERT_EQ(r.reward, r.success ? 0.0 : -1.0);
  }
  EXPECT_EQ(t.spec().dt, 0.02);
  EXPECT_EQ(t.spec().observation.names(), (std::vector<std::string>{"angle_cos", "angle_sin", "velocity"}));
  EXPECT_EQ(t.spec().goal.names(), (std::vector<std::string>{"angle", "velocity"}));
  EXPECT_EQ(t.spec().subgoal.names(), (std::vector<std::string>{"angle", "velocity"}));
  EXPECT_NEAR(t.spec().subgoal_thresholds[0], 0.16580628, 1e-8);
  EXPECT_EQ(t.spec().subgoal_thresholds[1], 0.6);
}

TEST(PendulumHAC, BoundUsesPythonsFlooredModulo) {
  EXPECT_EQ(python_mod(-0.5, 2.0 * kPi), 2.0 * kPi - 0.5);
  EXPECT_EQ(python_mod(7.0, 2.0 * kPi), 7.0 - 2.0 * kPi);
  EXPECT_NEAR(PendulumHAC::bound(-0.5), -0.5, 1e-15);
  EXPECT_NEAR(PendulumHAC::bound(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(PendulumHAC::bound(7.0), 7.0 - 2.0 * kPi, 1e-15);
  EXPECT_NEAR(PendulumHAC::bound(-7.0), -(7.0 - 2.0 * kPi), 1e-15);
  EXPECT_EQ(PendulumHAC::bound(kPi), kPi);   // pi stays pi: (-pi, pi]
  EXPECT_EQ(PendulumHAC::bound(-kPi), kPi);  // -pi mod 2 pi = pi
  EXPECT_EQ(PendulumHAC::bound(0.0), 0.0);
  EXPECT_NEAR(PendulumHAC::bound(2.0 * kPi + 0.25), 0.25, 1e-14);
}

TEST(PendulumHAC, ResetDrawsGoalThenStateAndTakesOneSubstepWithTheLeftoverControl) {
  PendulumHAC t;
  for (uint64_t seed : {0u, 1u, 77u}) {
    t.reset(seed);
    Rng rng(seed);
    const double ga = rng.uniform(-16.0 * kPi / 180.0, 16.0 * kPi / 180.0);
    const double gv = rng.uniform(-0.6, 0.6);
    double q = rng.uniform(kPi / 4.0, 7.0 * kPi / 4.0), qd = rng.uniform(-0.05, 0.05);
    PendulumHAC::substep(q, qd, t.control());
    EXPECT_EQ(t.angle(), q);
    EXPECT_EQ(t.velocity(), qd);
    EXPECT_EQ(t.desired_goal()[0], static_cast<float>(ga));
    EXPECT_EQ(t.desired_goal()[1], static_cast<float>(gv));
    EXPECT_EQ(t.steps(), 0);
    t.step(std::vector<float>{seed == 0 ? 2.0f : -1.5f});  // leaves a control for the next reset
  }
  // The control is not zeroed by reset: the same seed after a +2 step and after a -2 step differs by that one
  // substep's torque, 0.002^2 * 4 / 0.2512 in q.
  PendulumHAC a, b;
  a.step(std::vector<float>{2.0f});
  b.step(std::vector<float>{-2.0f});
  a.reset(5);
  b.reset(5);
  EXPECT_NEAR(a.velocity() - b.velocity(), 0.002 * 4.0 / 0.2512, 1e-12);
  EXPECT_NEAR(a.angle() - b.angle(), 0.002 * 0.002 * 4.0 / 0.2512, 1e-15);
  // Statistics of the draws: every initial angle in [pi/4, 7 pi/4] (+ one substep), goals in their boxes.
  PendulumHAC c;
  double lo = 10, hi = -10;
  for (uint64_t s = 0; s < 2000; ++s) {
    c.reset(s);
    lo = std::min(lo, c.angle());
    hi = std::max(hi, c.angle());
    ASSERT_LE(std::abs(c.desired_goal()[0]), static_cast<float>(16.0 * kPi / 180.0));
    ASSERT_LE(std::abs(c.desired_goal()[1]), 0.6f);
    ASSERT_LE(std::abs(c.velocity()), 0.05 + 0.002 * 7.0 / 0.2512);
  }
  EXPECT_GT(lo, kPi / 4.0 - 1e-4);
  EXPECT_LT(lo, kPi / 4.0 + 0.01);
  EXPECT_LT(hi, 7.0 * kPi / 4.0 + 1e-4);
  EXPECT_GT(hi, 7.0 * kPi / 4.0 - 0.01);
}

// The pendulum of the reference model, written as MJCF: hinge about y at (0, 0, 0.6), damping 0.1; the pole's
// mass is a sphere r = 0.05 of mass 1 at 0.5 m above the hinge (the reference's other geoms have mass 0).
const char* const kPendulumXml = R"(<mujoco model="pendulum">
  <option timestep="0.002" integrator="Euler" gravity="0 0 -9.81"><flag contact="disable"/></option>
  <worldbody>
    <body name="pole" pos="0 0 0.6">
      <joint name="hinge" type="hinge" axis="0 1 0" pos="0 0 0" damping="0.1"/>
      <geom name="mass" type="sphere" size="0.05" mass="1" pos="0 0 0.5"/>
    </body>
  </worldbody>
  <actuator><motor joint="hinge" gear="1" ctrllimited="true" ctrlrange="-2 2"/></actuator>
</mujoco>)";

TEST(PendulumHAC, AgreesWithMujocosEulerStepOnTheSameModel) {
  mjModel* m = load_mjcf_string(kPendulumXml, "pendulum_test");
  mjData* d = mj_makeData(m);
  EXPECT_NEAR(m->body_mass[1], 1.0, 1e-15);
  PendulumHAC t;
  double max_dq = 0.0, max_dqd = 0.0;
  for (uint64_t seed : {3u, 4u}) {
    t.reset(seed);
    mj_resetData(m, d);
    d->qpos[0] = t.angle();
    d->qvel[0] = t.velocity();
    for (int n = 0; n < 400; ++n) {
      // Open loop, beyond the ctrlrange at times (both clamp), swinging the pole through several turns.
      const float a = static_cast<float>(3.0 * std::sin(0.05 * n + static_cast<double>(seed)));
      t.step(std::vector<float>{a});
      d->ctrl[0] = a;
      for (int i = 0; i < 10; ++i) mj_step(m, d);
      max_dq = std::max(max_dq, std::abs(d->qpos[0] - t.angle()));
      max_dqd = std::max(max_dqd, std::abs(d->qvel[0] - t.velocity()));
    }
  }
  std::printf("PendulumHAC vs mj_step, 2 x 400 env steps: max |dq| = %.3g, max |dqd| = %.3g\n", max_dq,
              max_dqd);
  EXPECT_LT(max_dq, 1e-9);
  EXPECT_LT(max_dqd, 1e-9);
  // Gravity sign: from rest just off the top, MuJoCo's pole falls toward larger q too.
  mj_resetData(m, d);
  d->qpos[0] = 0.1;
  mj_step(m, d);
  EXPECT_GT(d->qvel[0], 0.0);
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(PendulumHAC, SuccessWrapsTheAngleAndEndsTheEpisode) {
  PendulumHAC t;
  t.set_desired_goal(std::vector<float>{0.0f, 0.0f});
  t.set_state(std::vector<double>{2.0 * kPi, 0.0, 0.0, 0.0, 0.0, 0.0});  // upright, one turn on
  const GoalStep r = t.step(std::vector<float>{0.0f});
  EXPECT_TRUE(r.success);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_NEAR(t.achieved_goal()[0], 0.0f, 1e-6f);
  // Hanging down is no success; the thresholds are per key (a 1-D distance each).
  t.set_state(std::vector<double>{kPi, 0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_FALSE(t.step(std::vector<float>{0.0f}).success);
  // Upright and still against goal velocities 0.5 (within 0.6) and 0.7 (not): the angle passes in both.
  t.set_state(std::vector<double>{0.0, 0.0, 0.0, 0.0, 0.0, 0.5});
  EXPECT_TRUE(t.step(std::vector<float>{0.0f}).success);
  t.set_state(std::vector<double>{0.0, 0.0, 0.0, 0.0, 0.0, 0.7});
  EXPECT_FALSE(t.step(std::vector<float>{0.0f}).success);
  EXPECT_THROW(t.step(std::vector<float>{std::nanf("")}), EnvError);
  EXPECT_THROW(t.set_desired_goal(std::vector<float>{4.0f, 0.0f}), UsageError);
}

TEST(PendulumHAC, StateRoundTripIsExactAndTheFlatEnvTruncatesAt1000) {
  PendulumHAC a, b;
  a.reset(9);
  for (int i = 0; i < 100; ++i) a.step(std::vector<float>{i % 2 ? 1.3f : -2.0f});
  b.set_state(a.get_state());
  for (int i = 0; i < 100; ++i) {
    a.step(std::vector<float>{0.4f});
    b.step(std::vector<float>{0.4f});
    ASSERT_EQ(a.get_state(), b.get_state());
  }
  a.reset(1);
  b.reset(1);
  ASSERT_EQ(a.get_state(), b.get_state());  // the leftover control travelled with the state
  auto env = make_env("PendulumHAC");
  EXPECT_EQ(env->spec().observation.dim(), 5u);
  EXPECT_EQ(env->spec().max_episode_steps, 1000);
  env->reset(3);
  int n = 0;
  StepResult r;
  do {
    r = env->step(std::vector<float>{0.0f});
    ++n;
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.truncated);  // hanging still never reaches a goal within 16 deg of the top
  EXPECT_EQ(n, 1000);
}

}  // namespace
}  // namespace finerl::goal
