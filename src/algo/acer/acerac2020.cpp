// ACERAC, ICONIP 2020 version (eq. 13-15). Same AR(1) behaviour and stored means as the TNNLS version; critic
// V(s). For a window i..i+L-1 and every n = 1..tau:
//   d_i^n = (sum_{k<n} gamma^k r_{i+k} + gamma^n V(s_{i+n}) [0 if terminal] - V(s_i)) psi_b(pi^n / pi_old^n),
//   with pi^n the n-step sequence density (the first n causal factors; conditional on xi_{i-1} unless i
//   starts an episode) and d_i^n = 0 for n > L (the window was cut there);
//   actor ascent  (1/tau) sum_n grad ln pi^n d_i^n - grad L(s_i),
//   critic ascent (1/tau) sum_n grad V(s_i) d_i^n.
#include "finerl/algo/acerac2020.hpp"

#include "finerl/core/time_scaling.hpp"

namespace finerl::acer {

Acerac2020Config Acerac2020Config::from(const Config& c, const EnvSpec& spec) {
  // ICONIP 2020 Table 1 (Ant / HalfCheetah / Hopper column).
  const CommonConfig defaults{
      .std = 0.4, .actor_lr = 3e-5, .critic_lr = 6e-5, .b = 2.0, .beta = 0.001, .learning_starts = 1000};
  const TimeScaling ts{spec.time_divisor};
  const Acerac2020Config d;
  Acerac2020Config r{.common = CommonConfig::from(c, "acerac2020", defaults, spec)};
  r.n = ts.steps(c.get_int("acerac2020.n", d.n, Range::closed(1, 10000)));
  r.alpha = ts.alpha(c.get_double("acerac2020.alpha", d.alpha, Range::half_open(0.0, 1.0)));
  r.compat_length_scaling = c.get_bool("acerac2020.compat_length_scaling", d.compat_length_scaling);
  return r;
}

Losses acerac2020_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                         const torch::Tensor& std, const Acerac2020Params& p) {
  const int64_t n = w.action.size(1);
  const auto Lf = w.length.to(w.reward.scalar_type());
  const auto A = actor.forward(w.obs.narrow(1, 0, n));  // [B, n, act], with gradient
  torch::Tensor X_prev, v;
  {
    torch::NoGradGuard no_grad;
    X_prev = (w.prev_action - actor.forward(w.prev_obs)) * w.has_prev.unsqueeze(1);
    v = critic.forward(w.obs).squeeze(-1);  // V(s_i .. s_{i+n})
  }
  // Prefix log-densities ln pi^n, n = 1..tau (cumulative sums of the causal factors).
  const auto logp_now =
      torch::cumsum(ar1_step_log_density(w.action - A, X_prev, w.has_prev, p.alpha, std) * w.mask, 1);
  const auto xi_old_prev = (w.prev_action - w.prev_behaviour) * w.has_prev.unsqueeze(1);
  const auto logp_old = torch::cumsum(
      ar1_step_log_density(w.action - w.behaviour, xi_old_prev, w.has_prev, p.alpha, std) * w.mask, 1);
  const auto rho = soft_truncate(ratio_from_log(logp_now.detach() - logp_old), p.b);  // [B, n]
  const auto td = n_step_advantages(w.reward, v, w.length, w.terminal, p.gamma);      // exact for n <= L
  const auto denom =
      p.compat_length_scaling ? Lf.unsqueeze(1) : torch::full_like(Lf, static_cast<double>(n)).unsqueeze(1);
  const auto dn = (td * rho * w.mask / denom).detach();  // d_i^n / tau, zero for n > L
  torch::Tensor penalty;
  if (p.compat_length_scaling)
    penalty = (bound_penalty(A, p.beta) * w.mask).sum(1) / Lf;
  else  // eq. 14: L(s_i, theta)
    penalty = bound_penalty(A.select(1, 0), p.beta);
  const auto v0 = critic.forward(w.obs.select(1, 0)).squeeze(-1);
  Losses out;
  out.actor = (-(logp_now * dn).sum(1) + penalty).mean();
  out.critic = (-v0 * dn.sum(1)).mean();
  out.rho = rho.masked_select(w.mask > 0.5);
  out.d = dn.sum(1);
  return out;
}

Acerac2020Agent::Acerac2020Agent(const AgentContext& ctx, const Acerac2020Config& cfg)
    : core_(ctx, "acerac2020", cfg.common, 0, static_cast<int>(ctx.spec.action.dim())),
      n_(static_cast<int>(cfg.n)),
      params_{.alpha = cfg.alpha,
              .gamma = cfg.common.gamma,
              .b = cfg.common.b,
              .beta = cfg.common.beta,
              .compat_length_scaling = cfg.compat_length_scaling},
      noise_(Ar1Spec{cfg.alpha, std::vector<double>(ctx.spec.action.dim(), cfg.common.std)}),
      xi_(ctx.spec.action.dim()) {
  core_.fields.object("agent/noise", noise_);
}

void Acerac2020Agent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  core_.act_ar1(obs, explore, action, noise_, xi_);  // a_t = A(s_t) + xi_t, xi AR(1)
}

UpdateStats Acerac2020Agent::update() {
  UpdateStats s;
  auto& c = core_;
  if (!c.replay->can_sample()) return s;
  const auto w = c.sample_windows(n_);
  const auto l = acerac2020_losses(w, *c.actor, *c.critic, c.std_t, params_);
  c.step(l.actor, l.critic);
  c.finish_stats(s, l);
  return s;
}

}  // namespace finerl::acer
