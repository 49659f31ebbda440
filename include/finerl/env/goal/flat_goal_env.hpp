#pragma once
// A GoalTask as a plain Env, for flat agents: observation = [desired_goal, observation] (the input the
// reference code gives a top level), reward -1 per step and 0 on success, terminated on success, truncated at
// the task's limit; info() has `success` (1 on the step that reaches the goal), which the evaluation protocol
// turns into eval_success_rate.
#include <array>
#include <memory>
#include <vector>

#include "finerl/env/goal/goal_task.hpp"

namespace finerl::goal {

class FlatGoalEnv final : public Env {
 public:
  explicit FlatGoalEnv(std::unique_ptr<GoalTask> task);
  const EnvSpec& spec() const override { return spec_; }
  std::span<const float> reset(uint64_t seed) override;
  StepResult step(std::span<const float> action) override;
  std::span<const InfoTerm> info() const override { return info_; }
  std::vector<double> get_state() const override { return task_->get_state(); }
  void set_state(std::span<const double> state) override;
  bool render(int width, int height, Frame& out) override { return task_->render(width, height, {}, out); }
  GoalTask& task() { return *task_; }

 private:
  void write_obs();
  std::unique_ptr<GoalTask> task_;
  EnvSpec spec_;
  std::vector<float> obs_;
  std::array<InfoTerm, 1> info_{{{"success", 0.0}}};
};

}  // namespace finerl::goal
