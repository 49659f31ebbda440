// Goal tasks on MuJoCo's dynamics: PendulumHAC's closed-form Euler step against hand-written substeps and
// against the same pendulum written as MJCF and stepped by MuJoCo 2.2.2's mj_step; UR5Reacher's model (forward
// kinematics against the closed form of its kinematic table, options, control limits), its reset and goals, and a
// joint-space controller that reaches sampled goals (docs/envs-goal.md).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/goal/pendulum_hac.hpp"
#include "finerl/env/goal/tasks.hpp"
#include "finerl/env/goal/ur5_reacher.hpp"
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
  // reset_keeps_control = false: the substep has zero control, whatever came before.
  PendulumHAC z1(-1, false), z2(-1, false);
  z1.step(std::vector<float>{2.0f});
  z1.reset(5);
  z2.reset(5);
  EXPECT_EQ(z1.control(), 0.0);
  EXPECT_EQ(z1.angle(), z2.angle());
  EXPECT_EQ(z1.velocity(), z2.velocity());
  Rng zr(5);
  zr.uniform(-1.0, 1.0);  // goal angle, goal velocity
  zr.uniform(-1.0, 1.0);
  double zq = zr.uniform(kPi / 4.0, 7.0 * kPi / 4.0), zqd = zr.uniform(-0.05, 0.05);
  PendulumHAC::substep(zq, zqd, 0.0);
  EXPECT_EQ(z1.angle(), zq);
  EXPECT_EQ(z1.velocity(), zqd);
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

// Closed-form FK from the kinematic table: shoulder at z 0.089159, pan q1 about z; the upper arm frame at
// (0, 0.13585, 0) in the shoulder frame, turned +90 deg about y, then lift q2 about y; the forearm frame at
// (0, -0.1197, 0.425) in it, elbow q3 about y; the wrist point at (0, 0, 0.39225) in the forearm frame. With
// R_y(pi/2 + a) (0, 0, L) = (L cos a, 0, -L sin a), in the pan frame (x', y', z):
//   elbow = (0.425 c2, 0.13585 - 0.1197, 0.089159 - 0.425 s2),
//   wrist = elbow + (0.39225 c23, 0, -0.39225 s23); world x = c1 x' - s1 y', y = s1 x' + c1 y'.
std::array<double, 3> pan_to_world(double q1, double x, double y, double z) {
  return {std::cos(q1) * x - std::sin(q1) * y, std::sin(q1) * x + std::cos(q1) * y, z};
}

