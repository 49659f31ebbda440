// The goal tasks' Hierarchy view (env.goal_view = hierarchy): observation [desired_goal, observation,
// achieved_goal, f(s)], its layout and bounds, its content against the task's own accessors step by step, the
// Flat view as its prefix with the same rewards and ends, the config key and its errors, and pictures with
// subgoals through the wrappers.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "finerl/core/config.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/core/text.hpp"
#include "finerl/env/goal/flat_goal_env.hpp"
#include "finerl/env/goal/tasks.hpp"
#include "finerl/env/registry.hpp"

namespace finerl::goal {
namespace {

std::vector<float> slice(std::span<const float> v, int offset, int size) {
  return {v.begin() + offset, v.begin() + offset + size};
}
std::vector<float> to_vec(std::span<const float> v) {
  return {v.begin(), v.end()};
}

std::vector<float> concat(std::initializer_list<const std::vector<float>*> parts) {
  std::vector<float> out;
  for (const auto* p : parts) out.insert(out.end(), p->begin(), p->end());
  return out;
}

TEST(GoalView, HierarchyLayoutAndBoundsForEveryGoalTask) {
  for (const auto& entry : goal_task_registry()) {
    SCOPED_TRACE(entry.name);
    const GoalTaskSpec s = goal_task_spec(entry.name);
    EXPECT_EQ(s.id, entry.name);
    const HierarchyObsLayout l = hierarchy_obs_layout(s);
    EXPECT_EQ(l.goal_dim, s.goal.dim());
    EXPECT_EQ(l.obs_dim, s.observation.dim());
    EXPECT_EQ(l.subgoal_dim, s.subgoal.dim());
    EXPECT_EQ(l.desired_goal, 0);
    EXPECT_EQ(l.observation, l.goal_dim);
    EXPECT_EQ(l.achieved_goal, l.goal_dim + l.obs_dim);
    EXPECT_EQ(l.subgoal, 2 * l.goal_dim + l.obs_dim);
    EXPECT_EQ(l.total, 2 * l.goal_dim + l.obs_dim + l.subgoal_dim);

    auto env = make_env(entry.name, {.goal_view = GoalView::Hierarchy});
    const Box& b = env->spec().observation;
    ASSERT_EQ(b.dim(), static_cast<size_t>(l.total));
    EXPECT_EQ(b.low, concat({&s.goal_bounds.low, &s.observation_bounds.low, &s.goal_bounds.low,
                             &s.subgoal_bounds.low}));
    EXPECT_EQ(b.high, concat({&s.goal_bounds.high, &s.observation_bounds.high, &s.goal_bounds.high,
                              &s.subgoal_bounds.high}));
    // Everything but the observation is the Flat view's.
    auto flat = make_env(entry.name);
    EXPECT_EQ(flat->spec().observation.dim(), static_cast<size_t>(l.goal_dim + l.obs_dim));
    EXPECT_EQ(flat->spec().action.low, env->spec().action.low);
    EXPECT_EQ(flat->spec().max_episode_steps, env->spec().max_episode_steps);
    EXPECT_EQ(flat->spec().dt, env->spec().dt);
    // By alias and case-insensitively, as make_env; the options reach the task.
    EXPECT_EQ(goal_task_spec(to_lower(entry.aliases.at(0))).id, entry.name);
    EXPECT_EQ(goal_task_spec(entry.name, {.max_episode_steps = 7}).max_episode_steps, 7);
  }
}

// Both views and the bare task, driven by the same actions: the Hierarchy view's parts are the task's own
// desired_goal(), observation(), achieved_goal() and project_subgoal() after every reset and step, its prefix
// is the Flat view, and rewards, ends and `success` are the Flat view's.
TEST(GoalView, HierarchyObservationIsTheTasksOwnPartsAndTheRestIsTheFlatView) {
  for (const auto& entry : goal_task_registry()) {
    SCOPED_TRACE(entry.name);
    auto task = make_goal_task(entry.name);
    auto hier = make_env(entry.name, {.rescale_actions = false, .goal_view = GoalView::Hierarchy});
    auto flat = make_env(entry.name, {.rescale_actions = false});
    const GoalTaskSpec& s = task->spec();
    const HierarchyObsLayout l = hierarchy_obs_layout(s);
    std::vector<float> fs(static_cast<size_t>(l.subgoal_dim));
    auto check = [&](std::span<const float> h, std::span<const float> f, int t) {
      SCOPED_TRACE("step " + std::to_string(t));
      ASSERT_EQ(h.size(), static_cast<size_t>(l.total));
      EXPECT_EQ(slice(h, l.desired_goal, l.goal_dim), to_vec(task->desired_goal()));
      EXPECT_EQ(slice(h, l.observation, l.obs_dim), to_vec(task->observation()));
      EXPECT_EQ(slice(h, l.achieved_goal, l.goal_dim), to_vec(task->achieved_goal()));
      task->project_subgoal(fs);
      EXPECT_EQ(slice(h, l.subgoal, l.subgoal_dim), fs);
      EXPECT_EQ(slice(h, 0, l.goal_dim + l.obs_dim), to_vec(f));
    };
    Rng rng(17);
    std::vector<float> a(s.action.dim());
    for (uint64_t seed : {3u, 4u}) {
      task->reset(seed);
      check(hier->reset(seed), flat->reset(seed), 0);
      for (int t = 1; t <= 60; ++t) {
        for (size_t k = 0; k < a.size(); ++k)
          a[k] = static_cast<float>(rng.uniform(s.action.low[k], s.action.high[k]));
        const GoalStep g = task->step(a);
        const StepResult rh = hier->step(a);
        const StepResult rf = flat->step(a);
        check(rh.obs, rf.obs, t);
        EXPECT_EQ(rh.reward, rf.reward);
        EXPECT_EQ(rh.reward, g.reward);
        EXPECT_EQ(rh.terminated, rf.terminated);
        EXPECT_EQ(rh.truncated, rf.truncated);
        EXPECT_EQ(rh.terminated, g.terminated);
        ASSERT_EQ(hier->info().size(), 1u);
        EXPECT_EQ(hier->info()[0].name, "success");
        EXPECT_EQ(hier->info()[0].value, flat->info()[0].value);
        EXPECT_EQ(hier->info()[0].value, g.success ? 1.0 : 0.0);
        if (rh.terminated || rh.truncated) break;
      }
    }
  }
}

// A checkpointed env (the trainer restores the training env mid-episode) continues with the same Hierarchy
// observations.
TEST(GoalView, HierarchyViewRestoresFromItsState) {
  for (const auto& entry : goal_task_registry()) {
    SCOPED_TRACE(entry.name);
    auto a = make_env(entry.name, {.goal_view = GoalView::Hierarchy});
    auto b = make_env(entry.name, {.goal_view = GoalView::Hierarchy});
    const std::vector<float> act(a->spec().action.dim(), 0.3f);
    a->reset(5);
    for (int t = 0; t < 10; ++t) a->step(act);
    b->reset(6);
    b->set_state(a->get_state());
    EXPECT_EQ(to_vec(a->step(act).obs), to_vec(b->step(act).obs));
  }
}

TEST(GoalView, ConfigKeyAndErrors) {
  Config c;
  EXPECT_EQ(env_options_from_config(c).goal_view, GoalView::Flat);
  EXPECT_EQ(c.raw("env.goal_view"), "flat");  // recorded in the resolved config
  c.set_assignment("env.goal_view=hierarchy");
  EXPECT_EQ(env_options_from_config(c).goal_view, GoalView::Hierarchy);
  c.set_assignment("env.goal_view=tree");
  try {
    env_options_from_config(c);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(
        std::string(e.what()).rfind("env.goal_view = tree is not allowed: must be one of flat, hierarchy", 0),
        0u)
        << e.what();
  }
  // Not a goal task: the error names the key and lists the goal tasks.
  try {
    make_env("Pendulum", {.goal_view = GoalView::Hierarchy});
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("env.goal_view = hierarchy"), std::string::npos) << msg;
    EXPECT_NE(msg.find("Pendulum is not one"), std::string::npos) << msg;
    for (const auto& entry : goal_task_registry()) EXPECT_NE(msg.find(entry.name), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(make_env("Pendulum", {.goal_view = GoalView::Flat}));
  try {
    goal_task_spec("Hopper");
    FAIL() << "expected UsageError";
  } catch (const UsageError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("unknown goal task 'Hopper'"), std::string::npos) << msg;
    for (const auto& entry : goal_task_registry()) EXPECT_NE(msg.find(entry.name), std::string::npos) << msg;
  }
  EXPECT_THROW(goal_task_spec("Drawbridge", {.time_divisor = 2}), ConfigError);
}

// finerl render draws a hierarchy's subgoals through the wrappers; envs without subgoals ignore them.
TEST(GoalView, RendersSubgoalsThroughTheWrappers) {
  for (GoalView view : {GoalView::Flat, GoalView::Hierarchy}) {
    auto env = make_env("Drawbridge", {.goal_view = view});
    env->reset(0);
    Frame plain, none, marked;
    ASSERT_TRUE(env->render(400, 160, plain));
    ASSERT_TRUE(env->render_with_subgoals(400, 160, {}, none));
    EXPECT_EQ(plain.rgb, none.rgb);
    const std::vector<std::vector<float>> subgoals = {{1.0f, 0.0f, 0.5f}};  // full sails at 5 m
    ASSERT_TRUE(env->render_with_subgoals(400, 160, subgoals, marked));
    EXPECT_NE(plain.rgb, marked.rgb);
  }
  auto pendulum = make_env("Pendulum");
  pendulum->reset(0);
  Frame plain, with;
  ASSERT_TRUE(pendulum->render(64, 64, plain));
  ASSERT_TRUE(pendulum->render_with_subgoals(64, 64, std::vector<std::vector<float>>{{0.5f}}, with));
  EXPECT_EQ(plain.rgb, with.rgb);
}

}  // namespace
}  // namespace finerl::goal
