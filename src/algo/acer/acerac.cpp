// ACERAC, TNNLS version (Algorithm 1; docs/algorithms.md, "Formulas"). Behaviour: a_t = A(s_t) + xi_t with
// AR(1) noise xi (eq. 4); stored per step: the actor mean A(s_t; theta_t). For a window j..j+L-1 (L <= n, cut
// at episode ends):
//   X_{j-1}   = a_{j-1} - A(s_{j-1}; theta)       (current actor, detached; absent at an episode start)
//   u_{j-1}   = A(s_j) + alpha X_{j-1}            (episode start: u_{j-1} = a_j, TNNLS eq. 30)
//   u_{j+L-1} = A(s_{j+L}) + alpha (a_{j+L-1} - A(s_{j+L-1}))
//   d   = sum_{i<L} gamma^i r_{j+i} + gamma^L W(u_{j+L-1}, s_{j+L}) [0 if terminal] - W(u_{j-1}, s_j)  (line 7)
//   rho = psi_b(pi(a_j..a_{j+L-1} | s, X_{j-1}; theta) / pi_old), with the L-step marginals         (line 8)
//   actor ascent:  grad ln pi * d rho + gamma^L grad_theta W(u_{j+L-1}(theta), s_{j+L}) rho
//                  - grad L(s_j)                                                                     (line 9)
//   critic ascent: grad_nu W(u_{j-1}, s_j) d rho                                                     (line 10)
// ln pi uses the O(L) factorised AR(1) density (explore/density.hpp has the dense reference it equals).
#include "finerl/algo/acerac.hpp"

#include <cmath>

#include "finerl/core/time_scaling.hpp"