TEST(UR5Reacher, ForwardKinematicsMatchTheClosedFormOfTheTable) {
  UR5Reacher t;
  const mjModel* m = t.model();
  mjData* d = mj_makeData(m);
  const int forearm = mj_name2id(m, mjOBJ_BODY, "forearm_link");
  const int wrist = mj_name2id(m, mjOBJ_SITE, "wrist");
  ASSERT_GE(forearm, 0);
  ASSERT_GE(wrist, 0);
  double max_err = 0.0;
  Rng rng(11);
  for (int n = 0; n < 200; ++n) {
    const double q1 = rng.uniform(-4, 4), q2 = rng.uniform(-4, 4), q3 = rng.uniform(-4, 4);
    if (n == 0) {
      d->qpos[0] = d->qpos[1] = d->qpos[2] = 0.0;
    } else {
      d->qpos[0] = q1;
      d->qpos[1] = q2;
      d->qpos[2] = q3;
    }
    mj_kinematics(m, d);
    const double a = d->qpos[0], b = d->qpos[1], c = d->qpos[2];
    const auto elbow = pan_to_world(a, 0.425 * std::cos(b), 0.13585 - 0.1197, 0.089159 - 0.425 * std::sin(b));
    const auto wr = pan_to_world(a, 0.425 * std::cos(b) + 0.39225 * std::cos(b + c), 0.13585 - 0.1197,
                                 0.089159 - 0.425 * std::sin(b) - 0.39225 * std::sin(b + c));
    const auto ew = UR5Reacher::elbow_and_wrist(a, b, c);  // the task's own FK (its picture's markers)
    for (int k = 0; k < 3; ++k) {
      max_err = std::max(max_err, std::abs(d->xpos[3 * forearm + k] - elbow[static_cast<size_t>(k)]));
      max_err = std::max(max_err, std::abs(d->site_xpos[3 * wrist + k] - wr[static_cast<size_t>(k)]));
      ASSERT_NEAR(ew[static_cast<size_t>(k)], elbow[static_cast<size_t>(k)], 1e-15);
      ASSERT_NEAR(ew[static_cast<size_t>(k) + 3], wr[static_cast<size_t>(k)], 1e-15);
    }
    // The heights the goal rule uses are these.
    ASSERT_NEAR(d->xpos[3 * forearm + 2], UR5Reacher::elbow_height(b), 1e-12);
    ASSERT_NEAR(d->site_xpos[3 * wrist + 2], UR5Reacher::wrist_height(b, c), 1e-12);
    if (n == 0) {  // q = 0: the arm lies along +x at shoulder height; wrist at x = 0.81725
      EXPECT_NEAR(d->site_xpos[3 * wrist + 0], 0.81725, 1e-6);
      EXPECT_NEAR(d->site_xpos[3 * wrist + 2], 0.089159, 1e-6);
    }
  }
  std::printf("UR5Reacher FK: max |MuJoCo - closed form| over 200 poses (forearm origin, wrist) = %.3g m\n",
              max_err);
  // MuJoCo normalises the MJCF quaternion (0.707107, 0, 0.707107, 0) to exactly +90 deg about y.
  EXPECT_LT(max_err, 1e-12);
  // A positive lift lowers the arm.
  d->qpos[0] = 0.0;
  d->qpos[1] = 0.3;
  d->qpos[2] = 0.0;
  mj_kinematics(m, d);
  EXPECT_LT(d->site_xpos[3 * wrist + 2], 0.089159);
  mj_deleteData(d);
}

TEST(UR5Reacher, ModelOptionsJointsAndActuatorsAreTheReferences) {
  UR5Reacher t;
  const mjModel* m = t.model();
  EXPECT_EQ(m->nq, 3);
  EXPECT_EQ(m->nv, 3);
  EXPECT_EQ(m->nu, 3);
  EXPECT_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_EQ(m->opt.impratio, 5.0);
  EXPECT_EQ(m->opt.tolerance, 1e-10);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_DOUBLE_EQ(t.spec().dt, 0.03);
  EXPECT_EQ(t.spec().max_episode_steps, 600);
  const double masses[] = {4.0, 3.7, 8.393, 2.275};
  for (int b = 1; b <= 4; ++b) EXPECT_DOUBLE_EQ(m->body_mass[b], masses[b - 1]) << b;
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(m->dof_damping[j], 10.0);
    EXPECT_EQ(m->jnt_limited[j], 0);
    EXPECT_EQ(m->actuator_gainprm[j * mjNGAIN], 10.0);
    EXPECT_EQ(m->actuator_biasprm[j * mjNBIAS + 2], -10.0);
    EXPECT_EQ(m->actuator_forcerange[2 * j + 1], 150.0);
  }
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_condim[g], 4) << g;
    EXPECT_EQ(m->geom_solref[g * mjNREF], 0.01) << g;
    EXPECT_EQ(m->geom_solimp[g * mjNIMP], 0.99) << g;
  }
  EXPECT_EQ(t.spec().action.low, (std::vector<float>{-3.15f, -5.0f, -3.15f}));
  EXPECT_EQ(t.spec().action.high, (std::vector<float>{3.15f, 5.0f, 3.15f}));
  EXPECT_EQ(t.spec().subgoal.names(),
            (std::vector<std::string>{"q1_shoulder_pan", "q2_shoulder_lift", "q3_elbow", "qd1_shoulder_pan",
                                      "qd2_shoulder_lift", "qd3_elbow"}));
  EXPECT_NEAR(t.spec().subgoal_thresholds[0], 0.174532925, 1e-9);
  EXPECT_EQ(t.spec().subgoal_thresholds[5], 2.0);
}

