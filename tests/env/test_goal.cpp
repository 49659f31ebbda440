// Goal tasks: the goal-task interface (layouts, achievement tests, bad input) and Drawbridge's dynamics against
// an independent replay of the reference step written from its definition (docs/envs-goal.md), bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "finerl/core/error.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/goal/drawbridge.hpp"
#include "finerl/env/goal/flat_goal_env.hpp"
#include "finerl/env/goal/tasks.hpp"

namespace finerl::goal {
namespace {

TEST(GoalLayout, SortsKeysAndFindsThemByName) {
  const KeyedLayout l = KeyedLayout::sorted({{"velocity", 2}, {"ang_vel", 1}, {"position", 2}});
  ASSERT_EQ(l.names(), (std::vector<std::string>{"ang_vel", "position", "velocity"}));
  EXPECT_EQ(l.find("position", "subgoal").offset, 1);
  EXPECT_EQ(l.find("velocity", "subgoal").offset, 3);
  EXPECT_EQ(l.dim(), 5);
  try {
    l.find("speed", "subgoal");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "unknown subgoal key 'speed'; the keys are: ang_vel, position, velocity");
  }
}

TEST(GoalLayout, AchievementIsEuclideanPerKeyStrictForSubgoals) {
  const KeyedLayout l = KeyedLayout::sorted({{"position", 2}, {"velocity", 1}});
  const std::vector<float> a = {0.0f, 0.0f, 0.0f}, b = {0.3f, 0.4f, 0.1f};  // |dpos| = 0.5, |dvel| = 0.1
  const double d03 = 0.3f,
               d04 = 0.4f;  // the distance in double of the float differences, as the test computes it
  const std::vector<double> at = {std::sqrt(d03 * d03 + d04 * d04), 0.2};
  EXPECT_FALSE(keys_within(l, a, b, at));  // strict: equal distance fails
  EXPECT_TRUE(keys_within_or_on(l, a, b, at));
  EXPECT_TRUE(keys_within(l, a, b, std::vector<double>{0.51, 0.2}));
  EXPECT_FALSE(keys_within(l, a, b, std::vector<double>{0.51, 0.1}));  // every key must pass
  EXPECT_FALSE(keys_within(l, a, b, std::vector<double>{0.49, 1.0}));  // a box of 0.49 per dim would pass
}

TEST(GoalLayout, BadThresholdsAndGoalsNameTheField) {
  const Drawbridge t;
  auto config_error = [](auto f) {
    try {
      f();
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(config_error([&] {
              check_thresholds(t.spec().subgoal, std::vector<double>{0.1, 0.2}, "hrl.eps");
            }),
            "hrl.eps has 2 values: must have one per key (3: sails_unfurled, ship_pos, ship_vel)");
  EXPECT_EQ(config_error([&] {
              check_thresholds(t.spec().subgoal, std::vector<double>{0.1, -0.2, 1}, "hrl.eps");
            }),
            "hrl.eps[1] (ship_pos) = -0.2 is out of range: must be > 0");
  check_thresholds(t.spec().subgoal, t.spec().subgoal_thresholds, "defaults");
  Drawbridge u;
  try {
    u.set_desired_goal(std::vector<float>{1.5f});
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "Drawbridge desired goal key 'ship_pos' = 1.5 is outside the goal space [-1, 1]");
  }
  EXPECT_THROW(make_goal_task("Drawbridge", {.time_divisor = 3}), ConfigError);
  EXPECT_THROW(make_goal_task("Drawbrige"), UsageError);
  EXPECT_THROW(u.step(std::vector<float>{std::nanf("")}), EnvError);
}

// The reference step, written again from its definition, in the same double arithmetic.
struct ReferenceShip {
  double p = 0, v = 0, s = 0;
  int k = 0;
  // Returns true on success.
  bool step(double a) {
    s = std::min(std::max(s + 0.03 * a, 0.0), 1.0);
    p = std::min(std::max(p + v, 0.0), 10.0);
    v = std::min(std::max(v + 0.0001 * s, -0.03), 0.03);
    const double angle = -std::min(std::max(k - 500, 0) * 0.4, 90.0);
    if (angle > -25.0 && p > 4.3 && v > 0.0) v = -0.1 * v;
    const bool success = std::abs((2.0 * p / 10.0 - 1.0) - (2.0 * 9.0 / 10.0 - 1.0)) <= 0.1;
    ++k;
    return success;
  }
};

TEST(Drawbridge, FullSailCrashesAtTheClosedBridgeAndSucceedsAfterItOpens) {
  Drawbridge t;
  t.reset(123);
  ReferenceShip ref;
  EXPECT_EQ(t.observation()[0], -1.0f);  // bridge_phase at k = 0
  int crash_step = -1, success_step = -1;
  for (int n = 1; n <= 1000 && success_step < 0; ++n) {
    const double v_before = ref.v;
    const bool ref_success = ref.step(1.0);
    const GoalStep r = t.step(std::vector<float>{1.0f});
    ASSERT_EQ(t.position(), ref.p) << "step " << n;  // bit for bit
    ASSERT_EQ(t.velocity(), ref.v) << "step " << n;
    ASSERT_EQ(t.sails(), ref.s) << "step " << n;
    ASSERT_EQ(r.success, ref_success) << "step " << n;
    ASSERT_EQ(r.reward, ref_success ? 0.0 : -1.0);
    // The observation shows the step counter before this step's increment: it lags one step.
    ASSERT_EQ(t.observation()[0], static_cast<float>(2.0 * (n - 1) / 1000.0 - 1.0)) << "step " << n;
    ASSERT_EQ(t.observation()[2], static_cast<float>(2.0 * ref.p / 10.0 - 1.0));
    ASSERT_EQ(t.observation()[3], static_cast<float>(ref.v / 0.03));
    if (crash_step < 0 && ref.v < 0 && v_before > 0) crash_step = n;
    if (r.success) success_step = n;
    if (n == 34) {
      EXPECT_EQ(t.sails(), 1.0);  // 0.03 x 33 = 0.99 < 1; the 34th unfurl clips at 1
    }
    if (n == 33) {
      EXPECT_LT(t.sails(), 1.0);
    }
  }
  // By hand: with the sails out from step 34 the ship passes 4.3 m long before the bridge starts to open (step 500),
  // so it crashes (v -> -0.1 v) while the bridge is closed (it is open, angle <= -25 deg, from k = 563), and reaches
  // 8.5 m (normalised 0.7, |0.7 - 0.8| <= 0.1) only after that.
  ASSERT_GT(crash_step, 0);
  EXPECT_LE(crash_step, 563);
  ASSERT_GT(success_step, 563);
  EXPECT_LT(success_step, 1000);
  EXPECT_GE(t.position(), 8.5 - 1e-12);
  EXPECT_GT(Drawbridge::bridge_angle(562), -25.0);  // closed at 562 (-24.8 deg) ...
  EXPECT_LE(Drawbridge::bridge_angle(563), -25.0);  // ... open at 563
}

TEST(Drawbridge, StateRoundTripIsExact) {
  Drawbridge a, b;
  a.reset(0);
  for (int i = 0; i < 300; ++i) a.step(std::vector<float>{i % 3 == 0 ? -0.5f : 1.0f});
  b.set_state(a.get_state());
  for (int i = 0; i < 300; ++i) {
    const auto ra = a.step(std::vector<float>{0.7f});
    const auto rb = b.step(std::vector<float>{0.7f});
    ASSERT_EQ(ra.reward, rb.reward);
    ASSERT_EQ(a.get_state(), b.get_state());
  }
  std::vector<float> fa(3), fb(3);
  a.project_subgoal(fa);
  b.project_subgoal(fb);
  EXPECT_EQ(fa, fb);
  EXPECT_EQ(fa[1], a.observation()[2]);  // ship_pos
}

TEST(Drawbridge, AsAFlatEnvObservesGoalThenObservationAndReportsSuccess) {
  auto env = make_env("Drawbridge");
  EXPECT_EQ(env->spec().observation.dim(), 5u);
  const auto o = env->reset(1);
  EXPECT_FLOAT_EQ(o[0], 0.8f);  // desired ship_pos (9 m)
  EXPECT_EQ(o[1], -1.0f);       // bridge_phase
  // Doing nothing never reaches the goal: -1 per step, truncated by the 1000-step limit.
  double ret = 0;
  int n = 0;
  StepResult r;
  do {
    r = env->step(std::vector<float>{-1.0f});
    ret += r.reward;
    ++n;
  } while (!r.terminated && !r.truncated);
  EXPECT_EQ(n, 1000);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(ret, -1000.0);
  bool has_success = false;
  for (const auto& term : env->info()) has_success = has_success || term.name == "success";
  EXPECT_TRUE(has_success);
  // Full sail: success is a terminal step with reward 0 and info success = 1.
  env->reset(2);
  do r = env->step(std::vector<float>{1.0f});
  while (!r.terminated && !r.truncated);
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(r.reward, 0.0);
  EXPECT_EQ(env->info()[0].value, 1.0);
}

// The picture shows the goal flag (green) and, when given, each subgoal as an orange ghost ship at its position.
TEST(Drawbridge, RendersTheGoalAndSubgoals) {
  Drawbridge t;
  t.reset(0);
  Frame plain, with_subgoal;
  ASSERT_TRUE(t.render(400, 160, {}, plain));
  ASSERT_EQ(plain.rgb.size(), 400u * 160 * 3);
  auto count = [](const Frame& f, auto pred) {
    int n = 0;
    for (size_t i = 0; i < f.rgb.size(); i += 3) n += pred(f.rgb[i], f.rgb[i + 1], f.rgb[i + 2]) ? 1 : 0;
    return n;
  };
  auto flag_green = [](int r, int g, int b) { return g > 150 && r < 90 && b < 90; };
  auto orange = [](int r, int g, int b) { return r > 200 && g > 100 && g < 220 && b < 150; };
  EXPECT_GT(count(plain, flag_green), 50);
  EXPECT_EQ(count(plain, orange), 0);
  const std::vector<std::vector<float>> subgoals = {{1.0f, 0.0f, 0.5f}};  // full sails at 5 m
  ASSERT_TRUE(t.render(400, 160, subgoals, with_subgoal));
  EXPECT_GT(count(with_subgoal, orange), 50);
  EXPECT_THROW(t.render(4, 4, {}, plain), UsageError);
}

// Every goal task draws itself headless, and a subgoal changes the picture.
TEST(GoalTasks, EveryTaskRendersItsGoalAndSubgoals) {
  for (const auto& entry : goal_task_registry()) {
    SCOPED_TRACE(entry.name);
    auto task = entry.make({});
    task->reset(3);
    for (int i = 0; i < 5; ++i) task->step(std::vector<float>(task->spec().action.dim(), 0.0f));
    Frame plain, marked;
    ASSERT_TRUE(task->render(320, 240, {}, plain));
    ASSERT_EQ(plain.rgb.size(), 320u * 240 * 3);
    // A subgoal away from the current state: the middle of the subgoal space.
    const Box& sb = task->spec().subgoal_bounds;
    std::vector<float> sg(sb.dim());
    for (size_t k = 0; k < sg.size(); ++k)
      sg[k] = 0.5f * (sb.low[k] + sb.high[k]) + 0.25f * (sb.high[k] - sb.low[k]);
    const std::vector<std::vector<float>> subgoals = {sg};
    ASSERT_TRUE(task->render(320, 240, subgoals, marked));
    EXPECT_NE(plain.rgb, marked.rgb);
  }
}

}  // namespace
}  // namespace finerl::goal
