// Platforms (Box2D): the layout, the trigger and the platforms' laws, a scripted solution through the whole task,
// contacts and velocity limits, determinism and the exact state round trip (docs/envs-goal.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/goal/platforms.hpp"
#include "finerl/env/goal/tasks.hpp"

namespace finerl::goal {
namespace {

constexpr double kDt = 1.0 / 60.0;
// Observation offsets (sorted keys): ang_vel 0, platform0 1-4, platform1 5-8, position 9-10, velocity 11-12.
constexpr size_t kP0Y = 2, kP0Vy = 4, kP1Y = 6, kP1Vy = 8, kX = 9, kY = 10, kVx = 11, kVy = 12;

GoalStep push(Platforms& t, float a) {
  return t.step(std::vector<float>{a});
}

// The task solved by hand, as a state machine on the observation: wait until platform 0's phase is such that
// the ball, rolling right at full force, crosses the trigger when platform 0 passes its middle going down (then
// platform 1 reaches its bottom, 94 steps later, just as platform 0 reaches its top); roll onto platform 0 at its
// bottom and hold x = 0.7 on it; when both platforms are level at y = -0.1, move onto platform 1 and hold x = 0.25;
// once it is at the top, roll left to the goal.
struct ScriptedPolicy {
  enum Phase { Wait, ToPit, Ride0, ToLift1, Ride1, ToGoal } phase = Wait;
  static float hold(double target, double x, double vx) {
    return static_cast<float>(std::clamp(12.0 * (target - x) - 2.0 * vx, -1.0, 1.0));
  }
  float act(std::span<const float> o, std::span<const float> goal) {
    const double x = o[kX], vx = o[kVx], y0 = o[kP0Y], y1 = o[kP1Y];
    // Platform 0's phase 3 t - 0.8 pi, from its centre height -0.4 + 0.25 sin and its velocity 0.75 cos.
    const double phase0 = std::atan2((y0 + 0.4) / 0.25, o[kP0Vy] / 0.75);
    switch (phase) {
      case Wait:
        if (phase0 > 0.85 && phase0 < 1.2) phase = ToPit;
        return 0.0f;
      case ToPit:
        if (x > 0.6) phase = Ride0;
        return 1.0f;
      case Ride0:
        if (y1 < -0.12 && std::abs(y0 - y1) < 0.01) phase = ToLift1;
        return hold(0.7, x, vx);
      case ToLift1:
        if (x < 0.35) phase = Ride1;
        return hold(0.25, x, vx);
      case Ride1:
        if (y1 > 0.345) phase = ToGoal;
        return hold(0.25, x, vx);
      case ToGoal:
        return hold(goal[0], x, vx);
    }
    return 0.0f;
  }
};

TEST(Platforms, LayoutGoalsAndThresholdsAreTheReferences) {
  const Platforms t;
  const GoalTaskSpec& s = t.spec();
  EXPECT_EQ(s.id, "Platforms");
  EXPECT_EQ(s.observation.names(),
            (std::vector<std::string>{"ang_vel", "platform0", "platform1", "position", "velocity"}));
  EXPECT_EQ(s.observation.dim(), 13);
  EXPECT_EQ(s.observation.find("position", "obs").offset, static_cast<int>(kX));
  EXPECT_EQ(s.goal.names(), (std::vector<std::string>{"position"}));
  EXPECT_EQ(s.subgoal.names(), (std::vector<std::string>{"position", "velocity"}));
  EXPECT_EQ(s.subgoal_thresholds, (std::vector<double>{0.05, 0.2}));
  EXPECT_EQ(s.goal_thresholds, (std::vector<double>{0.05}));
  EXPECT_EQ(s.partial_observation, s.observation.names());
  EXPECT_EQ(partial_observation_dim(s), 13);
  EXPECT_EQ(s.max_episode_steps, 500);
  EXPECT_DOUBLE_EQ(s.dt, kDt);
  EXPECT_TRUE(std::isinf(s.observation_bounds.high[kP0Vy]));  // platform velocities are unbounded, as there
  EXPECT_EQ(s.observation_bounds.high[kVx], 1.0f);
  check_thresholds(s.subgoal, s.subgoal_thresholds, "defaults");
  EXPECT_NEAR(Platforms::trigger_duration(), 188.4956, 1e-4);
  EXPECT_DOUBLE_EQ(Platforms::max_angular_velocity(), 20.0);
  EXPECT_EQ(make_goal_task("Platforms-v1")->spec().id, "Platforms");
  EXPECT_EQ(make_goal_task("PlatformsFixed")->spec().id, "PlatformsFixed");
  EXPECT_THROW(make_goal_task("Platforms", {.time_divisor = 2}), ConfigError);
}

TEST(Platforms, ResetDrawsTheGoalFromTheSeedAndStartsTheBallOnTheGround) {
  Platforms t;
  std::vector<float> xs;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    t.reset(seed);
    const auto g = t.desired_goal();
    EXPECT_GE(g[0], -0.6f);
    EXPECT_LE(g[0], -0.4f);
    EXPECT_FLOAT_EQ(g[1], 0.45f);  // the upper level (0.4) + the goal radius
    xs.push_back(g[0]);
  }
  EXPECT_GT(*std::max_element(xs.begin(), xs.end()) - *std::min_element(xs.begin(), xs.end()), 0.15f);
  t.reset(7);
  const float g7 = t.desired_goal()[0];
  t.reset(8);
  t.reset(7);
  EXPECT_EQ(t.desired_goal()[0], g7);
  const auto o = t.observation();
  EXPECT_FLOAT_EQ(o[kX], -0.8f);
  EXPECT_FLOAT_EQ(o[kY], -0.55f);
  EXPECT_EQ(o[kVx], 0.0f);
  EXPECT_EQ(o[0], 0.0f);
  // Platforms at their t = 0 pose; platform 1 at the top, level with the upper level (its top surface at 0.4).
  EXPECT_FLOAT_EQ(o[kP0Y], static_cast<float>(Platforms::platform0_y(0.0)));
  EXPECT_FLOAT_EQ(o[kP0Vy], static_cast<float>(Platforms::platform0_vy(0.0)));
  EXPECT_FLOAT_EQ(o[kP1Y], 0.35f);
  EXPECT_EQ(o[kP1Vy], 0.0f);
  EXPECT_FALSE(t.trigger_active());
  std::vector<float> f(4);
  t.project_subgoal(f);
  EXPECT_EQ(f, (std::vector<float>{o[kX], o[kY], o[kVx], o[kVy]}));
  EXPECT_EQ(std::vector<float>(t.achieved_goal().begin(), t.achieved_goal().end()),
            (std::vector<float>{o[kX], o[kY]}));
}

// Box2D moves a kinematic body by v dt inside its step, after the laws were imposed: the observed centre after
// step k is law(k - 1) + v(k - 1) dt, in float.
TEST(Platforms, TheTriggerStartsPlatformOneWhosePathFollowsItsLaw) {
  for (bool fixed : {false, true}) {
    SCOPED_TRACE(fixed ? "PlatformsFixed" : "Platforms");
    Platforms t(-1, fixed);
    t.reset(3);
    int fired = -1;
    for (int n = 1; n <= 480; ++n) {
      const double t_prev = static_cast<double>(n - 1) * kDt;
      const double tau_prev = t.trigger_time();
      const bool active_prev = t.trigger_active();
      const bool ball_on_ground = t.ball().x < 0.4;
      push(t, ball_on_ground && fired < 0 ? 1.0f : (ball_on_ground ? -1.0f : 0.0f));
      const auto o = t.observation();
      const double vy0 = Platforms::platform0_vy(t_prev);
      ASSERT_NEAR(o[kP0Y], Platforms::platform0_y(t_prev) + vy0 * kDt, 2e-6) << "step " << n;
      ASSERT_NEAR(o[kP0Vy], vy0, 1e-6);
      const double vy1 = Platforms::platform1_vy(tau_prev, active_prev, fixed);
      ASSERT_NEAR(o[kP1Y], Platforms::platform1_y(tau_prev) + vy1 * kDt, 2e-6) << "step " << n;
      ASSERT_NEAR(o[kP1Vy], vy1, 1e-6);
      if (fired < 0) {
        ASSERT_FLOAT_EQ(o[kP1Y], 0.35f) << "platform 1 moved before the trigger, step " << n;
        if (t.trigger_active()) {
          fired = n;
          EXPECT_GT(o[kX], -0.05f);  // the ball's centre entered the zone (-0.05, 0.05) x (-0.6, -0.5)
          EXPECT_LT(o[kX], 0.05f);
          EXPECT_EQ(t.trigger_time(), 0.0);
        }
      } else if (n - fired <= 188) {
        ASSERT_TRUE(t.trigger_active()) << "step " << n;
        ASSERT_EQ(t.trigger_time(), n - fired);
      }
      if (fired > 0 && n - fired == 94) {  // half a cycle of cos(2 tau dt): the bottom, top surface at -0.1
        EXPECT_NEAR(o[kP1Y], -0.15f, 1e-3);
        EXPECT_LT(std::abs(o[kP1Vy]), 0.04f);  // the bottom is at tau = 94.25
      }
      if (fired > 0 && n - fired == 47) {                     // a quarter cycle: the fastest, 0.25 omega
        EXPECT_NEAR(o[kP1Vy], fixed ? -0.5f : -0.75f, 2e-3);  // the reference's quirk: omega1 = 3, not 2
      }
    }
    ASSERT_GT(fired, 0);
    // 189 steps after firing the trigger turns off with platform 1 back at the top (and the ball, sent back left of
    // the zone, does not fire it again).
    EXPECT_FALSE(t.trigger_active());
    EXPECT_EQ(t.trigger_time(), 189.0);
    EXPECT_NEAR(t.observation()[kP1Y], 0.35f, 1e-4);
    EXPECT_EQ(t.observation()[kP1Vy], 0.0f);
  }
}

// A ball parked on the trigger: it expires after 189 steps (tau >= 188.5) and fires again in the same update.
TEST(Platforms, ATriggerThatExpiresUnderTheBallFiresAgainAtOnce) {
  Platforms t;
  t.reset(0);
  int fired = -1, refired = -1;
  for (int n = 1; n <= 450 && refired < 0; ++n) {
    const auto o = t.observation();
    push(t, ScriptedPolicy::hold(0.0, o[kX], o[kVx]));
    if (fired < 0 && t.trigger_active()) fired = n;
    if (fired > 0 && n > fired && t.trigger_time() == 0.0) refired = n;
    if (fired > 0) {
      ASSERT_TRUE(t.trigger_active()) << "step " << n;
    }
  }
  ASSERT_GT(fired, 0);
  EXPECT_EQ(refired - fired, 189);
  EXPECT_LT(std::abs(t.ball().x), 0.05);
}

TEST(Platforms, AScriptedPolicyRidesBothPlatformsToTheGoal) {
  for (bool fixed : {false, true}) {
    for (uint64_t seed = 0; seed < 4; ++seed) {
      SCOPED_TRACE((fixed ? "PlatformsFixed seed " : "Platforms seed ") + std::to_string(seed));
      Platforms t(-1, fixed);
      t.reset(seed);
      ScriptedPolicy pi;
      GoalStep r;
      int n = 0;
      double max_y_ride0 = -1.0;
      do {
        r = push(t, pi.act(t.observation(), t.desired_goal()));
        ++n;
        if (pi.phase == ScriptedPolicy::Ride0) max_y_ride0 = std::max<double>(max_y_ride0, t.ball().y);
        if (!r.success) {
          ASSERT_EQ(r.reward, -1.0);
        }
      } while (!r.terminated && !r.truncated);
      ASSERT_TRUE(r.success) << "phase " << pi.phase << " after " << n << " steps";
      EXPECT_TRUE(r.terminated);
      EXPECT_EQ(r.reward, 0.0);
      EXPECT_EQ(pi.phase, ScriptedPolicy::ToGoal);
      EXPECT_LT(n, 400);
      EXPECT_GT(max_y_ride0, -0.1);  // the ball rode platform 0 up to the level of platform 1's bottom
      const auto o = t.observation();
      const auto g = t.desired_goal();
      EXPECT_LE(std::hypot(o[kX] - g[0], o[kY] - g[1]), 0.05f);
      EXPECT_GT(o[kY], 0.4f);  // on the upper level
    }
  }
}

TEST(Platforms, TheBallRestsOnTheGroundAndItsVelocitiesStayClipped) {
  Platforms t;
  t.reset(0);
  for (int n = 0; n < 120; ++n) push(t, 0.0f);
  // At rest: ground top -0.6 + the polygon skin 0.01 + the radius 0.05 - Box2D's linear slop 0.005; the reference's
  // starting height -0.55 is within the slop of it.
  EXPECT_NEAR(t.ball().y, -0.545, 5e-4);
  EXPECT_NEAR(t.ball().y, -0.55, 0.0055);
  EXPECT_NEAR(t.ball().x, -0.8, 1e-6);
  EXPECT_EQ(t.ball().vx, 0.0);
  // Random pushes, full force for long stretches: no velocity component beyond 0.9 and no spin beyond 19.9 after
  // any step, the ball stays inside the walls, and every observation is inside the declared bounds.
  Rng rng(11);
  const Box& bounds = t.spec().observation_bounds;
  double max_v = 0.0, max_w = 0.0;
  for (uint64_t ep = 0; ep < 6; ++ep) {
    t.reset(ep);
    float a = 1.0f;
    for (int n = 0; n < 500; ++n) {
      if (n % 40 == 0) a = rng.bernoulli(0.5) ? 1.0f : static_cast<float>(rng.uniform(-1.0, 1.0));
      push(t, a);
      const auto b = t.ball();
      ASSERT_LE(std::abs(b.vx), 0.9f) << "step " << n;
      ASSERT_LE(std::abs(b.vy), 0.9f) << "step " << n;
      ASSERT_LE(std::abs(b.w), 19.9f) << "step " << n;
      ASSERT_GT(b.x, -1.0 + 0.04);
      ASSERT_LT(b.x, 1.0 - 0.04);
      ASSERT_GT(b.y, -1.0);
      ASSERT_TRUE(bounds.contains(t.observation())) << "step " << n;
      max_v = std::max({max_v, std::abs(b.vx), std::abs(b.vy)});
      max_w = std::max(max_w, std::abs(b.w));
    }
  }
  EXPECT_FLOAT_EQ(static_cast<float>(max_v), 0.9f);  // the clip bound is reached
  EXPECT_FLOAT_EQ(static_cast<float>(max_w), 19.9f);
}

std::vector<float> random_actions(uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<float> a(static_cast<size_t>(n));
  for (auto& x : a) x = static_cast<float>(rng.uniform(-1.0, 1.0));
  return a;
}

TEST(Platforms, EpisodesAreDeterminedByTheSeedAndTheActions) {
  const auto actions = random_actions(5, 500);
  Platforms a, b;
  // b plays another episode first: the world is rebuilt at reset, so nothing of it carries over.
  b.reset(99);
  for (int n = 0; n < 300; ++n) push(b, 1.0f);
  a.reset(4);
  b.reset(4);
  for (float x : actions) {
    const auto ra = push(a, x), rb = push(b, x);
    ASSERT_EQ(ra.reward, rb.reward);
    ASSERT_TRUE(std::equal(a.observation().begin(), a.observation().end(), b.observation().begin()));
  }
  EXPECT_EQ(a.get_state(), b.get_state());
}

TEST(Platforms, StateRoundTripContinuesBitForBitThroughContacts) {
  Platforms a;
  a.reset(2);
  ScriptedPolicy pi;
  // Restore in the middle of the ride on platform 0: the ball is in contact, and Box2D's warm-starting impulses
  // matter for the next steps.
  for (int n = 0; n < 170; ++n) push(a, pi.act(a.observation(), a.desired_goal()));
  ASSERT_EQ(pi.phase, ScriptedPolicy::Ride0);
  const std::vector<double> st = a.get_state();
  ASSERT_EQ(st.size(), 20u + 170u);
  Platforms b;
  b.reset(77);
  b.set_state(st);
  EXPECT_TRUE(b.restored_exactly());
  EXPECT_EQ(b.get_state(), st);
  EXPECT_TRUE(std::equal(a.observation().begin(), a.observation().end(), b.observation().begin()));
  EXPECT_TRUE(std::equal(a.desired_goal().begin(), a.desired_goal().end(), b.desired_goal().begin()));
  ScriptedPolicy pb = pi;
  GoalStep ra, rb;
  do {
    ra = push(a, pi.act(a.observation(), a.desired_goal()));
    rb = push(b, pb.act(b.observation(), b.desired_goal()));
    ASSERT_EQ(ra.reward, rb.reward);
    ASSERT_TRUE(std::equal(a.observation().begin(), a.observation().end(), b.observation().begin()))
        << "step " << a.steps();
  } while (!ra.terminated && !ra.truncated);
  EXPECT_TRUE(ra.success);
  EXPECT_EQ(a.get_state(), b.get_state());

  // A state whose bodies do not match its replay (here: edited; in practice a state from another Box2D build)
  // is imposed on the replayed world: bodies exact, the solver's warm start not.
  std::vector<double> edited = st;
  edited[5] += 1e-3;  // ball x
  Platforms c;
  c.set_state(edited);
  EXPECT_FALSE(c.restored_exactly());
  EXPECT_DOUBLE_EQ(c.ball().x, static_cast<float>(edited[5]));
  EXPECT_DOUBLE_EQ(c.ball().y, st[6]);
  EXPECT_EQ(c.trigger_active(), st[3] != 0.0);
  c.reset(0);
  EXPECT_TRUE(c.restored_exactly());
}

TEST(Platforms, BadInputIsRefusedNamingTheTask) {
  Platforms t;
  t.reset(0);
  try {
    push(t, std::nanf(""));
    FAIL();
  } catch (const EnvError& e) {
    EXPECT_STREQ(e.what(), "Platforms: action[0] = .nan is not finite");
  }
  EXPECT_THROW(t.step(std::vector<float>{0.0f, 1.0f}), EnvError);
  EXPECT_EQ(t.steps(), 0);
  try {
    t.set_desired_goal(std::vector<float>{-0.5f, 1.5f});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "Platforms desired goal key 'position'[1] = 1.5 is outside the goal space [-1, 1]");
  }
  t.set_desired_goal(std::vector<float>{-0.25f, 0.45f});
  EXPECT_EQ(t.desired_goal()[0], -0.25f);
  auto st = t.get_state();
  EXPECT_THROW(t.set_state(std::vector<double>(st.begin(), st.end() - 1)), EnvError);  // too short
  st.push_back(0.5);                                                                   // an action too many
  EXPECT_THROW(t.set_state(st), EnvError);
  st.pop_back();
  st[3] = 0.5;  // trigger flag
  EXPECT_THROW(t.set_state(st), EnvError);
  st[3] = 0.0;
  st[0] = std::nan("");
  EXPECT_THROW(t.set_state(st), EnvError);
}

