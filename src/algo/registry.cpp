#include "finerl/algo/registry.hpp"

#include <algorithm>

#include "finerl/core/error.hpp"

namespace finerl {

std::vector<AgentFactoryEntry> list_agents() {
  std::vector<AgentFactoryEntry> all;
  for (auto family : {reference_agents, acer_family_agents, baseline_agents})
    for (auto& e : family()) all.push_back(std::move(e));
  return all;
}

std::unique_ptr<Agent> make_agent(const std::string& name, const AgentContext& ctx) {
  const auto all = list_agents();
  for (const auto& e : all)
    if (e.name == name) return e.make(ctx);
  std::string known;
  for (const auto& e : all) known += (known.empty() ? "" : ", ") + e.name;
  throw UsageError("unknown algorithm '" + name + "'; known algorithms: " + known);
}

}  // namespace finerl
