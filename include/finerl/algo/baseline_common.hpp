#pragma once
// Pieces the baselines (SAC, TD3, PPO, CDAU) share, written once (networks are built with the seeded
// nn::Mlp(spec, gen) constructor, the Gaussian densities are in nn/distributions.hpp):
//  * a twin Q critic (two MLPs on [s, a]) with an optional LogSigmoid "negative" head (Q <= 0, for
//    goal-conditioned HRL with rewards in {-1, 0});
//  * a batch-1 acting buffer (preallocated input tensor, copy in / copy out) and views of replay batches as
//    tensors;
//  * the checkpoint of an off-policy agent's mutable state (one key layout for SAC, TD3 and CDAU).
#include <torch/torch.h>

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "finerl/algo/agent.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/config.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/nn/distributions.hpp"
#include "finerl/nn/mlp.hpp"
#include "finerl/nn/state_fields.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl::baseline {

// The Gaussian densities and the tanh-Gaussian sample live in nn/distributions.hpp (shared with the ACER
// family); these names keep working.
using nn::gaussian_entropy;
using nn::gaussian_log_prob;
using nn::kLog2Pi;
using nn::log1m_tanh_sq;
using nn::tanh_gaussian_log_prob;
using nn::tanh_gaussian_sample;
using nn::TanhGaussianSample;

// Two independent Q(s, a) MLPs on [s, a] (clipped double Q: Fujimoto et al. 2018).
struct TwinQSpec {
  int64_t obs_dim = 0, act_dim = 0;
  std::vector<int64_t> hidden = {256, 256};
  nn::Activation activation = nn::Activation::ReLU;
  nn::Init init = nn::Init::TorchDefault;
  bool negative = false;  // Q = LogSigmoid(head) <= 0
};
class TwinQImpl : public torch::nn::Module {
 public:
  TwinQImpl(const TwinQSpec& spec, at::Generator& gen);
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& obs,
                                                  const torch::Tensor& act);  // [B] each
  torch::Tensor min_q(const torch::Tensor& obs, const torch::Tensor& act);
  torch::Tensor q1(const torch::Tensor& obs, const torch::Tensor& act);
  const TwinQSpec& spec() const { return spec_; }

 private:
  torch::Tensor head(const torch::Tensor& x) const;
  TwinQSpec spec_;
  nn::Mlp q1_{nullptr}, q2_{nullptr};
};
TORCH_MODULE(TwinQ);

// Turns gradient tracking of a module's parameters on/off (skips the critic's weight gradients during an
// actor backward pass, which only needs gradients with respect to the critic's input).
void set_requires_grad(torch::nn::Module& m, bool on);

// Preallocated [1, dim] float tensor for batch-1 acting.
class Row {
 public:
  Row() = default;
  explicit Row(int64_t dim) : t_(torch::zeros({1, dim})) {}
  const torch::Tensor& set(std::span<const float> x);
  const torch::Tensor& tensor() const { return t_; }

 private:
  torch::Tensor t_;
};
// Copies a contiguous float tensor into `out` (sizes must match).
void copy_out(const torch::Tensor& t, std::span<float> out);

// Non-owning tensor views of a TransitionBatch (valid while the batch is not resampled).
struct TransitionTensors {
  torch::Tensor obs, action, reward, next_obs, terminal;
};
TransitionTensors as_tensors(TransitionBatch& b, int64_t obs_dim, int64_t act_dim);

// Config helpers: "<algo>.<name>" network sizes, validated.
std::vector<int64_t> read_hidden(const Config& c, const std::string& key, const std::vector<int64_t>& def);

// Everything an off-policy baseline keeps besides its networks, optimisers and replay buffer.
struct OffPolicyState {
  Rng explore, replay;
  int64_t steps = 0, updates = 0;
};
// Adds `state`, the replay buffer and the agent's torch generator to an agent's state fields under agent/ (the
// keys every off-policy baseline uses: agent/generator, agent/replay, agent/rng/{explore,replay},
// agent/{steps,updates}).
void add_off_policy_fields(nn::StateFields& f, OffPolicyState& state, ReplayBuffer& replay,
                           at::Generator& gen);

}  // namespace finerl::baseline
