#include "finerl/algo/baseline_common.hpp"

#include <cmath>
#include <cstring>

#include "finerl/core/error.hpp"
#include "finerl/nn/io.hpp"

namespace finerl::baseline {

TwinQImpl::TwinQImpl(const TwinQSpec& spec, at::Generator& gen) : spec_(spec) {
  nn::MlpSpec m;
  m.in = spec.obs_dim + spec.act_dim;
  m.hidden = spec.hidden;
  m.out = 1;
  m.activation = spec.activation;
  m.init = spec.init;
  q1_ = register_module("q1", nn::Mlp(m, gen));
  q2_ = register_module("q2", nn::Mlp(m, gen));
}

torch::Tensor TwinQImpl::head(const torch::Tensor& x) const {
  auto q = x.squeeze(-1);
  return spec_.negative ? torch::log_sigmoid(q) : q;
}

std::pair<torch::Tensor, torch::Tensor> TwinQImpl::forward(const torch::Tensor& obs,
                                                           const torch::Tensor& act) {
  const auto x = torch::cat({obs, act}, 1);
  return {head(q1_->forward(x)), head(q2_->forward(x))};
}

torch::Tensor TwinQImpl::min_q(const torch::Tensor& obs, const torch::Tensor& act) {
  auto [a, b] = forward(obs, act);
  return torch::min(a, b);
}

torch::Tensor TwinQImpl::q1(const torch::Tensor& obs, const torch::Tensor& act) {
  return head(q1_->forward(torch::cat({obs, act}, 1)));
}

void set_requires_grad(torch::nn::Module& m, bool on) {
  for (auto& p : m.parameters()) p.requires_grad_(on);
}

const torch::Tensor& Row::set(std::span<const float> x) {
  if (static_cast<int64_t>(x.size()) != t_.size(1))
    throw UsageError("observation has " + std::to_string(x.size()) + " entries, the agent expects " +
                     std::to_string(t_.size(1)));
  std::memcpy(t_.data_ptr<float>(), x.data(), x.size_bytes());
  return t_;
}

void copy_out(const torch::Tensor& t, std::span<float> out) {
  const auto c = t.contiguous();
  if (static_cast<size_t>(c.numel()) != out.size())
    throw UsageError("action buffer has " + std::to_string(out.size()) + " entries, the policy produces " +
                     std::to_string(c.numel()));
  std::memcpy(out.data(), c.data_ptr<float>(), out.size_bytes());
}

TransitionTensors as_tensors(TransitionBatch& b, int64_t obs_dim, int64_t act_dim) {
  const int64_t n = b.batch;
  const auto f = torch::TensorOptions().dtype(torch::kFloat32);
  return {torch::from_blob(b.obs.data(), {n, obs_dim}, f), torch::from_blob(b.action.data(), {n, act_dim}, f),
          torch::from_blob(b.reward.data(), {n}, f), torch::from_blob(b.next_obs.data(), {n, obs_dim}, f),
          torch::from_blob(b.terminal.data(), {n}, f)};
}

std::vector<int64_t> read_hidden(const Config& c, const std::string& key, const std::vector<int64_t>& def) {
  auto h = c.get_int_list(key, def, Range::at_least(1));
  if (h.empty()) throw ConfigError(key + " = [] is out of range: must list at least one hidden layer size");
  return h;
}

void add_off_policy_fields(nn::StateFields& f, OffPolicyState& state, ReplayBuffer& replay,
                           at::Generator& gen) {
  f.generator("agent/generator", gen)
      .object("agent/replay", replay)
      .rng("agent/rng/explore", state.explore)
      .rng("agent/rng/replay", state.replay)
      .value("agent/steps", state.steps)
      .value("agent/updates", state.updates);
}

}  // namespace finerl::baseline
