#pragma once
// The goal-task registry: make_goal_task("Drawbridge") for goal-conditioned learners (the hierarchy), and the
// same tasks as plain envs (FlatGoalEnv) for make_env() and `finerl list envs`.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "finerl/env/goal/goal_task.hpp"
#include "finerl/env/mujoco/tasks.hpp"  // EnvFactoryEntry

namespace finerl::goal {

struct GoalTaskEntry {
  std::string name;
  std::vector<std::string> aliases;
  std::string description;  // one line, ending in the spec, as EnvFactoryEntry's
  // options: time_divisor must be 1 (the tasks are defined per step); max_episode_steps -1: the task's, 0: none.
  std::function<std::unique_ptr<GoalTask>(const EnvOptions&)> make;
};

const std::vector<GoalTaskEntry>& goal_task_registry();
// UsageError listing the goal tasks if `name` is none of them; ConfigError if an option is out of range.
std::unique_ptr<GoalTask> make_goal_task(const std::string& name, const EnvOptions& opts = {});

}  // namespace finerl::goal

namespace finerl {
// The goal tasks as flat envs, for the env registry.
std::vector<EnvFactoryEntry> goal_tasks();
}  // namespace finerl