TEST(UR5Reacher, ControlIsClampedToTheCtrlRangeAndTheServoForceIsAffine) {
  UR5Reacher a, b;
  a.reset(4);
  b.reset(4);
  for (int n = 0; n < 20; ++n) {
    a.step(std::vector<float>{10.0f, -10.0f, 10.0f});
    b.step(std::vector<float>{3.15f, -5.0f, 3.15f});
    ASSERT_EQ(a.get_state(), b.get_state()) << n;
  }
  EXPECT_EQ(a.data()->ctrl[1], -5.0);
  // force = clamp(10 ctrl - 10 qd, -150, 150), at the state the last substep started from (Euler).
  mjData* d = mj_makeData(a.model());
  mj_copyData(d, a.model(), a.data());
  mj_forward(a.model(), d);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(d->actuator_force[j], std::clamp(10.0 * d->ctrl[j] - 10.0 * d->qvel[j], -150.0, 150.0),
                1e-12);
  mj_deleteData(d);
}

TEST(UR5Reacher, ResetDrawsAReachableGoalThenTheStartPoseAndStepsOnceWithTheLeftoverControl) {
  UR5Reacher t;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    t.reset(seed);
    const auto g = t.desired_goal();
    ASSERT_GT(std::abs(g[0]), static_cast<float>(kPi / 4.0));
    ASSERT_LE(g[1], 0.0f);
    ASSERT_GE(g[1], static_cast<float>(-kPi / 4.0));
    ASSERT_LE(std::abs(g[2]), static_cast<float>(kPi / 4.0));
    ASSERT_GT(UR5Reacher::wrist_height(g[1], g[2]), 0.15 - 1e-6);
    ASSERT_LE(std::abs(t.data()->qpos[0]), kPi / 8.0 + 0.01);
    ASSERT_EQ(t.data()->ncon, 0) << "the start pose touches nothing";
  }
  // The start pose plus one mj_step: replayed on a fresh mjData, bit for bit.
  UR5Reacher u;
  u.reset(8);
  Rng rng(8);
  for (;;) {  // the goal's draws come first
    const double g0 = rng.uniform(-kPi, kPi), g1 = rng.uniform(-kPi / 4.0, 0.0),
                 g2 = rng.uniform(-kPi / 4.0, kPi / 4.0);
    if (std::abs(g0) > kPi / 4.0 && UR5Reacher::elbow_height(g1) > 0.05 &&
        UR5Reacher::wrist_height(g1, g2) > 0.15) {
      EXPECT_EQ(u.desired_goal()[0], static_cast<float>(g0));
      break;
    }
  }
  mjData* d = mj_makeData(u.model());
  d->qpos[0] = rng.uniform(-kPi / 8.0, kPi / 8.0);
  d->qpos[1] = 3.22757851e-3;
  d->qpos[2] = -1.27944547e-1;
  mj_step(u.model(), d);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(u.data()->qpos[i], d->qpos[i]);
    EXPECT_EQ(u.data()->qvel[i], d->qvel[i]);
  }
  mj_deleteData(d);
  // After a step with a control, the next reset's one mj_step uses it (not zeroed).
  u.step(std::vector<float>{3.0f, 0.0f, 0.0f});
  u.reset(8);
  EXPECT_EQ(u.data()->ctrl[0], 3.0);
  UR5Reacher fresh;
  fresh.reset(8);
  EXPECT_GT(u.data()->qvel[0], fresh.data()->qvel[0]);
  // reset_keeps_control = false: zero control in that step, so the same seed gives the same state.
  UR5Reacher z(-1, false);
  z.step(std::vector<float>{3.0f, 0.0f, 0.0f});
  z.reset(8);
  EXPECT_EQ(z.data()->ctrl[0], 0.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(z.data()->qpos[i], fresh.data()->qpos[i]);
    EXPECT_EQ(z.data()->qvel[i], fresh.data()->qvel[i]);
  }
}

