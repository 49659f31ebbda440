// ACER (Wawrzynski 2009) as the TNNLS / ICONIP baseline, as the authors' code (lychanl/acerac) runs it
// (docs/algorithms.md, "Formulas"):
//   trajectory s_0, a_0, ..., s_L with L = min(1 + Geometric(1 - lambda), episode end, buffer end)
//   delta_k = r_k + gamma (1 - done_k) V(s_{k+1}) - V(s_k)
//   c_k     = min(prod_{i<=k} pi(a_i|s_i) / pi_old_i, b)          hard-truncated cumulative ratio
//   d       = sum_{k<L} gamma^k delta_k c_k
//   actor: minimise -ln pi(a_0|s_0) d + L(s_0);  critic: minimise -V(s_0) d   (gradients at the first state)
#include "finerl/algo/acer.hpp"

#include <cmath>

#include "finerl/core/error.hpp"
#include "finerl/core/time_scaling.hpp"

namespace finerl::acer {

AcerConfig AcerConfig::from(const Config& c, const EnvSpec& spec) {
  // TNNLS ACER at d = 1 (Tables II, VI; beta from the authors' runs; docs/presets.md).
  const CommonConfig defaults{
      .std = 0.3, .actor_lr = 1e-5, .critic_lr = 1e-5, .b = 2.0, .beta = 0.001, .learning_starts = 1000};
  const TimeScaling ts{spec.time_divisor};
  const AcerConfig d;
  AcerConfig r{.common = CommonConfig::from(c, "acer", defaults, spec)};
  r.lambda = ts.lambda(c.get_double("acer.lambda", d.lambda, Range::half_open(0.0, 1.0)));
  r.max_len = ts.steps(c.get_int("acer.max_len", d.max_len, Range::non_negative()));  // base steps, x d
  return r;
}

Losses acer_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic, const torch::Tensor& std,
                   double gamma, double b, double beta) {
  const int64_t n = w.action.size(1);
  torch::Tensor d, c;
  {
    torch::NoGradGuard no_grad;
    // Windows are padded to the longest of the batch (often several times the mean length): only the real
    // states go through the networks.
    const int64_t B = w.action.size(0);
    const auto k1 = torch::arange(n + 1, w.length.options()).unsqueeze(0);
    const auto rows_v = (k1 <= w.length.unsqueeze(1)).view(-1).nonzero().squeeze(1);  // s_0..s_L
    const auto rows_a =
        (k1.narrow(1, 0, n) < w.length.unsqueeze(1)).view(-1).nonzero().squeeze(1);  // s_0..s_{L-1}
    auto mean = torch::zeros({B * n, w.action.size(2)}, w.action.options());
    mean.index_copy_(0, rows_a,
                     actor.forward(w.obs.narrow(1, 0, n).reshape({B * n, -1}).index_select(0, rows_a)));
    mean = mean.view({B, n, -1});  // [B, n, act]
    const auto log_ratio = (gaussian_log_density(w.action, mean, std) - w.behaviour.select(2, 0)) * w.mask;
    c = torch::clamp_max(ratio_from_log(torch::cumsum(log_ratio, 1)), b);  // c_k, hard truncation
    auto v = torch::zeros({B * (n + 1)}, w.reward.options());
    v.index_copy_(0, rows_v,
                  critic.forward(w.obs.reshape({B * (n + 1), -1}).index_select(0, rows_v)).squeeze(-1));
    v = v.view({B, n + 1});  // V(s_0..s_L), zero on padding
    const auto k = torch::arange(n, w.length.options()).unsqueeze(0);
    const auto last = (k == (w.length.unsqueeze(1) - 1)).to(w.reward.scalar_type());
    const auto done = w.terminal.unsqueeze(1) * last;
    const auto delta = w.reward + gamma * (1.0 - done) * v.narrow(1, 1, n) - v.narrow(1, 0, n);
    const auto disc = torch::pow(gamma, torch::arange(n, w.reward.options())).unsqueeze(0);
    d = (disc * delta * c * w.mask).sum(1);  // [B]
  }
  const auto s0 = w.obs.select(1, 0);
  const auto mean0 = actor.forward(s0);
  const auto logp0 = gaussian_log_density(w.action.select(1, 0), mean0, std);
  Losses out;
  out.actor = (-logp0 * d + bound_penalty(mean0, beta)).mean();
  out.critic = (-critic.forward(s0).squeeze(-1) * d).mean();
  out.rho = c.masked_select(w.mask > 0.5);
  out.d = d;
  return out;
}

AcerAgent::AcerAgent(const AgentContext& ctx, const AcerConfig& cfg)
    : core_(ctx, "acer", cfg.common, 0, 1), lambda_(cfg.lambda) {
  // Cap of the geometric length: P(L > cap) = lambda^(cap - 2) ~ e^-10 for the auto value.
  max_len_ = cfg.max_len > 0 ? static_cast<int>(cfg.max_len)
                             : 1 + static_cast<int>(std::ceil(10.0 / (1.0 - lambda_)));
  lengths_.resize(static_cast<size_t>(cfg.common.batch_size));
}

void AcerAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  core_.act_white(obs, explore, action);  // a ~ N(A(s), sigma^2 I)
}

UpdateStats AcerAgent::update() {
  UpdateStats s;
  auto& c = core_;
  if (!c.replay->can_sample()) return s;
  int longest = 1;
  for (auto& l : lengths_) {  // 1 + Geometric(1 - lambda): support {2, 3, ...}, capped
    l = static_cast<int32_t>(std::min<int64_t>(1 + c.replay_rng.geometric(1.0 - lambda_), max_len_));
    longest = std::max(longest, static_cast<int>(l));
  }
  WindowRequest req;
  req.batch = static_cast<int>(c.cfg.batch_size);
  req.max_len = longest;
  req.lengths = lengths_;
  c.replay->sample_windows(req, c.replay_rng, c.window);
  c.transform_window();
  const auto w = window_tensors(c.window, c.obs_dim, c.act_dim, 1);
  const auto l = acer_losses(w, *c.actor, *c.critic, c.std_t, c.cfg.gamma, c.cfg.b, c.cfg.beta);
  c.step(l.actor, l.critic);
  c.finish_stats(s, l);
  s.add("window_len", w.length.to(torch::kFloat64).mean().item<double>());
  return s;
}

}  // namespace finerl::acer
