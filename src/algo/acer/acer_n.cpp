// ACER with constant n (the SusACER paper's ACER baseline, as FastACER in the authors' lychanl/acer-release;
// docs/algorithms.md, "Formulas"):
//   A^m   = sum_{k<m} gamma^k r_k + gamma^m (1 - done [m == L]) V(s_m) - V(s_0),   m = 1..n
//   IS^m  = prod_{k<m} pi(a_k|s_k) / pi_old_k,   rho^m = psi_b(IS^m) = b tanh(IS^m / b)  (soft truncation)
//   beyond a cut window (m > L) A^m and rho^m repeat their m = L values
//   d     = (1/n) sum_m A^m rho^m;  actor: -ln pi(a_0|s_0) d + L(s_0);  critic: -V(s_0) d
// acer_n_losses writes them in LibTorch; the update computes the same on the flat-buffer engine
// (white_window_forward / white_window_gradients in common.cpp, gradients by hand, tested against autograd).
#include "finerl/algo/acer_n.hpp"

#include <cmath>

#include "finerl/core/time_scaling.hpp"

namespace finerl::acer {

AcerNConfig AcerNConfig::from(const Config& c, const EnvSpec& spec) {
  // The authors' defaults/fastacer.
  const CommonConfig defaults{
      .std = 0.4, .actor_lr = 3e-5, .critic_lr = 1e-4, .b = 3.0, .beta = 0.1, .learning_starts = 10000};
  const TimeScaling ts{spec.time_divisor};
  const AcerNConfig d;
  AcerNConfig r{.common = CommonConfig::from(c, "acer-n", defaults, spec)};
  r.n = ts.steps(c.get_int("acer-n.n", d.n, Range::closed(1, 10000)));
  return r;
}

Losses acer_n_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                     const torch::Tensor& std, double gamma, double b, double beta) {
  const int64_t n = w.action.size(1);
  torch::Tensor d, rho;
  {
    torch::NoGradGuard no_grad;
    const auto mean = actor.forward(w.obs.narrow(1, 0, n));
    const auto log_ratio = (gaussian_log_density(w.action, mean, std) - w.behaviour.select(2, 0)) * w.mask;
    rho = soft_truncate(ratio_from_log(torch::cumsum(log_ratio, 1)), b);  // rho^m, m = 1..n
    const auto v = critic.forward(w.obs).squeeze(-1);
    const auto adv = n_step_advantages(w.reward, v, w.length, w.terminal, gamma);
    d = (adv * rho).mean(1);
  }
  const auto s0 = w.obs.select(1, 0);
  const auto mean0 = actor.forward(s0);
  const auto logp0 = gaussian_log_density(w.action.select(1, 0), mean0, std);
  Losses out;
  out.actor = (-logp0 * d + bound_penalty(mean0, beta)).mean();
  out.critic = (-critic.forward(s0).squeeze(-1) * d).mean();
  out.rho = rho.select(1, n - 1);
  out.d = d;
  return out;
}

LossStats acer_n_gradients(const WindowBatch& w, const DenseNets& nets, double std, double gamma, double b,
                           double beta, WhiteWindowScratch& s, std::span<float> actor_grad,
                           std::span<float> critic_grad) {
  white_window_forward(w, nets, std, s);
  // The per-step log-ratio ln pi(a_k|s_k) - ln pi_old(a_k|s_k) (behaviour: ln pi_old).
  for (size_t r = 0; r < static_cast<size_t>(w.batch) * static_cast<size_t>(w.max_len); ++r)
    s.log_ratio[r] = s.logpa[r] - w.behaviour[r];
  return white_window_gradients(w, nets, {std, gamma, b, beta}, s, actor_grad, critic_grad);
}

AcerNAgent::AcerNAgent(const AgentContext& ctx, const AcerNConfig& cfg)
    : core_(ctx, "acer-n", cfg.common, 0, 1), n_(static_cast<int>(cfg.n)) {}

void AcerNAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  core_.act_white(obs, explore, action);  // a ~ N(A(s), sigma^2 I)
}

UpdateStats AcerNAgent::update() {
  UpdateStats s;
  auto& c = core_;
  if (!c.replay->can_sample()) return s;
  const auto l = acer_n_gradients(c.sample_window_batch(n_), c.dense_nets(), c.cfg.std, c.cfg.gamma, c.cfg.b,
                                  c.cfg.beta, scratch_, c.actor_grad_span(), c.critic_grad_span());
  c.step_flat();
  c.finish_stats(s, l);
  return s;
}

}  // namespace finerl::acer
