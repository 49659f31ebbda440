// make_env()/list_envs(): one table of classic and MuJoCo tasks, plus the standard wrappers.
#include "finerl/env/registry.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "finerl/core/error.hpp"
#include "finerl/core/text.hpp"
#include "finerl/env/classic/tasks.hpp"
#include "finerl/env/goal/tasks.hpp"
#include "finerl/env/wrappers.hpp"

namespace finerl {
namespace {

constexpr int kMaxTimeDivisor = 1'000'000;  // keeps base limit x d far inside int

std::vector<EnvFactoryEntry> build_registry() {
  std::vector<EnvFactoryEntry> all = classic_tasks();
  for (auto& e : mujoco_tasks()) all.push_back(std::move(e));
  for (auto& e : goal_tasks()) all.push_back(std::move(e));
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& e : all)  // `finerl list envs` prints one line per env
    if (e.description.empty() || e.description.find('\n') != std::string::npos)
      throw std::logic_error("env registry: " + e.name + " needs a one-line description");
  return all;
}

// env.goal_view = hierarchy changes a goal task's observation; other envs have no goals to show.
void check_goal_view(const EnvFactoryEntry& entry, const EnvOptions& opts) {
  if (opts.goal_view == GoalView::Flat) return;
  std::string known;
  for (const auto& g : goal::goal_task_registry()) {
    if (g.name == entry.name) return;
    known += (known.empty() ? "" : ", ") + g.name;
  }
  throw UsageError("env.goal_view = hierarchy needs a goal task, and " + entry.name +
                   " is not one; the goal tasks: " + known);
}

// env.ctrl_cost_on_raw_action and env.velocity_scale change the MuJoCo tasks; other envs would ignore them
// silently.
void check_mujoco_options(const EnvFactoryEntry& entry, const EnvOptions& opts) {
  const char* key = opts.ctrl_cost_on_raw_action ? "env.ctrl_cost_on_raw_action"
                    : opts.velocity_scale != 1.0 ? "env.velocity_scale"
                                                 : nullptr;
  if (!key) return;
  std::string known;
  for (const auto& m : mujoco_tasks()) {
    if (m.name == entry.name) return;
    known += (known.empty() ? "" : ", ") + m.name;
  }
  throw UsageError(std::string(key) + " applies to the MuJoCo tasks (" + known + "), not to " + entry.name);
}

// env.reset_keeps_control = false changes the two tasks whose reset steps the physics with a control.
void check_reset_option(const EnvFactoryEntry& entry, const EnvOptions& opts) {
  if (opts.reset_keeps_control || entry.name == "PendulumHAC" || entry.name == "UR5Reacher") return;
  throw UsageError(
      "env.reset_keeps_control applies to PendulumHAC and UR5Reacher (their reset takes one physics "
      "step with a control), not to " +
      entry.name);
}

}  // namespace

const std::vector<EnvFactoryEntry>& env_registry() {
  static const std::vector<EnvFactoryEntry> registry = build_registry();
  return registry;
}

const EnvFactoryEntry& find_env(const std::string& name) {
  const auto& reg = env_registry();
  for (const auto& e : reg)
    if (e.name == name || std::find(e.aliases.begin(), e.aliases.end(), name) != e.aliases.end()) return e;
  const std::string n = to_lower(name);
  for (const auto& e : reg) {
    if (to_lower(e.name) == n) return e;
    for (const auto& a : e.aliases)
      if (to_lower(a) == n) return e;
  }
  std::vector<std::string> all_names;
  std::string known;
  for (const auto& e : reg) {
    all_names.push_back(e.name);
    all_names.insert(all_names.end(), e.aliases.begin(), e.aliases.end());
    known += (known.empty() ? "" : ", ") + e.name;
  }
  std::string msg = "unknown env '" + name + "'";
  if (auto hint = did_you_mean(name, all_names)) msg += " (did you mean '" + *hint + "'?)";
  msg += "; known envs: " + (known.empty() ? std::string("none") : known);
  throw UsageError(msg);
}

void validate_env_options(const EnvOptions& opts) {
  if (opts.time_divisor < 1 || opts.time_divisor > kMaxTimeDivisor)
    throw ConfigError("env.time_divisor = " + std::to_string(opts.time_divisor) +
                      " is out of range: must be in [1, " + std::to_string(kMaxTimeDivisor) + "]");
  if (opts.max_episode_steps < -1)
    throw ConfigError("env.max_episode_steps = " + std::to_string(opts.max_episode_steps) +
                      " is out of range: must be >= -1 (-1: the env's default limit, 0: no limit)");
}

EnvOptions env_options_from_config(const Config& config) {
  EnvOptions o;
  o.time_divisor =
      static_cast<int>(config.get_int("env.time_divisor", o.time_divisor, Range::closed(1, kMaxTimeDivisor)));
  o.max_episode_steps = static_cast<int>(
      config.get_int("env.max_episode_steps", o.max_episode_steps, Range::closed(-1, 2147483647.0)));
  o.rescale_actions = config.get_bool("env.rescale_actions", o.rescale_actions);
  o.goal_view = config.get_string("env.goal_view", "flat", {"flat", "hierarchy"}) == "hierarchy"
                    ? GoalView::Hierarchy
                    : GoalView::Flat;
  o.ctrl_cost_on_raw_action = config.get_bool("env.ctrl_cost_on_raw_action", o.ctrl_cost_on_raw_action);
  o.velocity_scale = config.get_double("env.velocity_scale", o.velocity_scale, Range::positive());
  o.reset_keeps_control = config.get_bool("env.reset_keeps_control", o.reset_keeps_control);
  return o;
}

std::unique_ptr<Env> wrap_env(std::unique_ptr<Env> bare, const EnvOptions& opts) {
  validate_env_options(opts);
  // -1: the env's own limit, which the bare env already multiplied by d; 0: none.
  const int limit = opts.max_episode_steps < 0 ? bare->spec().max_episode_steps : opts.max_episode_steps;
  std::unique_ptr<Env> env = std::make_unique<TimeLimit>(std::move(bare), limit);
  if (opts.rescale_actions) env = std::make_unique<RescaleAction>(std::move(env));
  return env;
}

std::unique_ptr<Env> make_env(const std::string& name, const EnvOptions& opts) {
  const EnvFactoryEntry& entry = find_env(name);
  validate_env_options(opts);
  check_goal_view(entry, opts);
  check_mujoco_options(entry, opts);
  check_reset_option(entry, opts);
  return wrap_env(entry.make(opts), opts);
}

std::vector<std::string> list_envs() {
  std::vector<std::string> names;
  for (const auto& e : env_registry()) names.push_back(e.name);
  return names;
}

}  // namespace finerl