namespace finerl::acer {

AceracConfig AceracConfig::from(const Config& c, const EnvSpec& spec) {
  // The TNNLS runs' parameters.json in lychanl/acerac (docs/presets.md).
  const CommonConfig defaults{
      .std = 0.4, .actor_lr = 1e-5, .critic_lr = 1e-4, .b = 2.0, .beta = 0.1, .learning_starts = 10000};
  const TimeScaling ts{spec.time_divisor};
  const AceracConfig d;
  AceracConfig r{.common = CommonConfig::from(c, "acerac", defaults, spec)};
  r.n = ts.steps(c.get_int("acerac.n", d.n, Range::closed(1, 10000)));
  r.alpha = ts.alpha(c.get_double("acerac.alpha", d.alpha, Range::half_open(0.0, 1.0)));
  r.compat_length_scaling = c.get_bool("acerac.compat_length_scaling", d.compat_length_scaling);
  r.compat_reward_discount_shift =
      c.get_bool("acerac.compat_reward_discount_shift", d.compat_reward_discount_shift);
  return r;
}

namespace {
// x[b, L_b] for x [B, T, D] and per-row indices idx [B].
torch::Tensor at_index(const torch::Tensor& x, const torch::Tensor& idx) {
  return x.gather(1, idx.view({-1, 1, 1}).expand({x.size(0), 1, x.size(2)})).squeeze(1);
}
}  // namespace

Losses acerac_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                     const torch::Tensor& std, const AceracParams& p) {
  const int64_t n = w.action.size(1);
  const auto& L = w.length;
  const auto Lf = L.to(w.reward.scalar_type());
  // One actor forward over s_j .. s_{j+n} (with gradient: ln pi and u_{j+L-1} need it).
  const auto A = actor.forward(w.obs);  // [B, n + 1, act]
  const auto A_win = A.narrow(1, 0, n);
  torch::Tensor X_prev;
  {
    torch::NoGradGuard no_grad;
    X_prev = (w.prev_action - actor.forward(w.prev_obs)) * w.has_prev.unsqueeze(1);  // X_{j-1}, current theta
  }
  // Sequence log-densities (L-step marginals: masked sums of the causal factors).
  const auto logp_now =
      (ar1_step_log_density(w.action - A_win, X_prev, w.has_prev, p.alpha, std) * w.mask).sum(1);
  const auto xi_old_prev = (w.prev_action - w.prev_behaviour) * w.has_prev.unsqueeze(1);
  const auto logp_old =
      (ar1_step_log_density(w.action - w.behaviour, xi_old_prev, w.has_prev, p.alpha, std) * w.mask).sum(1);
  const auto rho = soft_truncate(ratio_from_log(logp_now.detach() - logp_old), p.b);

  // Noise-values: u_{j-1} (detached; its theta-derivative is ignored) and u_{j+L-1}(theta).
  const auto a0 = w.action.select(1, 0);
  const auto hp = w.has_prev.unsqueeze(1);
  const auto u_prev = hp * (A.select(1, 0).detach() + p.alpha * X_prev) + (1.0 - hp) * a0;
  const auto u_last = at_index(A, L) + p.alpha * (at_index(w.action, L - 1) - at_index(A, L - 1));
  const auto s0 = w.obs.select(1, 0);
  const auto sL = at_index(w.obs, L);
  // Two critic passes of B rows, not one of 2B: the critic loss differentiates W_prev only and the actor loss
  // W_last only, so a joint pass would backpropagate B rows of zeros through each of them.
  const auto W_prev = critic.forward(torch::cat({s0, u_prev}, 1)).squeeze(-1);
  const auto W_last = critic.forward(torch::cat({sL, u_last}, 1)).squeeze(-1);

  const auto gL = torch::pow(p.gamma, Lf);
  const auto boot = gL * (1.0 - w.terminal);
  auto rsum = discounted_sum(w.reward, p.gamma);
  if (p.compat_reward_discount_shift) rsum = rsum * p.gamma;
  const auto d = (rsum + boot * W_last.detach() - W_prev).detach();
  const auto scale = p.compat_length_scaling ? 1.0 / Lf : torch::ones_like(Lf);
  const auto dr = d * rho * scale;

  torch::Tensor penalty;
  if (p.compat_length_scaling)  // authors: mean over the window's states
    penalty = (bound_penalty(A_win, p.beta) * w.mask).sum(1) / Lf;
  else  // Alg. 1 line 9: L(s_j, theta)
    penalty = bound_penalty(A.select(1, 0), p.beta);
  Losses out;
  out.actor = (-(logp_now * dr + boot * W_last * rho) + penalty).mean();
  out.critic = (-W_prev * dr).mean();
  out.rho = rho;
  out.d = d;
  return out;
}

AceracAgent::AceracAgent(const AgentContext& ctx, const AceracConfig& cfg)
    : core_(ctx, "acerac", cfg.common, static_cast<int>(ctx.spec.action.dim()),
            static_cast<int>(ctx.spec.action.dim())),
      n_(static_cast<int>(cfg.n)),
      params_{.alpha = cfg.alpha,
              .gamma = cfg.common.gamma,
              .b = cfg.common.b,
              .beta = cfg.common.beta,
              .compat_length_scaling = cfg.compat_length_scaling,
              .compat_reward_discount_shift = cfg.compat_reward_discount_shift},
      noise_(Ar1Spec{cfg.alpha, std::vector<double>(ctx.spec.action.dim(), cfg.common.std)}),
      xi_(ctx.spec.action.dim()) {
  core_.fields.object("agent/noise", noise_);
}

void AceracAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  core_.act_ar1(obs, explore, action, noise_, xi_);  // a_t = A(s_t) + xi_t, xi AR(1) (TNNLS eq. 4)
}

UpdateStats AceracAgent::update() {
  UpdateStats s;
  auto& c = core_;
  if (!c.replay->can_sample()) return s;
  const auto w = c.sample_windows(n_);
  const auto l = acerac_losses(w, *c.actor, *c.critic, c.std_t, params_);
  c.step(l.actor, l.critic);
  c.finish_stats(s, l);
  return s;
}

}  // namespace finerl::acer
