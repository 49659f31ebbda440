#include "finerl/env/goal/flat_goal_env.hpp"

#include <algorithm>

#include "finerl/core/error.hpp"
#include "finerl/env/goal/tasks.hpp"

namespace finerl::goal {
namespace {
void append(std::vector<float>& lo, std::vector<float>& hi, const Box& b) {
  lo.insert(lo.end(), b.low.begin(), b.low.end());
  hi.insert(hi.end(), b.high.begin(), b.high.end());
}
}  // namespace

HierarchyObsLayout hierarchy_obs_layout(const GoalTaskSpec& s) {
  HierarchyObsLayout l;
  l.goal_dim = s.goal.dim();
  l.obs_dim = s.observation.dim();
  l.subgoal_dim = s.subgoal.dim();
  l.desired_goal = 0;
  l.observation = l.goal_dim;
  l.achieved_goal = l.observation + l.obs_dim;
  l.subgoal = l.achieved_goal + l.goal_dim;
  l.total = l.subgoal + l.subgoal_dim;
  return l;
}

GoalTaskSpec goal_task_spec(const std::string& env_name, const EnvOptions& opts) {
  return make_goal_task(env_name, opts)->spec();
}

FlatGoalEnv::FlatGoalEnv(std::unique_ptr<GoalTask> task, GoalView view)
    : task_(std::move(task)), view_(view) {
  if (!task_) throw UsageError("FlatGoalEnv: no task");
  const GoalTaskSpec& s = task_->spec();
  std::vector<float> lo, hi;
  append(lo, hi, s.goal_bounds);
  append(lo, hi, s.observation_bounds);
  if (view_ == GoalView::Hierarchy) {
    append(lo, hi, s.goal_bounds);
    append(lo, hi, s.subgoal_bounds);
  }
  spec_ = EnvSpec{s.id, Box(lo, hi), s.action, s.dt, s.max_episode_steps, 1, {}};  // goal tasks scale nothing
  obs_.assign(lo.size(), 0.0f);
}

void FlatGoalEnv::write_obs() {
  const auto g = task_->desired_goal();
  const auto o = task_->observation();
  auto out = std::copy(g.begin(), g.end(), obs_.begin());
  out = std::copy(o.begin(), o.end(), out);
  if (view_ == GoalView::Hierarchy) {
    const auto a = task_->achieved_goal();
    out = std::copy(a.begin(), a.end(), out);
    task_->project_subgoal(std::span<float>(obs_).subspan(static_cast<size_t>(out - obs_.begin())));
  }
}

std::span<const float> FlatGoalEnv::reset(uint64_t seed) {
  task_->reset(seed);
  info_[0].value = 0.0;
  write_obs();
  return obs_;
}

StepResult FlatGoalEnv::step(std::span<const float> action) {
  const GoalStep r = task_->step(action);
  info_[0].value = r.success ? 1.0 : 0.0;
  write_obs();
  return {obs_, r.reward, r.terminated, r.truncated && !r.terminated};
}

void FlatGoalEnv::set_state(std::span<const double> state) {
  task_->set_state(state);
  write_obs();
}

}  // namespace finerl::goal
