#pragma once
// Agent registry: make_agent("acerac", spec, config, seed). Unknown names throw UsageError listing the known
// ones.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "finerl/algo/agent.hpp"
#include "finerl/core/config.hpp"
#include "finerl/env/env.hpp"

namespace finerl {

// What every agent factory receives. `config` holds keys "<algo>.<name>" (base d=1 values; agents scale them
// with spec.time_divisor as docs/algorithms.md, "Time divisor d" says, via core/time_scaling.hpp). `seed` is
// the run seed: derive streams from it with Rng::derive(seed, "<algo>/<purpose>") and seed torch's generator
// the same way.
struct AgentContext {
  const EnvSpec& spec;
  const Config& config;
  uint64_t seed = 0;
};

struct AgentFactoryEntry {
  std::string name;
  std::string description;
  std::function<std::unique_ptr<Agent>(const AgentContext&)> make;
  // Config values the agent needs from other sections unless the user sets them (the hierarchies need the goal
  // tasks' hierarchy view: env.goal_view = hierarchy). Applied before the env is built.
  std::vector<std::pair<std::string, std::string>> config_defaults = {};
};

std::unique_ptr<Agent> make_agent(const std::string& name, const AgentContext& ctx);
// The entry named `name`; UsageError listing the known names (with a did-you-mean hint) if there is none.
AgentFactoryEntry find_agent(const std::string& name);
std::vector<AgentFactoryEntry> list_agents();

// Entries each agent family contributes (src/algo/acer/acer_registry.cpp, src/algo/baselines/baseline_registry.cpp,
// src/algo/random_agent.cpp).
std::vector<AgentFactoryEntry> reference_agents();    // random
std::vector<AgentFactoryEntry> acer_family_agents();  // acer, acer-n, acerac, acerac2020, susacer
std::vector<AgentFactoryEntry> baseline_agents();     // sac, td3, ppo, cdau

}  // namespace finerl
