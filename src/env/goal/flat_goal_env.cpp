#include "finerl/env/goal/flat_goal_env.hpp"

#include <algorithm>

#include "finerl/core/error.hpp"

namespace finerl::goal {

FlatGoalEnv::FlatGoalEnv(std::unique_ptr<GoalTask> task) : task_(std::move(task)) {
  if (!task_) throw UsageError("FlatGoalEnv: no task");
  const GoalTaskSpec& s = task_->spec();
  std::vector<float> lo(s.goal_bounds.low), hi(s.goal_bounds.high);
  lo.insert(lo.end(), s.observation_bounds.low.begin(), s.observation_bounds.low.end());
  hi.insert(hi.end(), s.observation_bounds.high.begin(), s.observation_bounds.high.end());
  spec_ = EnvSpec{s.id, Box(lo, hi), s.action, s.dt, s.max_episode_steps, 1};
  obs_.assign(lo.size(), 0.0f);
}

void FlatGoalEnv::write_obs() {
  const auto g = task_->desired_goal();
  const auto o = task_->observation();
  std::copy(g.begin(), g.end(), obs_.begin());
  std::copy(o.begin(), o.end(), obs_.begin() + static_cast<std::ptrdiff_t>(g.size()));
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
