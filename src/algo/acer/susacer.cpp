// SusACER (ICONIP 2023). Behaviour at env step t (explore/sustain.hpp):
//   E_t = E_0 + (1 - E_0) min(t / T_E, 1),  p_t = 1 / E_t                              (eq. 11, eq. 1)
//   a~ ~ pi_a(.|s_t) = N(A(s_t), sigma_t^2),  sigma_t = sigma / sqrt(E_t)                          (§4.2)
//   a_t = a_{t-1} with probability 1 - p_t (never at an episode start or once L_max = n is reached), else a~.
// Stored per step: ln pi_env(a_t) (ln(1 - p_t) if sustained, ln p_t + ln pi_a(a_t) if chosen, ln pi_a(a_t) if
// forced), ln pi_a(a~), the step kind; decision steps (not sustained) are flagged so windows start there.
// Update on a window tau..tau+L-1 starting at a decision step, with the CURRENT p = 1/E_t and std sigma_t:
//   per-step ratio (eq. 3/4): k = 0: pi_a(a_0)/pi_a,old(a_0); sustained: (1 - p)/(1 - p_k);
//                             chosen: (p/p_k) pi_a(a_k)/pi_a,old(a_k); forced: pi_a(a_k)/pi_a,old(a_k)
//   IS^m = prod_{k<m} ratio_k, rho^m = psi_b(IS^m), A^m as eq. 9, d = (1/n) sum_m A^m rho^m         (Alg. 1)
//   actor ascent grad ln pi_a(a_tau|s_tau) d - grad L(s_tau);  critic ascent grad V(s_tau) d.
// susacer_losses writes them in LibTorch; the update runs susacer_gradients, the same on the flat-buffer engine
// (gradients by hand, tested against autograd on susacer_losses).
#include "finerl/algo/susacer.hpp"

#include <cmath>

#include "finerl/core/time_scaling.hpp"

namespace finerl::acer {

SusacerConfig SusacerConfig::from(const Config& c, const EnvSpec& spec) {
  // The authors' defaults/susacer.
  const CommonConfig defaults{
      .std = 0.4, .actor_lr = 3e-5, .critic_lr = 1e-4, .b = 3.0, .beta = 0.1, .learning_starts = 10000};
  const TimeScaling ts{spec.time_divisor};
  const SusacerConfig d;
  SusacerConfig r{.common = CommonConfig::from(c, "susacer", defaults, spec)};
  r.n = ts.steps(c.get_int("susacer.n", d.n, Range::closed(1, 10000)));
  r.e0 = c.get_double("susacer.e0", d.e0, Range::at_least(1.0));
  r.t_e = static_cast<double>(ts.steps(1)) * c.get_double("susacer.t_e", d.t_e, Range::positive());
  r.compat_constant_std = c.get_bool("susacer.compat_constant_std", d.compat_constant_std);
  r.compat_decision_fraction = c.get_bool("susacer.compat_decision_fraction", d.compat_decision_fraction);
  return r;
}

Losses susacer_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                      const torch::Tensor& std, const SusacerParams& p) {
  const int64_t n = w.action.size(1);
  torch::Tensor d, rho;
  {
    torch::NoGradGuard no_grad;
    const auto mean = actor.forward(w.obs.narrow(1, 0, n));
    const auto logpa = gaussian_log_density(w.action, mean, std);  // ln pi_a(a_k | s_k; theta), current std
    const auto kind = w.behaviour.select(2, kKind);
    const auto sustained = (kind > 0.5) & (kind < 1.5);
    const auto chosen = kind < 0.5;
    // ln(1 - p) for p -> 1 goes to -inf: floor it so the clamp below gives a ratio of ~0, never NaN.
    const double log_keep = std::log(std::max(1.0 - p.p, 1e-30));
    auto log_now = torch::where(sustained, torch::full_like(logpa, log_keep),
                                logpa + chosen.to(logpa.scalar_type()) * std::log(p.p));
    auto log_old = w.behaviour.select(2, kLogPiEnv).clone();
    // The first step of the trajectory is a decision step: its ratio is the plain pi_a ratio (eq. 3).
    log_now.select(1, 0).copy_(logpa.select(1, 0));
    log_old.select(1, 0).copy_(w.behaviour.select(2, kLogPiA).select(1, 0));
    const auto log_is = torch::cumsum((log_now - log_old) * w.mask, 1) + p.log_weight;
    rho = soft_truncate(ratio_from_log(log_is), p.b);  // rho^m, m = 1..n (eq. 10)
    const auto v = critic.forward(w.obs).squeeze(-1);
    const auto adv = n_step_advantages(w.reward, v, w.length, w.terminal, p.gamma);  // eq. 9
    d = (adv * rho).mean(1);                                                         // Alg. 1 line 6
  }
  const auto s0 = w.obs.select(1, 0);
  const auto mean0 = actor.forward(s0);
  const auto logp0 = gaussian_log_density(w.action.select(1, 0), mean0, std);
  Losses out;
  out.actor = (-logp0 * d + bound_penalty(mean0, p.beta)).mean();
  out.critic = (-critic.forward(s0).squeeze(-1) * d).mean();
  out.rho = rho.select(1, n - 1);
  out.d = d;
  return out;
}

