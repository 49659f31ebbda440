// Baseline registration (docs/baselines.md): SAC, TD3, PPO, CDAU. The headers included here are torch-free,
// so this translation unit compiles fast.
#include "finerl/algo/cdau.hpp"
#include "finerl/algo/ppo.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/sac.hpp"
#include "finerl/algo/td3.hpp"

namespace finerl {
std::vector<AgentFactoryEntry> baseline_agents() {
  return {
      {"sac",
       "Soft Actor-Critic: tanh-Gaussian actor, twin critics, learned entropy temperature (SB3 defaults)",
       make_sac_agent},
      {"td3",
       "TD3: deterministic actor, twin critics, delayed actor updates, target policy smoothing (CleanRL "
       "defaults)",
       make_td3_agent},
      {"ppo",
       "PPO (clip): GAE, state-independent log-std; optional value clipping and target-KL stop (SB3 "
       "defaults)",
       make_ppo_agent},
      {"cdau",
       "Continuous Deep Advantage Updating (Tallec et al. 2019): V + dt A critic, OU noise in physical time",
       make_cdau_agent},
  };
}
}  // namespace finerl
