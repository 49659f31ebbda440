#pragma once
// PPO with the clipped objective (Schulman et al. 2017), SB3/CleanRL style, TNNLS Table IV settings.
// Torch-free header: config, factory, GAE and the running observation normaliser; the agent class is in
// ppo_agent.hpp.
//
// The Trainer calls update() every `update_every` env steps; PPO sets learning_starts = update_every =
// horizon, so each update() is one whole PPO iteration (epochs x minibatches) on the rollout observe() just
// collected.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "finerl/algo/registry.hpp"
#include "finerl/algo/running_mean_std.hpp"
#include "finerl/core/archive.hpp"

namespace finerl {

struct PpoConfig {             // effective values (time-divisor scaling applied by from())
  double gamma = 0.99;         // ppo.gamma (base), gamma^(1/d) per env step
  double gae_lambda = 0.95;    // ppo.gae_lambda (TNNLS Table IV: 0.95 for every d)
  int64_t horizon = 2048;      // ppo.horizon (x d): env steps per iteration
  int64_t epochs = 10;         // ppo.epochs
  int64_t minibatch = 64;      // ppo.minibatch
  double lr = 3e-4;            // ppo.lr
  double adam_eps = 1e-5;      // ppo.adam_eps (SB3/CleanRL PPO)
  double clip = 0.2;           // ppo.clip: policy ratio clip epsilon
  double vf_clip = 0.0;        // ppo.vf_clip: value clipping coefficient (0 = off, SB3; TNNLS: 10)
  double target_kl = 0.0;      // ppo.target_kl: stop when approx KL > 1.5 target (0 = off, SB3; TNNLS: 0.01)
  double ent_coef = 0.0;       // ppo.ent_coef
  double vf_coef = 0.5;        // ppo.vf_coef
  double max_grad_norm = 0.5;  // ppo.max_grad_norm (0 = off)
  double log_std_init = 0.0;   // ppo.log_std_init: state-independent log-std, learned
  bool normalize_advantage = true;  // ppo.normalize_advantage (per minibatch)
  bool normalize_obs = false;       // ppo.normalize_obs: running mean/var, saved with the policy
  double obs_clip = 10.0;           // ppo.obs_clip
  bool clip_actions = true;   // ppo.clip_actions: send clip(a, -1, 1) to the env, learn from the raw sample
  double reward_scale = 1.0;  // ppo.reward_scale
  std::vector<int64_t> actor_hidden = {64, 64}, critic_hidden = {64, 64};  // ppo.hidden / actor_ / critic_
  std::string activation = "tanh";                                         // ppo.activation
  static PpoConfig from(const Config& c, const EnvSpec& spec);
};

std::unique_ptr<Agent> make_ppo_agent(const AgentContext& ctx);

// GAE(lambda) (Schulman et al. 2016, eq. 16) over a rollout that may hold several episodes:
//   delta_t = r_t + gamma (1 - terminated_t) V(s'_t) - V(s_t),   A_t = delta_t + gamma lambda (1 - end_t)
//   A_{t+1}
// where s'_t is the TRUE next observation (at a time-limit end: the final observation, so truncated episodes
// bootstrap), end_t marks episode ends (terminated or truncated) and the last step of the rollout has no
// A_{t+1}.
void compute_gae(std::span<const float> reward, std::span<const float> value,
                 std::span<const float> next_value, std::span<const uint8_t> terminated,
                 std::span<const uint8_t> episode_end, double gamma, double lambda,
                 std::span<float> advantage);

}  // namespace finerl
