// Time divisor d (docs/envs.md, "Time divisor d"): physics timestep / d with the same frame skip, time limit
// x d, reward / d.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common.hpp"

namespace finerl::test {
namespace {

TEST(MujocoTimeDivisor, SpecAndScaling) {
  for (const auto& task : all_tasks()) {
    SCOPED_TRACE(task.name);
    auto base = task.make({});
    for (int d : {1, 3, 10}) {
      auto env = task.make({.time_divisor = d});
      EXPECT_EQ(env->spec().time_divisor, d);
      EXPECT_EQ(env->spec().max_episode_steps, 1000 * d);
      EXPECT_EQ(env->frame_skip(), base->frame_skip());
      EXPECT_DOUBLE_EQ(env->model()->opt.timestep, base->model()->opt.timestep / d);
      EXPECT_DOUBLE_EQ(env->spec().dt, base->spec().dt / d);  // the control period
      env->reset(0);
      const auto r = env->step(std::vector<float>(env->spec().action.dim(), 0.5f));
      const double dim = static_cast<double>(env->spec().action.dim());
      const double w = task.name == "Ant" ? 0.5 : task.name == "HalfCheetah" ? 0.1 : 1e-3;
      EXPECT_NEAR(env->info_value("reward_ctrl"), -w * 0.25 * dim / d, 1e-12);
      if (task.name != "HalfCheetah") {
        EXPECT_DOUBLE_EQ(env->info_value("reward_healthy"), 1.0 / d);
      }
      // Reward = sum of the (scaled) reward terms; x_velocity stays a physical velocity.
      double sum = 0;
      for (const auto& t : env->info())
        if (t.name.starts_with("reward_")) sum += t.value;
      EXPECT_NEAR(r.reward, sum, 1e-12);
      EXPECT_NEAR(env->info_value("reward_forward"), env->info_value("x_velocity") / d, 1e-12);
    }
  }
}

// qpos after `seconds` of a constant action, from the same initial state.
std::vector<double> qpos_after(const TaskCase& task, int d, double seconds, float action) {
  auto env = task.make({.time_divisor = d});
  env->reset(11);  // the reset noise does not depend on d
  const int steps = static_cast<int>(std::lround(seconds / env->spec().dt));
  const std::vector<float> a(env->spec().action.dim(), action);
  for (int k = 0; k < steps; ++k) env->step(a);
  EXPECT_NEAR(env->data()->time, seconds, 1e-9);
  return {env->data()->qpos, env->data()->qpos + env->model()->nq};
}

TEST(MujocoTimeDivisor, SamePhysicalTimeGivesSameState) {
  // Same physical time under a constant action: d = 3 and d = 10 agree with d = 1 up to the discretisation
  // error of the coarser step (stated tolerance: 0.02 m or rad per coordinate; d = 3 is closer to d = 10 than
  // d = 1 is).
  const double seconds[] = {1.0, 1.0, 0.4, 0.4};
  const auto tasks = all_tasks();
  for (size_t t = 0; t < tasks.size(); ++t) {
    SCOPED_TRACE(tasks[t].name);
    const auto q1 = qpos_after(tasks[t], 1, seconds[t], 0.3f);
    const auto q3 = qpos_after(tasks[t], 3, seconds[t], 0.3f);
    const auto q10 = qpos_after(tasks[t], 10, seconds[t], 0.3f);
    const auto q0 = qpos_after(tasks[t], 1, 0.0, 0.3f);
    double e1 = 0, e3 = 0, moved = 0;
    for (size_t i = 0; i < q1.size(); ++i) {
      e1 = std::max(e1, std::abs(q1[i] - q10[i]));
      e3 = std::max(e3, std::abs(q3[i] - q10[i]));
      moved = std::max(moved, std::abs(q10[i] - q0[i]));
    }
    std::printf("%-12s max|q(d=1)-q(d=10)| %.2e  max|q(d=3)-q(d=10)| %.2e  motion %.2e\n",
                tasks[t].name.c_str(), e1, e3, moved);
    EXPECT_LT(e1, 0.02);
    EXPECT_LT(e3, e1);
    EXPECT_GT(moved, 0.1);  // the comparison is not trivial: the robot moved
  }
}

TEST(MujocoTimeDivisor, OpenLoopReturnStaysOnScale) {
  // A fixed open-loop policy in physical time, a_i(t) = 0.3 sin(2π t / 1 s + i), for one episode (up to
  // 1000·d steps). Dividing the per-step reward by d keeps the return on the d = 1 scale: stated tolerance
  // 15% of the finest (d = 10) return. (Ant is left out: whether a bounce lifts its torso above z = 1 and
  // ends the episode is chaotic in the step size.)
  for (const auto& task : all_tasks()) {
    if (task.name == "Ant") continue;
    SCOPED_TRACE(task.name);
    std::vector<double> returns, durations;
    for (int d : {1, 3, 10}) {
      auto env = task.make({.time_divisor = d});
      env->reset(3);
      std::vector<float> a(env->spec().action.dim());
      double ret = 0;
      int k = 0;
      while (k < env->spec().max_episode_steps) {
        const double time = k * env->spec().dt;
        for (size_t i = 0; i < a.size(); ++i) a[i] = static_cast<float>(0.3 * std::sin(2 * M_PI * time + i));
        const auto r = env->step(a);
        ret += r.reward;
        ++k;
        if (r.terminated) break;
      }
      returns.push_back(ret);
      durations.push_back(k * env->spec().dt);
    }
    std::printf("%-12s open-loop return d=1 %.2f  d=3 %.2f  d=10 %.2f (episode %.2f / %.2f / %.2f s)\n",
                task.name.c_str(), returns[0], returns[1], returns[2], durations[0], durations[1],
                durations[2]);
    EXPECT_GT(std::abs(returns[2]), 5.0);
    EXPECT_NEAR(returns[0], returns[2], 0.15 * std::abs(returns[2]));
    EXPECT_NEAR(returns[1], returns[2], 0.15 * std::abs(returns[2]));
  }
}

}  // namespace
}  // namespace finerl::test
