#pragma once
// Soft Actor-Critic (Haarnoja et al. 2018, "SAC algorithms and applications"), SB3 defaults. Torch-free
// header: the config and the factory; the agent class is in sac_agent.hpp.
#include <cstdint>
#include <memory>
#include <vector>

#include "finerl/algo/registry.hpp"

namespace finerl {

struct SacConfig {
  // Base (d = 1) values as read; scaled ones are filled in by from().
  double gamma = 0.99;  // sac.gamma, per base step; gamma^(1/d) per env step
  double tau = 0.005;   // sac.tau, Polyak coefficient per target update
  double actor_lr = 3e-4, critic_lr = 3e-4, alpha_lr = 3e-4;  // sac.lr sets all three
  double adam_eps = 1e-8;                                     // sac.adam_eps
  int batch_size = 256;                                       // sac.batch_size
  int64_t buffer_size = 1'000'000;                            // sac.buffer_size (x d)
  int64_t learning_starts = 100;                              // sac.learning_starts (x d; SB3: 100)
  int64_t update_every = 1;                                   // sac.update_every (x d)
  int64_t gradient_steps = 1;                                 // sac.gradient_steps per update call
  int64_t target_update_interval = 1;                         // sac.target_update_interval, in gradient steps
  std::vector<int64_t> actor_hidden = {256, 256},
                       critic_hidden = {256, 256};  // sac.hidden / actor_ / critic_
  bool auto_alpha = true;                           // sac.auto_alpha: learn alpha towards the target entropy
  double alpha = 1.0;               // sac.alpha: fixed alpha, or the initial value when learned (SB3: 1)
  double target_entropy = 0.0;      // sac.target_entropy; default -dim(A)
  bool negative_critic = false;     // sac.negative_critic: Q = LogSigmoid(.) <= 0
  double random_action_prob = 0.0;  // sac.random_action_prob: share of uniform-random behaviour actions
  bool random_warmup = true;        // sac.random_warmup: uniform actions until the first update (SB3)
  double reward_scale = 1.0;        // sac.reward_scale: r -> scale * r in the critic target
  double log_std_min = -20.0, log_std_max = 2.0;
  // Not config keys; set by the goal-conditioned hierarchies (docs/hrl.md), whose reference SAC (tianshou 0.3)
  // clamps the Gaussian mean to [-mean_max, mean_max] (0: no clamp) and keeps every transition's next
  // observation (each level's replay holds relabelled transitions, not trajectories).
  double mean_max = 0.0;
  int64_t final_obs_capacity = 0;  // ReplaySpec::final_obs_capacity (0: auto)

  static SacConfig from(const Config& c, const EnvSpec& spec);
};

std::unique_ptr<Agent> make_sac_agent(const AgentContext& ctx);

}  // namespace finerl
