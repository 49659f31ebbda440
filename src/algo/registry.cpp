#include "finerl/algo/registry.hpp"

#include <algorithm>

#include "finerl/core/error.hpp"
#include "finerl/hrl/hierarchy.hpp"

namespace finerl {

std::vector<AgentFactoryEntry> list_agents() {
  std::vector<AgentFactoryEntry> all;
  // The registry is the composition root: it also lists the goal-conditioned hierarchies of the layer above
  // (hrl/), which build their levels on the baselines' SAC.
  for (auto family : {reference_agents, acer_family_agents, baseline_agents, hrl::hrl_agents})
    for (auto& e : family()) all.push_back(std::move(e));
  return all;
}

AgentFactoryEntry find_agent(const std::string& name) {
  auto all = list_agents();
  std::vector<std::string> names;
  for (auto& e : all) {
    if (e.name == name) return std::move(e);
    names.push_back(e.name);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  const auto hint = did_you_mean(name, names);
  throw UsageError("unknown algorithm '" + name + "'" + (hint ? " (did you mean '" + *hint + "'?)" : "") +
                   "; known algorithms: " + known);
}

std::unique_ptr<Agent> make_agent(const std::string& name, const AgentContext& ctx) {
  return find_agent(name).make(ctx);
}

}  // namespace finerl
