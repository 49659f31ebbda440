#pragma once
// TD3 (Fujimoto et al. 2018): twin critics, delayed actor updates, target policy smoothing. CleanRL defaults.
// Torch-free header: config and factory; the agent class is in td3_agent.hpp.
#include <cstdint>
#include <memory>
#include <vector>

#include "finerl/algo/registry.hpp"

namespace finerl {

struct Td3Config {                           // effective values (time-divisor scaling applied by from())
  double gamma = 0.99;                       // td3.gamma (base), gamma^(1/d) per env step
  double tau = 0.005;                        // td3.tau
  double actor_lr = 3e-4, critic_lr = 3e-4;  // td3.lr sets both
  double adam_eps = 1e-8;
  int batch_size = 256;
  int64_t buffer_size = 1'000'000;   // x d
  int64_t learning_starts = 25'000;  // x d (CleanRL)
  int64_t update_every = 1;          // x d
  int64_t gradient_steps = 1;
  int64_t policy_delay = 2;        // td3.policy_delay: actor + target update every k critic updates
  double exploration_noise = 0.1;  // td3.exploration_noise: behaviour N(0, s^2) in [-1, 1] units
  double policy_noise = 0.2;       // td3.policy_noise: target smoothing noise std
  double noise_clip = 0.5;         // td3.noise_clip
  bool random_warmup = true;       // uniform actions until the first update
  double reward_scale = 1.0;
  std::vector<int64_t> actor_hidden = {256, 256}, critic_hidden = {256, 256};
  static Td3Config from(const Config& c, const EnvSpec& spec);
};

std::unique_ptr<Agent> make_td3_agent(const AgentContext& ctx);

}  // namespace finerl
