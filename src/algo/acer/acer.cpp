// ACER (Wawrzynski 2009) as the TNNLS / ICONIP baseline, as the authors' code (lychanl/acerac) runs it
// (docs/algorithms.md, "Formulas"):
//   trajectory s_0, a_0, ..., s_L with L = min(1 + Geometric(1 - lambda), episode end, buffer end)
//   delta_k = r_k + gamma (1 - done_k) V(s_{k+1}) - V(s_k)
//   c_k     = min(prod_{i<=k} pi(a_i|s_i) / pi_old_i, b)          hard-truncated cumulative ratio
//   d       = sum_{k<L} gamma^k delta_k c_k
//   actor: minimise -ln pi(a_0|s_0) d + L(s_0);  critic: minimise -V(s_0) d   (gradients at the first state)
// acer_losses writes them in LibTorch; the update runs acer_gradients, the same on the flat-buffer engine
// (gradients by hand, tested against autograd on acer_losses).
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

LossStats acer_gradients(const WindowBatch& w, const DenseNets& net, double std, double gamma, double b,
                         double beta, WhiteWindowScratch& s, std::span<float> actor_grad,
                         std::span<float> critic_grad) {
  const int B = w.batch, n = w.max_len;
  const auto Bz = static_cast<size_t>(B), nz = static_cast<size_t>(n);
  const auto O = static_cast<size_t>(net.actor.in()), D = static_cast<size_t>(net.actor.out());
  // Only the real states go through the networks (windows are padded to the longest of the batch).
  size_t rows_a = 0, rows_v = 0;
  for (size_t i = 0; i < Bz; ++i) {
    rows_a += static_cast<size_t>(w.length[i]);
    rows_v += static_cast<size_t>(w.length[i]) + 1;
  }
  grow_scratch(s.states, rows_a * O);
  grow_scratch(s.value_states, rows_v * O);
  grow_scratch(s.d, Bz);
  for (size_t i = 0, ra = 0, rv = 0; i < Bz; ++i) {
    const auto L = static_cast<size_t>(w.length[i]);
    const float* row = &w.obs[i * (nz + 1) * O];
    std::copy_n(row, L * O, &s.states[ra * O]);              // s_0..s_{L-1}
    std::copy_n(row, (L + 1) * O, &s.value_states[rv * O]);  // s_0..s_L
    ra += L;
    rv += L + 1;
  }
  const float* A =
      net.actor.forward(net.actor_params, s.states.data(), static_cast<int>(rows_a), s.actor_all);
  const float* V =
      net.critic.forward(net.critic_params, s.value_states.data(), static_cast<int>(rows_v), s.critic_all);
  const double norm = -static_cast<double>(D) * (std::log(std) + 0.5 * nn::kLog2Pi);
  LossStats out;
  out.rho_max = -1.0;
  double c_sum = 0.0;
  for (size_t i = 0, ra = 0, rv = 0; i < Bz; ++i) {
    const int L = w.length[i];
    const float* Vi = V + rv;
    double log_c = 0.0, d = 0.0, gk = 1.0;
    for (int k = 0; k < L; ++k, ++ra) {
      const size_t step = i * nz + static_cast<size_t>(k);
      double q = 0.0;
      for (size_t j = 0; j < D; ++j) {
        const double z = (w.action[step * D + j] - A[ra * D + j]) / std;
        q += z * z;
      }
      log_c += -0.5 * q + norm - w.behaviour[step];  // ln prod_{i<=k} pi / pi_old
      const double c = std::min(std::exp(std::clamp(log_c, -kLogRatioClamp, kLogRatioClamp)), b);
      const bool done = k == L - 1 && w.terminal[i] > 0.0f;
      const double delta = w.reward[step] + gamma * (done ? 0.0 : Vi[k + 1]) - Vi[k];
      d += gk * delta * c;
      gk *= gamma;
      c_sum += c;
      out.rho_max = std::max(out.rho_max, c);
    }
    s.d[i] = d;
    rv += static_cast<size_t>(L) + 1;
  }
  out.rho_mean = c_sum / static_cast<double>(rows_a);
  first_state_gradients(w, net, std, beta, s, out, actor_grad, critic_grad);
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
  const auto l = acer_gradients(c.window, c.dense_nets(), c.cfg.std, c.cfg.gamma, c.cfg.b, c.cfg.beta,
                                scratch_, c.actor_grad_span(), c.critic_grad_span());
  c.step_flat();
  c.finish_stats(s, l);
  double len = 0.0;
  for (const int32_t L : c.window.length) len += L;
  s.add("window_len", len / static_cast<double>(c.window.length.size()));
  return s;
}

}  // namespace finerl::acer
