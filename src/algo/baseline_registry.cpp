// Baseline registration (issue 5). Filled in as the agents land.
#include "finerl/algo/registry.hpp"

namespace finerl {
std::vector<AgentFactoryEntry> baseline_agents() { return {}; }
}  // namespace finerl
