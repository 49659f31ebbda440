#pragma once
// Pieces the baselines (SAC, TD3, PPO, CDAU) share, written once:
//  * deterministic (re-)initialisation of an nn::Mlp from an agent-owned generator (the Mlp constructor draws
//  from
//    torch's global generator, which agents must not depend on);
//  * diagonal Gaussian and tanh-squashed Gaussian log-densities and the reparameterised tanh-Gaussian sample;
//  * a twin Q critic (two MLPs on [s, a]) with an optional LogSigmoid "negative" head (Q <= 0, for
//  goal-conditioned
//    HRL with rewards in {-1, 0});
//  * a batch-1 acting buffer (preallocated input tensor, copy in / copy out) and views of replay batches as
//  tensors;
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
#include "finerl/nn/mlp.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl::baseline {

// Re-draws every Linear layer of `m` from `gen`, following the spec's init rule: TorchDefault = LibTorch's
// Kaiming-uniform(a = sqrt 5) weights and U(-1/sqrt(in), 1/sqrt(in)) biases; Normc = unit-norm rows x gain
// (head_gain on the last layer), zero biases. LayerNorm parameters keep their (deterministic) 1 / 0.
void reinit_mlp(nn::Mlp& m, at::Generator& gen);
nn::Mlp make_mlp(const nn::MlpSpec& spec, at::Generator& gen);

constexpr double kLog2Pi = 1.8378770664093453;

// sum_i ln N(x_i; mean_i, exp(log_std_i)^2) over the last dimension.
torch::Tensor gaussian_log_prob(const torch::Tensor& x, const torch::Tensor& mean,
                                const torch::Tensor& log_std);
// Entropy of the diagonal Gaussian, summed over the last dimension: sum_i (log_std_i + 0.5 ln(2 pi e)).
torch::Tensor gaussian_entropy(const torch::Tensor& log_std);
// ln(1 - tanh(u)^2) = 2 (ln 2 - u - softplus(-2u)), stable for large |u|.
torch::Tensor log1m_tanh_sq(const torch::Tensor& u);
// Density of a = tanh(u), u ~ N(mean, std^2): ln pi(a) = sum_i [ln N(u_i) - ln(1 - tanh(u_i)^2)]  (SAC paper,
// eq. 21).
torch::Tensor tanh_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean,
                                     const torch::Tensor& log_std);

struct TanhGaussianSample {
  torch::Tensor action;    // tanh(u), in (-1, 1)
  torch::Tensor log_prob;  // [B]
  torch::Tensor pre_tanh;  // u
};
// Reparameterised: u = mean + std * eps, eps ~ N(0, I) from `gen` (gradients flow into mean and log_std).
TanhGaussianSample tanh_gaussian_sample(const torch::Tensor& mean, const torch::Tensor& log_std,
                                        at::Generator& gen);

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
// Saves / loads `state`, the replay buffer and the agent's torch generator under agent/ (the keys every off-policy
// baseline uses: agent/generator, agent/replay, agent/rng/{explore,replay}, agent/{steps,updates}).
void save_off_policy(Archive& ar, const OffPolicyState& state, const ReplayBuffer& replay,
                     const at::Generator& gen);
void load_off_policy(const Archive& ar, OffPolicyState& state, ReplayBuffer& replay, at::Generator& gen);

}  // namespace finerl::baseline
