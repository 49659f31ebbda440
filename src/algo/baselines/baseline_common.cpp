#include "finerl/algo/baseline_common.hpp"

#include <cmath>
#include <cstring>

#include "finerl/core/error.hpp"
#include "finerl/nn/io.hpp"

namespace finerl::baseline {

void reinit_mlp(nn::Mlp& m, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  std::vector<torch::nn::LinearImpl*> linears;
  for (const auto& mod : m->modules(/*include_self=*/false))
    if (auto* lin = mod->as<torch::nn::LinearImpl>()) linears.push_back(lin);
  const auto& spec = m->spec();
  for (size_t i = 0; i < linears.size(); ++i) {
    auto& w = linears[i]->weight;
    auto& b = linears[i]->bias;
    const double fan_in = static_cast<double>(w.size(1));
    if (spec.init == nn::Init::TorchDefault) {
      const double bound =
          1.0 / std::sqrt(fan_in);  // kaiming_uniform(a = sqrt 5) and the bias rule of Linear
      w.uniform_(-bound, bound, gen);
      if (b.defined()) b.uniform_(-bound, bound, gen);
    } else {
      const double gain = i + 1 == linears.size() ? spec.head_gain : 1.0;
      w.normal_(0.0, 1.0, gen);
      w.mul_(gain / w.pow(2).sum(1, /*keepdim=*/true).sqrt());
      if (b.defined()) b.zero_();
    }
  }
}

nn::Mlp make_mlp(const nn::MlpSpec& spec, at::Generator& gen) {
  nn::Mlp m(spec);
  reinit_mlp(m, gen);
  return m;
}

torch::Tensor gaussian_log_prob(const torch::Tensor& x, const torch::Tensor& mean,
                                const torch::Tensor& log_std) {
  const auto z = (x - mean) * torch::exp(-log_std);
  return (-0.5 * z.pow(2) - log_std - 0.5 * kLog2Pi).sum(-1);
}

torch::Tensor gaussian_entropy(const torch::Tensor& log_std) {
  return (log_std + 0.5 * (kLog2Pi + 1.0)).sum(-1);
}

torch::Tensor log1m_tanh_sq(const torch::Tensor& u) {
  return 2.0 * (std::log(2.0) - u - torch::nn::functional::softplus(-2.0 * u));
}

torch::Tensor tanh_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean,
                                     const torch::Tensor& log_std) {
  return gaussian_log_prob(u, mean, log_std) - log1m_tanh_sq(u).sum(-1);
}

TanhGaussianSample tanh_gaussian_sample(const torch::Tensor& mean, const torch::Tensor& log_std,
                                        at::Generator& gen) {
  const auto eps = at::normal(0.0, 1.0, mean.sizes(), gen, mean.options());
  TanhGaussianSample s;
  s.pre_tanh = mean + torch::exp(log_std) * eps;
  s.action = torch::tanh(s.pre_tanh);
  s.log_prob = tanh_gaussian_log_prob(s.pre_tanh, mean, log_std);
  return s;
}

TwinQImpl::TwinQImpl(const TwinQSpec& spec, at::Generator& gen) : spec_(spec) {
  nn::MlpSpec m;
  m.in = spec.obs_dim + spec.act_dim;
  m.hidden = spec.hidden;
  m.out = 1;
  m.activation = spec.activation;
  m.init = spec.init;
  q1_ = register_module("q1", make_mlp(m, gen));
  q2_ = register_module("q2", make_mlp(m, gen));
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

void save_off_policy(Archive& ar, const OffPolicyState& state, const ReplayBuffer& replay,
                     const at::Generator& gen) {
  nn::save_generator(ar, "agent/generator", gen);
  replay.save(ar, "agent/replay");
  ar.put_rng("agent/rng/explore", state.explore);
  ar.put_rng("agent/rng/replay", state.replay);
  ar.put("agent/steps", state.steps);
  ar.put("agent/updates", state.updates);
}

void load_off_policy(const Archive& ar, OffPolicyState& state, ReplayBuffer& replay, at::Generator& gen) {
  nn::load_generator(ar, "agent/generator", gen);
  replay.load(ar, "agent/replay");
  ar.get_rng("agent/rng/explore", state.explore);
  ar.get_rng("agent/rng/replay", state.replay);
  state.steps = ar.get<int64_t>("agent/steps");
  state.updates = ar.get<int64_t>("agent/updates");
}

}  // namespace finerl::baseline
