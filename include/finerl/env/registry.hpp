#pragma once
// The env registry behind make_env()/list_envs() (env.hpp): classic tasks plus MuJoCo tasks, looked up by
// canonical name or alias ("Pendulum", "Pendulum-v1"; exact first, then case-insensitive).
#include <memory>
#include <string>
#include <vector>

#include "finerl/core/config.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/mujoco/tasks.hpp"

namespace finerl {

// Every registered env, sorted by canonical name.
const std::vector<EnvFactoryEntry>& env_registry();
// The entry for `name`; UsageError listing the known names (with a did-you-mean hint) if there is none.
const EnvFactoryEntry& find_env(const std::string& name);
// Throws ConfigError naming the key if an option is out of range:
//   "env.time_divisor = 0 is out of range: must be in [1, 1000000]", env.max_episode_steps >= -1.
void validate_env_options(const EnvOptions& opts);
// Reads env.time_divisor (default 1), env.max_episode_steps (-1), env.rescale_actions (true) and
// env.goal_view (flat | hierarchy; flat), validated. make_env() refuses goal_view = hierarchy for an env that
// is not a goal task (UsageError naming env.goal_view and listing the goal tasks).
EnvOptions env_options_from_config(const Config& config);
// Adds the wrappers make_env() adds to a bare env: TimeLimit (limit 0: none), then RescaleAction.
std::unique_ptr<Env> wrap_env(std::unique_ptr<Env> bare, const EnvOptions& opts);

}  // namespace finerl
