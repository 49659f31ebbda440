#include "finerl/env/goal/tasks.hpp"

#include "finerl/core/config.hpp"  // did_you_mean
#include "finerl/core/error.hpp"
#include "finerl/core/text.hpp"
#include "finerl/env/goal/drawbridge.hpp"
#include "finerl/env/goal/flat_goal_env.hpp"
#include "finerl/env/goal/pendulum_hac.hpp"
#include "finerl/env/goal/platforms.hpp"
#include "finerl/env/goal/ur5_reacher.hpp"

namespace finerl::goal {
namespace {
// The tasks are defined per step (their constants, limits and hierarchy horizons count steps): d = 1 only.
void check_options(const std::string& name, const EnvOptions& o) {
  if (o.time_divisor != 1)
    throw ConfigError("env.time_divisor = " + std::to_string(o.time_divisor) +
                      " is out of range for the goal task " + name +
                      ": must be 1 (its constants and episode limit are per step)");
  if (o.max_episode_steps < -1)
    throw ConfigError("env.max_episode_steps = " + std::to_string(o.max_episode_steps) +
                      " is out of range: must be >= -1 (-1: the task's limit, 0: none)");
}
}  // namespace

const std::vector<GoalTaskEntry>& goal_task_registry() {
  static const std::vector<GoalTaskEntry> r = {
      {"Drawbridge",
       {"Drawbridge-v1"},
       "goal task: sail past a late drawbridge; obs 5, act 1, dt 0.05 s, 1000 steps (ASRD Drawbridge-v1)",
       [](const EnvOptions& o) { return std::make_unique<Drawbridge>(o.max_episode_steps); }},
      {"PendulumHAC",
       {"PendulumHAC-v1"},
       "goal task: swing a pole up to a goal; obs 5, act 1, dt 0.02 s, 1000 steps (ASRD PendulumHAC-v1)",
       [](const EnvOptions& o) {
         return std::make_unique<PendulumHAC>(o.max_episode_steps, o.reset_keeps_control);
       }},
      {"Platforms",
       {"Platforms-v1"},
       "goal task: ride two lifts; obs 15, act 1, dt 0.01666666666666667 s, 500 steps (ASRD Platforms-v1)",
       [](const EnvOptions& o) { return std::make_unique<Platforms>(o.max_episode_steps); }},
      // Platforms with platform 1's velocity law corrected (omega2, the rate of its position law); finerl's
      // variant, not a reference task (docs/envs-goal.md).
      {"PlatformsFixed",
       {"PlatformsFixed-v1"},
       "Platforms, true vy; obs 15, act 1, dt 0.01666666666666667 s, 500 steps (ASRD PlatformsFixed-v1)",
       [](const EnvOptions& o) { return std::make_unique<Platforms>(o.max_episode_steps, true); }},
      {"UR5Reacher",
       {"UR5Reacher-v1"},
       "goal task: a UR5 arm to a goal pose; obs 9, act 3, dt 0.03 s, 600 steps (ASRD UR5Reacher-v1)",
       [](const EnvOptions& o) {
         return std::make_unique<UR5Reacher>(o.max_episode_steps, o.reset_keeps_control);
       }},
  };
  return r;
}

std::unique_ptr<GoalTask> make_goal_task(const std::string& name, const EnvOptions& opts) {
  std::vector<std::string> names;
  for (const auto& e : goal_task_registry()) {
    bool hit = to_lower(e.name) == to_lower(name);
    for (const auto& a : e.aliases) hit = hit || to_lower(a) == to_lower(name);
    if (hit) {
      check_options(e.name, opts);
      return e.make(opts);
    }
    names.push_back(e.name);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  const auto hint = did_you_mean(name, names);
  throw UsageError("unknown goal task '" + name + "'" + (hint ? " (did you mean '" + *hint + "'?)" : "") +
                   "; known goal tasks: " + known);
}

}  // namespace finerl::goal

namespace finerl {
std::vector<EnvFactoryEntry> goal_tasks() {
  std::vector<EnvFactoryEntry> out;
  for (const auto& e : goal::goal_task_registry())
    out.push_back(
        {e.name, e.aliases, e.description, [name = e.name](const EnvOptions& o) -> std::unique_ptr<Env> {
           return std::make_unique<goal::FlatGoalEnv>(goal::make_goal_task(name, o), o.goal_view);
         }});
  return out;
}
}  // namespace finerl
