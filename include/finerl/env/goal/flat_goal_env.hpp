#pragma once
// A GoalTask as a plain Env: reward -1 per step and 0 on success, terminated on success, truncated at the
// task's limit; info() has `success` (1 on the step that reaches the goal), which the evaluation protocol
// turns into eval_success_rate. Its observation depends on the view (env.goal_view, env.hpp):
//  * GoalView::Flat: [desired_goal, observation] (the input the reference code gives a top level), for flat
//    agents;
//  * GoalView::Hierarchy: [desired_goal, observation, achieved_goal, f(s)] (hierarchy_obs_layout), so that a
//    goal-conditioned hierarchy (HAC, HiTS) runs through the Trainer as an ordinary Agent: it reads the
//    desired goal for its top level, the observation (and its partial keys) for its levels, the achieved goal
//    for hindsight relabelling and f(s) for subgoal achievement, all from the env's observation.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "finerl/env/goal/goal_task.hpp"

namespace finerl::goal {

// Offsets and sizes of the Hierarchy view's parts in the env observation.
struct HierarchyObsLayout {
  int desired_goal = 0, observation = 0, achieved_goal = 0, subgoal = 0;  // offsets
  int goal_dim = 0, obs_dim = 0, subgoal_dim = 0, total = 0;              // sizes; total = the env's obs dim
};
HierarchyObsLayout hierarchy_obs_layout(const GoalTaskSpec& spec);

// The spec of a registered goal task, by name or alias (case-insensitive, as make_env); UsageError listing
// the goal tasks otherwise, ConfigError if an option is out of range for a goal task.
GoalTaskSpec goal_task_spec(const std::string& env_name, const EnvOptions& opts = {});

class FlatGoalEnv final : public Env {
 public:
  explicit FlatGoalEnv(std::unique_ptr<GoalTask> task, GoalView view = GoalView::Flat);
  const EnvSpec& spec() const override { return spec_; }
  std::span<const float> reset(uint64_t seed) override;
  StepResult step(std::span<const float> action) override;
  std::span<const InfoTerm> info() const override { return info_; }
  std::vector<double> get_state() const override { return task_->get_state(); }
  void set_state(std::span<const double> state) override;
  bool render(int width, int height, Frame& out) override { return task_->render(width, height, {}, out); }
  bool render_with_subgoals(int width, int height, std::span<const std::vector<float>> subgoals,
                            Frame& out) override {
    return task_->render(width, height, subgoals, out);
  }
  GoalTask& task() { return *task_; }
  GoalView view() const { return view_; }

 private:
  void write_obs();
  std::unique_ptr<GoalTask> task_;
  GoalView view_;
  EnvSpec spec_;
  std::vector<float> obs_;
  std::array<InfoTerm, 1> info_{{{"success", 0.0}}};
};

}  // namespace finerl::goal
