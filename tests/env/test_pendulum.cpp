// Pendulum-v1: step by step against values computed independently in Python (Gymnasium's step function,
// transcribed below), plus clipping, reward bounds, reset determinism, exact state round trips and the time
// divisor's scaling.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/classic/pendulum.hpp"
#include "finerl/env/env.hpp"

namespace finerl {
namespace {

// Expected values from /usr/bin/python3 (numpy 1.24), Gymnasium's Pendulum-v1 step transcribed:
//
//   import math, numpy as np
//   def angle_normalize(x): return ((x + np.pi) % (2 * np.pi)) - np.pi
//   def run(th, thdot, actions, d=1, g=10.0):
//       m = l = 1.0; dt = 0.05 / d
//       out = []
//       for a in actions:
//           u = float(np.clip(np.float32(a), -2.0, 2.0))
//           cost = angle_normalize(th) ** 2 + 0.1 * thdot ** 2 + 0.001 * (u ** 2)
//           newthdot = thdot + (3 * g / (2 * l) * math.sin(th) + 3.0 / (m * l ** 2) * u) * dt
//           newthdot = float(np.clip(newthdot, -8.0, 8.0))
//           th = th + newthdot * dt; thdot = newthdot
//           obs = np.array([math.cos(th), math.sin(th), thdot], dtype=np.float32)
//           out.append((th, thdot, [float(x) for x in obs], -cost / d))
//       return out
//   A = run(2.0, -0.5, [0.5, -3.0, 2.0, 10.0, -0.7]);  B = run(1.0, 7.9, [2.0, 2.0])
//   C = run(7.0, 0.3, [0.0]) + run(-4.0, -1.0, [-1.25]);  D = run(2.0, -0.5, [0.5, 0.5, 0.5], d=10)
//   print("%.17g, %.17g, {%.9g, %.9g, %.9g}, %.17g" % ...)   # per step
struct Expected {
  double theta, theta_dot;
  float obs[3];
  double reward;
};

void check_steps(int d, double theta0, double theta_dot0, const std::vector<float>& actions,
                 const std::vector<Expected>& expected) {
  Pendulum env(d);
  const std::vector<double> s0{theta0, theta_dot0};
  env.set_state(s0);
  for (size_t i = 0; i < actions.size(); ++i) {
    const float a[1] = {actions[i]};
    const StepResult r = env.step(a);
    const auto s = env.get_state();
    const Expected& e = expected[i];
    SCOPED_TRACE("step " + std::to_string(i));
    EXPECT_NEAR(s[0], e.theta, 1e-12);
    EXPECT_NEAR(s[1], e.theta_dot, 1e-12);
    for (int k = 0; k < 3; ++k) EXPECT_FLOAT_EQ(r.obs[k], e.obs[k]) << k;
    EXPECT_NEAR(r.reward, e.reward, 1e-12);
    EXPECT_FALSE(r.terminated);
    EXPECT_FALSE(r.truncated);  // the bare env has no time limit
    // Reward terms sum to the reward.
    double sum = 0;
    for (const auto& t : env.info()) sum += t.value;
    EXPECT_NEAR(sum, r.reward, 1e-12);
  }
}

TEST(Pendulum, StepsMatchGymnasiumIncludingTorqueClipping) {
  // Actions -3 and 10 are clipped to -2 and 2 (in the dynamics and in the cost).
  check_steps(1, 2.0, -0.5, {0.5f, -3.0f, 2.0f, 10.0f, -0.7f},
              {
                  {2.0128486535059631,
                   0.2569730701192614,
                   {-0.42779541f, 0.903875589f, 0.256973058f},
                   -4.0252500000000007},
                  {2.0445926416918834,
                   0.63487976371840438,
                   {-0.456267685f, 0.88984257f, 0.634879768f},
                   -4.0621632177974201},
                  {2.1247057262054359,
                   1.6022616902710491,
                   {-0.526016057f, 0.850474596f, 1.60226166f},
                   -4.2246663018985071},
                  {2.2517116089461089,
                   2.5401176548134612,
                   {-0.629504442f, 0.776996851f, 2.54011774f},
                   -4.7750986753811917},
                  {2.4026048744048332,
                   3.0178653091744865,
                   {-0.739150703f, 0.673540056f, 3.01786542f},
                   -5.7159149398754892},
              });
}

TEST(Pendulum, SpeedIsClipped) {
  check_steps(1, 1.0, 7.9, {2.0f, 2.0f},
              {
                  {1.3999999999999999, 8, {0.169967145f, 0.985449731f, 8.0f}, -7.2450000000000001},
                  {1.7999999999999998, 8, {-0.227202088f, 0.973847628f, 8.0f}, -8.3640000000000008},
              });
  Pendulum env;
  env.set_state(std::vector<double>{-1.0, -7.95});
  const float a[1] = {-2.0f};
  EXPECT_EQ(env.step(a).obs[2], -8.0f);
}

TEST(Pendulum, CostUsesTheNormalizedAngle) {
  check_steps(1, 7.0, 0.3, {0.0f},
              {{7.0396369974519546,
                0.79273994903909184,
                {0.727275968f, 0.68634516f, 0.792739928f},
                -0.52282330384322417}});
  check_steps(1, -4.0, -1.0, {-1.25f},
              {{-4.0309949064259527,
                -0.6198981285190539,
                {-0.629876435f, 0.776695371f, -0.61989814f},
                -5.3144976469207412}});
  EXPECT_DOUBLE_EQ(angle_normalize(0.0), 0.0);
  EXPECT_DOUBLE_EQ(angle_normalize(std::numbers::pi), -std::numbers::pi);  // [-pi, pi)
  EXPECT_NEAR(angle_normalize(3 * std::numbers::pi + 0.25), -std::numbers::pi + 0.25, 1e-12);
  EXPECT_NEAR(angle_normalize(-3 * std::numbers::pi - 0.25), std::numbers::pi - 0.25, 1e-12);
}

TEST(Pendulum, TimeDivisorTenScalesDtLimitAndReward) {
  check_steps(10, 2.0, -0.5, {0.5f, 0.5f, 0.5f},
              {
                  {1.9978784865350596,
                   -0.42430269298807388,
                   {-0.414216816f, 0.910178244f, -0.424302697f},
                   -0.40252500000000008},
                  {1.9961357899104903,
                   -0.3485393249138562,
                   {-0.412630022f, 0.910898685f, -0.348539323f},
                   -0.40097717244873132},
                  {1.994772180303209,
                   -0.27272192145628171,
                   {-0.411387533f, 0.911460519f, -0.272721916f},
                   -0.39969560578627183},
              });
  const Pendulum p10(10), p1(1);
  EXPECT_DOUBLE_EQ(p10.spec().dt, 0.005);
  EXPECT_EQ(p10.spec().max_episode_steps, 2000);
  EXPECT_EQ(p10.spec().time_divisor, 10);
  EXPECT_DOUBLE_EQ(p1.spec().dt, 0.05);
  EXPECT_EQ(p1.spec().max_episode_steps, 200);
  // The same physical second under a constant torque: the state converges as d grows (semi-implicit Euler is
  // first order, so d = 10 is about 10x closer to a d = 1000 reference than d = 1), and the summed reward
  // (the integral of -cost dt / 0.05) stays on the same scale.
  const auto run = [](int d, double* ret) {
    Pendulum p(d);
    p.set_state(std::vector<double>{0.5, 0.0});
    const float u[1] = {1.0f};
    *ret = 0;
    for (int i = 0; i < 20 * d; ++i) *ret += p.step(u).reward;
    return p.get_state()[0];
  };
  double r1, r10, r_ref;
  const double th1 = run(1, &r1), th10 = run(10, &r10), th_ref = run(1000, &r_ref);
  const double e1 = std::fabs(th1 - th_ref), e10 = std::fabs(th10 - th_ref);
  EXPECT_LT(e10, 0.2 * e1) << th1 << " " << th10 << " " << th_ref;
  EXPECT_LT(e10, 0.05);
  EXPECT_NEAR(r10 / r_ref, 1.0, 0.05) << r1 << " " << r10 << " " << r_ref;
  EXPECT_NEAR(r1 / r_ref, 1.0, 0.25);
}

TEST(Pendulum, SpecMatchesGymnasium) {
  const Pendulum p;
  EXPECT_EQ(p.spec().id, "Pendulum");
  EXPECT_EQ(p.spec().action.low, std::vector<float>{-2.0f});
  EXPECT_EQ(p.spec().action.high, std::vector<float>{2.0f});
  EXPECT_EQ(p.spec().observation.low, (std::vector<float>{-1.0f, -1.0f, -8.0f}));
  EXPECT_EQ(p.spec().observation.high, (std::vector<float>{1.0f, 1.0f, 8.0f}));
}

TEST(Pendulum, RewardBounds) {
  // Worst case: angle pi, speed 8, torque 2: -(pi^2 + 6.4 + 0.004) = -16.2736044...
  const double worst = -(std::numbers::pi * std::numbers::pi + 0.1 * 64 + 0.001 * 4);
  EXPECT_NEAR(worst, -16.2736044, 1e-7);
  Pendulum env;
  env.set_state(std::vector<double>{std::numbers::pi, 8.0});
  const float a[1] = {5.0f};
  EXPECT_DOUBLE_EQ(env.step(a).reward, worst);
  // Random rollouts stay within [worst, 0].
  Rng rng(0);
  double lo = 0, hi = -100;
  for (int ep = 0; ep < 20; ++ep) {
    env.reset(ep);
    for (int t = 0; t < 200; ++t) {
      const float u[1] = {static_cast<float>(rng.uniform(-3, 3))};
      const StepResult r = env.step(u);
      ASSERT_TRUE(env.spec().observation.contains(r.obs));
      lo = std::min(lo, r.reward);
      hi = std::max(hi, r.reward);
    }
  }
  EXPECT_GE(lo, worst);
  EXPECT_LE(hi, 0.0);
  env.set_state(std::vector<double>{0.0, 0.0});
  const float zero[1] = {0.0f};
  EXPECT_EQ(env.step(zero).reward, 0.0);  // upright, at rest, no torque: the best reward
}

TEST(Pendulum, ResetIsDeterministicPerSeedAndUniform) {
  Pendulum a, b;
  const auto r1 = a.reset(123);
  const std::vector<float> o1(r1.begin(), r1.end());
  const float u[1] = {1.0f};
  for (int i = 0; i < 10; ++i) a.step(u);
  const auto o2 = a.reset(123);
  EXPECT_EQ(std::vector<float>(o2.begin(), o2.end()), o1);
  const auto s_a = a.get_state();
  b.reset(123);
  EXPECT_EQ(b.get_state(), s_a);
  b.reset(124);
  EXPECT_NE(b.get_state(), s_a);
  // theta ~ U(-pi, pi), theta_dot ~ U(-1, 1): ranges and means over many seeds (5 standard errors).
  constexpr int kN = 4000;
  double mt = 0, mv = 0;
  for (int s = 0; s < kN; ++s) {
    a.reset(s);
    const auto st = a.get_state();
    ASSERT_GE(st[0], -std::numbers::pi);
    ASSERT_LT(st[0], std::numbers::pi);
    ASSERT_GE(st[1], -1.0);
    ASSERT_LT(st[1], 1.0);
    mt += st[0];
    mv += st[1];
  }
  EXPECT_NEAR(mt / kN, 0.0, 5 * std::numbers::pi / std::sqrt(3.0 * kN));
  EXPECT_NEAR(mv / kN, 0.0, 5 / std::sqrt(3.0 * kN));
  // The observation is [cos, sin, thdot] of the reset state.
  const auto o = a.reset(7);
  const auto st = a.get_state();
  EXPECT_EQ(o[0], static_cast<float>(std::cos(st[0])));
  EXPECT_EQ(o[1], static_cast<float>(std::sin(st[0])));
  EXPECT_EQ(o[2], static_cast<float>(st[1]));
}

TEST(Pendulum, ErrorsNameTheEnvAndTheBadValue) {
  Pendulum env;
  const float a[1] = {0.0f};
  try {
    env.step(a);
    ADD_FAILURE() << "step before reset accepted";
  } catch (const EnvError& e) {
    EXPECT_STREQ(e.what(), "Pendulum: step() before reset()");
  }
  env.reset(0);
  const float nan_a[1] = {std::nanf("")};
  try {
    env.step(nan_a);
    ADD_FAILURE();
  } catch (const EnvError& e) {
    EXPECT_STREQ(e.what(), "Pendulum: action[0] = nan is not finite");
  }
  try {
    env.set_state(std::vector<double>{1.0, 2.0, 3.0});
    ADD_FAILURE();
  } catch (const EnvError& e) {
    EXPECT_STREQ(e.what(), "Pendulum: set_state got 3 values, expected 2 (state of another env?)");
  }
  EXPECT_THROW(env.set_state(std::vector<double>{1.0, std::nan("")}), EnvError);
  EXPECT_THROW(Pendulum(0), ConfigError);
}

TEST(Pendulum, RendersTheRodWhereTheAngleSays) {
  Pendulum env;
  Frame f;
  const auto pixel = [&](int x, int y) {
    const size_t i = (static_cast<size_t>(y) * f.width + x) * 3;
    return std::vector<int>{f.rgb[i], f.rgb[i + 1], f.rgb[i + 2]};
  };
  const std::vector<int> white{255, 255, 255}, rod{204, 77, 77};
  env.set_state(std::vector<double>{0.0, 0.0});  // upright
  ASSERT_TRUE(env.render(200, 100, f));
  EXPECT_EQ(f.width, 200);
  EXPECT_EQ(f.height, 100);
  EXPECT_EQ(f.rgb.size(), 200u * 100u * 3u);
  EXPECT_EQ(pixel(100, 20), rod);    // above the pivot
  EXPECT_EQ(pixel(100, 80), white);  // below it
  EXPECT_EQ(pixel(0, 0), white);
  env.set_state(std::vector<double>{std::numbers::pi / 2, 0.0});  // counter-clockwise: pointing left
  env.render(200, 100, f);
  EXPECT_EQ(pixel(70, 50), rod);
  EXPECT_EQ(pixel(130, 50), white);
  EXPECT_THROW(env.render(0, 10, f), UsageError);
}

}  // namespace
}  // namespace finerl