LossStats susacer_gradients(const WindowBatch& w, const DenseNets& nets, double std, const SusacerParams& p,
                            WhiteWindowScratch& s, std::span<float> actor_grad,
                            std::span<float> critic_grad) {
  white_window_forward(w, nets, std, s);
  // susacer_losses' per-step log-ratios (eq. 3/4), from ln pi_a of the current actor and std.
  const double log_keep = std::log(std::max(1.0 - p.p, 1e-30)), log_p = std::log(p.p);
  const auto n = static_cast<size_t>(w.max_len);
  for (size_t r = 0; r < static_cast<size_t>(w.batch) * n; ++r) {
    const float* beh = &w.behaviour[r * kSusBehaviourDim];
    if (r % n == 0) {  // the trajectory's first step: a decision step, the plain pi_a ratio
      s.log_ratio[r] = s.logpa[r] - beh[kLogPiA];
      continue;
    }
    const float kind = beh[kKind];
    const bool sustained = kind > 0.5f && kind < 1.5f, chosen = kind < 0.5f;
    const double now = sustained ? log_keep : s.logpa[r] + (chosen ? log_p : 0.0);
    s.log_ratio[r] = now - beh[kLogPiEnv];
  }
  return white_window_gradients(w, nets, {std, p.gamma, p.b, p.beta, p.log_weight}, s, actor_grad,
                                critic_grad);
}

SusacerAgent::SusacerAgent(const AgentContext& ctx, const SusacerConfig& cfg)
    : core_(ctx, "susacer", cfg.common, 0, kSusBehaviourDim),
      n_(static_cast<int>(cfg.n)),
      constant_std_(cfg.compat_constant_std),
      decision_fraction_(cfg.compat_decision_fraction),
      sustain_(SustainSchedule{cfg.e0, cfg.t_e}, n_),  // L_max = n
      last_action_(ctx.spec.action.dim(), 0.0f) {
  core_.fields.object("agent/sustain", sustain_)
      .vector("agent/last_action", last_action_)
      .flag("agent/last_flagged", last_flagged_)
      .value("agent/decisions", decisions_);
}

double SusacerAgent::behaviour_std() const {
  const double std = core_.cfg.std;
  return constant_std_ ? std : std / std::sqrt(expected_duration());
}

void SusacerAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  auto& c = core_;
  c.actor_mean(obs, c.mean_buf);
  if (!explore) {  // evaluation: A(s), no noise, no sustain
    std::copy(c.mean_buf.begin(), c.mean_buf.end(), action.begin());
    return;
  }
  const SustainDecision dec = sustain_.step(c.env_steps, c.explore_rng);
  const double sigma_t = behaviour_std();
  // A fresh a~ is drawn every step (also when it is discarded), so the stream does not depend on the
  // decisions.
  const double logpa = c.sample_gaussian(sigma_t, action);
  double log_env = logpa;
  if (dec.kind == SustainKind::Sustained) {
    std::copy(last_action_.begin(), last_action_.end(), action.begin());
    log_env = std::log(1.0 - dec.p);
  } else if (dec.kind == SustainKind::Chosen) {
    log_env = std::log(dec.p) + logpa;
  }
  c.behaviour[kLogPiEnv] = static_cast<float>(log_env);
  c.behaviour[kLogPiA] = static_cast<float>(logpa);
  c.behaviour[kKind] = static_cast<float>(static_cast<int>(dec.kind));
  last_flagged_ = !dec.sustained();
  std::copy(action.begin(), action.end(), last_action_.begin());
  c.note_acting(action);
}

void SusacerAgent::observe(const Transition& t) {
  if (last_flagged_) ++decisions_;
  core_.push(t, last_flagged_);
}

UpdateStats SusacerAgent::update() {
  UpdateStats s;
  auto& c = core_;
  if (!c.replay->can_sample()) return s;
  const auto& w = c.sample_window_batch(n_, /*flagged_starts=*/true);  // starts at decisions (T_a)
  const double e_now = expected_duration();
  SusacerParams p{
      .gamma = c.cfg.gamma, .b = c.cfg.b, .beta = c.cfg.beta, .p = 1.0 / e_now, .log_weight = 0.0};
  // Compat: K/N, approximated by the share of decision steps among all steps pushed so far.
  if (decision_fraction_ && c.env_steps > 0)
    p.log_weight = std::log(static_cast<double>(decisions_) / static_cast<double>(c.env_steps));
  const auto l = susacer_gradients(w, c.dense_nets(), behaviour_std(), p, scratch_, c.actor_grad_span(),
                                   c.critic_grad_span());
  c.step_flat();
  c.finish_stats(s, l);
  s.add("expected_duration", e_now);
  return s;
}

}  // namespace finerl::acer
