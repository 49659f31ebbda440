// ACER family registration: acer, acer-n, acerac, acerac2020, susacer (docs/algorithms.md).
#include "finerl/algo/acer.hpp"
#include "finerl/algo/acer_n.hpp"
#include "finerl/algo/acerac.hpp"
#include "finerl/algo/acerac2020.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/susacer.hpp"

namespace finerl {
std::vector<AgentFactoryEntry> acer_family_agents() {
  using namespace acer;
  return {
      {"acer", "ACER: random-length trajectories, hard-truncated ratios (TNNLS/ICONIP baseline)",
       [](const AgentContext& c) -> std::unique_ptr<Agent> {
         return std::make_unique<AcerAgent>(c, AcerConfig::from(c.config, c.spec));
       }},
      {"acer-n", "ACER with constant n and soft truncation (SusACER paper baseline)",
       [](const AgentContext& c) -> std::unique_ptr<Agent> {
         return std::make_unique<AcerNAgent>(c, AcerNConfig::from(c.config, c.spec));
       }},
      {"acerac", "ACERAC (TNNLS): AR(1) actions, noise-value critic W(u, s)",
       [](const AgentContext& c) -> std::unique_ptr<Agent> {
         return std::make_unique<AceracAgent>(c, AceracConfig::from(c.config, c.spec));
       }},
      {"acerac2020", "ACERAC (ICONIP 2020): AR(1) actions, V critic, average over n = 1..tau",
       [](const AgentContext& c) -> std::unique_ptr<Agent> {
         return std::make_unique<Acerac2020Agent>(c, Acerac2020Config::from(c.config, c.spec));
       }},
      {"susacer", "SusACER: sustained actions with a decreasing expected duration",
       [](const AgentContext& c) -> std::unique_ptr<Agent> {
         return std::make_unique<SusacerAgent>(c, SusacerConfig::from(c.config, c.spec));
       }},
  };
}
}  // namespace finerl