TEST(UR5Reacher, AGravityCompensatedJointSpaceControllerReachesSampledGoals) {
  auto env = make_goal_task("UR5Reacher");
  auto& t = dynamic_cast<UR5Reacher&>(*env);
  int reached = 0;
  for (uint64_t seed = 0; seed < 5; ++seed) {
    t.reset(seed);
    GoalStep r;
    int n = 0;
    do {
      // Velocity servo: force = 10 (ctrl - qd). ctrl = 2 (goal - bound(q)) + gravity / 10 holds the goal.
      std::vector<float> a(3);
      for (int i = 0; i < 3; ++i) {
        const double err = t.desired_goal()[static_cast<size_t>(i)] - UR5Reacher::bound(t.data()->qpos[i]);
        a[static_cast<size_t>(i)] = static_cast<float>(2.0 * err + t.data()->qfrc_bias[i] / 10.0);
      }
      r = t.step(a);
      ++n;
    } while (!r.terminated && !r.truncated);
    std::printf("UR5Reacher seed %d: %s after %d steps\n", static_cast<int>(seed),
                r.success ? "reached" : "missed", n);
    EXPECT_TRUE(r.success) << seed;
    EXPECT_EQ(r.reward, r.success ? 0.0 : -1.0);
    reached += r.success ? 1 : 0;
  }
  EXPECT_EQ(reached, 5);
}

TEST(UR5Reacher, RendersTheArmWithGoalAndSubgoalMarkersWithoutTouchingTheState) {
  UR5Reacher t;
  t.reset(1);
  t.step(std::vector<float>{1.0f, -1.0f, 0.5f});
  const auto before = t.get_state();
  Frame plain, marked;
  if (!t.render(96, 72, {}, plain)) GTEST_SKIP() << "built without OSMesa";
  const std::vector<std::vector<float>> subgoals = {{0.5f, -0.5f, 0.3f, 0, 0, 0}};
  ASSERT_TRUE(t.render(96, 72, subgoals, marked));
  EXPECT_EQ(marked.width, 96);
  EXPECT_EQ(marked.height, 72);
  ASSERT_EQ(marked.rgb.size(), 96u * 72u * 3u);
  EXPECT_NE(std::count(plain.rgb.begin(), plain.rgb.end(), plain.rgb[0]),
            static_cast<std::ptrdiff_t>(plain.rgb.size()));
  EXPECT_NE(plain.rgb, marked.rgb);  // the subgoal's markers show
  EXPECT_EQ(t.get_state(), before);
  // The step after a picture is the step without one.
  UR5Reacher u;
  u.set_state(before);
  t.step(std::vector<float>{0.3f, 0.3f, 0.3f});
  u.step(std::vector<float>{0.3f, 0.3f, 0.3f});
  EXPECT_EQ(t.get_state(), u.get_state());
}

TEST(UR5Reacher, StateRoundTripIsExactAndBadInputThrows) {
  UR5Reacher a, b;
  a.reset(2);
  for (int i = 0; i < 30; ++i) a.step(std::vector<float>{1.0f, -2.0f, 0.5f});
  b.set_state(a.get_state());
  for (int i = 0; i < 50; ++i) {
    a.step(std::vector<float>{-1.0f, 2.0f * std::sin(0.1f * static_cast<float>(i)), 1.0f});
    b.step(std::vector<float>{-1.0f, 2.0f * std::sin(0.1f * static_cast<float>(i)), 1.0f});
    ASSERT_EQ(a.get_state(), b.get_state()) << i;
  }
  std::vector<float> fa(6), fb(6);
  a.project_subgoal(fa);
  b.project_subgoal(fb);
  EXPECT_EQ(fa, fb);
  EXPECT_THROW(a.step(std::vector<float>{0.0f, std::nanf(""), 0.0f}), EnvError);
  EXPECT_THROW(a.step(std::vector<float>{0.0f}), EnvError);
  EXPECT_THROW(a.set_state(std::vector<double>(5, 0.0)), EnvError);
  EXPECT_THROW(a.set_desired_goal(std::vector<float>{7.0f, 0.0f, 0.0f}), UsageError);
  EXPECT_EQ(UR5Reacher::bound(-7.0), -(7.0 - 2.0 * kPi));
  EXPECT_EQ(UR5Reacher::bound(7.0), 7.0 - 2.0 * kPi);
  EXPECT_EQ(UR5Reacher::bound(-1.0), -1.0);
  auto env = make_env("UR5Reacher");
  EXPECT_EQ(env->spec().observation.dim(), 9u);
  EXPECT_EQ(env->spec().action.dim(), 3u);
}

}  // namespace
}  // namespace finerl::goal
