#pragma once
// Continuous Deep Advantage Updating (Tallec, Blier, Ollivier 2019; docs/baselines.md, "CDAU"). Torch-free
// header: config and factory; the agent class is in cdau_agent.hpp.
#include <cstdint>
#include <memory>
#include <vector>

#include "finerl/algo/registry.hpp"

namespace finerl {

struct CdauConfig {     // effective values (time-divisor scaling applied by from())
  double gamma = 0.99;  // cdau.gamma: discount per BASE control period; gamma^(1/d) = gamma_phys^dt per step
  double dt = 0.0;      // the algorithm's time step (s): cdau.dt / d if cdau.dt > 0, else the env's spec.dt
  double lr = 0.01;     // cdau.lr: base step size; RMSprop runs with lr * dt and alpha = 1 - dt
  double actor_lr = 0.01, critic_lr = 0.01;  // cdau.actor_lr / cdau.critic_lr (base, default cdau.lr)
  double theta = 7.5;                        // cdau.theta: OU mean reversion (1/s)
  double sigma = 1.5;                        // cdau.sigma: OU diffusion
  bool ou_euler = false;  // cdau.ou_euler: Euler OU step as in the CDAU code (default: exact step)
  int batch_size = 256;
  int64_t buffer_size = 1'000'000;   // x d
  int64_t learning_starts = 10'000;  // x d
  int64_t update_every = 1;  // NOT scaled with d: the step sizes scale with dt instead (Tallec et al.)
  int64_t gradient_steps = 1;
  double tau = 1.0;  // cdau.tau: Polyak coefficient of the V target (1 = no target lag, as the CDAU README)
  std::vector<int64_t> hidden = {256, 256};  // cdau.hidden (Linear -> LayerNorm -> ReLU blocks)
  bool layer_norm = true;                    // cdau.layer_norm
  double reward_scale = 1.0;
  static CdauConfig from(const Config& c, const EnvSpec& spec);
};

std::unique_ptr<Agent> make_cdau_agent(const AgentContext& ctx);

}  // namespace finerl