TEST(Platforms, AsAFlatEnvObservesGoalThenObservationAndReportsSuccess) {
  auto env = make_env("Platforms");
  ASSERT_EQ(env->spec().observation.dim(), 15u);
  EXPECT_EQ(env->spec().action.dim(), 1u);
  EXPECT_EQ(env->spec().max_episode_steps, 500);
  const auto o = env->reset(5);
  Platforms task;
  task.reset(5);
  EXPECT_EQ(o[0], task.desired_goal()[0]);
  EXPECT_FLOAT_EQ(o[1], 0.45f);
  EXPECT_FLOAT_EQ(o[2 + kX], -0.8f);
  // Doing nothing: -1 per step, truncated by the 500-step limit.
  StepResult r;
  int n = 0;
  double ret = 0.0;
  do {
    r = env->step(std::vector<float>{0.0f});
    ret += r.reward;
    ++n;
  } while (!r.terminated && !r.truncated);
  EXPECT_EQ(n, 500);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(ret, -500.0);
  // The scripted policy on the flat observation [goal, observation]: a terminal step with reward 0, success 1.
  env->reset(6);
  ScriptedPolicy pi;
  std::vector<float> obs(env->spec().observation.dim());
  auto cur = env->reset(6);
  std::copy(cur.begin(), cur.end(), obs.begin());
  do {
    const std::span<const float> all(obs);
    r = env->step(std::vector<float>{pi.act(all.subspan(2), all.first(2))});
    std::copy(r.obs.begin(), r.obs.end(), obs.begin());
  } while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, 0.0);
  double success = -1.0;
  for (const auto& term : env->info())
    if (term.name == "success") success = term.value;
  EXPECT_EQ(success, 1.0);
  // A checkpointed mid-episode state restores through the flat env too.
  auto other = make_env("Platforms-v1");
  env->reset(8);
  for (int i = 0; i < 60; ++i) env->step(std::vector<float>{1.0f});
  other->set_state(env->get_state());
  const auto ra = env->step(std::vector<float>{0.3f});
  const auto rb = other->step(std::vector<float>{0.3f});
  EXPECT_TRUE(std::equal(ra.obs.begin(), ra.obs.end(), rb.obs.begin()));
}

}  // namespace
}  // namespace finerl::goal
