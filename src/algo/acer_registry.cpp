// ACER family registration (issue 3). Filled in as the agents land.
#include "finerl/algo/registry.hpp"

namespace finerl {
std::vector<AgentFactoryEntry> acer_family_agents() { return {}; }
}  // namespace finerl
