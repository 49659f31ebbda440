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
// acerac_losses writes these losses in LibTorch; the agent's update runs acerac_gradients, the same losses
// differentiated by hand on the flat-buffer engine (tested against autograd on acerac_losses).
#include "finerl/algo/acerac.hpp"

#include <algorithm>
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

// acerac_losses differentiated by hand. Per window b (L = length, m_k = mask, D action dims, g = 1/B):
//   e_k = (xi_k - alpha xi_{k-1}) / sd_k with xi_k = a_k - A_k (xi_{-1} = X_{j-1}, detached), so
//   d ln pi / dA_k = m_k e_k / sd_k - alpha m_{k+1} e_{k+1} / sd_{k+1}   (A_k enters terms k and k + 1)
//   actor:  dA_k  = -g dr (d ln pi / dA_k) + [dW_last / du] (k = L) - alpha [dW_last / du] (k = L - 1)
//                   + g 2 beta relu(|A_k| - 1) sign(A_k)  (k = 0; every k < L with weight 1/L in compat mode)
//           with dW_last/du from the critic's input gradient at dLoss/dW_last = -g boot rho;
//   critic: dLoss/dW_prev = -g dr.
LossStats acerac_gradients(const WindowBatch& w, const DenseNets& net, std::span<const float> std_dev,
                           const AceracParams& p, AceracScratch& s, std::span<float> actor_grad,
                           std::span<float> critic_grad) {
  const int B = w.batch, n = w.max_len;
  const int O = net.actor.in(), D = net.actor.out(), C = O + D;
  const auto Bz = static_cast<size_t>(B), nz = static_cast<size_t>(n), Dz = static_cast<size_t>(D),
             Oz = static_cast<size_t>(O), Cz = static_cast<size_t>(C);
  grow_scratch(s.x_prev, Bz * Dz);
  grow_scratch(s.in_prev, Bz * Cz);
  grow_scratch(s.in_last, Bz * Cz);
  grow_scratch(s.e_over_sd, Bz * nz * Dz);
  grow_scratch(s.d_actor, Bz * (nz + 1) * Dz);
  grow_scratch(s.d_w_prev, Bz);
  grow_scratch(s.d_w_last, Bz);
  grow_scratch(s.d_in_last, Bz * Cz);
  grow_scratch(s.rho, Bz);
  grow_scratch(s.dr, Bz);
  grow_scratch(s.boot, Bz);
  grow_scratch(s.logp_now, Bz);
  const double c = std::sqrt(1.0 - p.alpha * p.alpha);
  const double g = 1.0 / B;
  double log_sd = 0.0;  // sum_i ln std_i
  for (int i = 0; i < D; ++i) log_sd += std::log(static_cast<double>(std_dev[static_cast<size_t>(i)]));

  // A(s_{j-1}; theta) without gradient, A(s_j .. s_{j+n}; theta) taped for the backward pass.
  const float* A_prev = net.actor.forward(net.actor_params, w.prev_obs.data(), B, s.actor_prev);
  const float* A = net.actor.forward(net.actor_params, w.obs.data(), B * (n + 1), s.actor);

  LossStats out;
  out.rho_max = -1.0;
  std::vector<double>& rho = s.rho;
  for (int b = 0; b < B; ++b) {
    const auto bz = static_cast<size_t>(b);
    const float hp = w.has_prev[bz];
    const float* a = &w.action[bz * nz * Dz];
    const float* beh = &w.behaviour[bz * nz * Dz];
    const float* Ab = A + bz * (nz + 1) * Dz;
    const float* m = &w.mask[bz * nz];
    float* xp = &s.x_prev[bz * Dz];
    for (size_t i = 0; i < Dz; ++i) xp[i] = (w.prev_action[bz * Dz + i] - A_prev[bz * Dz + i]) * hp;
    // Sequence log-densities under the current actor and under the behaviour (the O(L) factorisation above).
    double logp_now = 0.0, logp_old = 0.0;
    float* ez = &s.e_over_sd[bz * nz * Dz];
    for (int k = 0; k < n; ++k) {
      const auto kz = static_cast<size_t>(k);
      const double sd_factor = k == 0 ? c + (1.0 - c) * (1.0 - hp) : c;  // std itself at an episode start
      double q_now = 0.0, q_old = 0.0;
      for (size_t i = 0; i < Dz; ++i) {
        const double sd = sd_factor * std_dev[i];
        const double xi = a[kz * Dz + i] - Ab[kz * Dz + i];
        const double xi_old = a[kz * Dz + i] - beh[kz * Dz + i];
        const double prev = k == 0 ? xp[i] * hp : a[(kz - 1) * Dz + i] - Ab[(kz - 1) * Dz + i];
        const double prev_old = k == 0 ? (w.prev_action[bz * Dz + i] - w.prev_behaviour[bz * Dz + i]) * hp
                                       : a[(kz - 1) * Dz + i] - beh[(kz - 1) * Dz + i];
        const double e = (xi - p.alpha * prev) / sd, e_old = (xi_old - p.alpha * prev_old) / sd;
        q_now += e * e;
        q_old += e_old * e_old;
        ez[kz * Dz + i] = static_cast<float>(m[kz] * e / sd);
      }
      const double norm = -D * std::log(sd_factor) - log_sd - 0.5 * D * nn::kLog2Pi;
      logp_now += m[kz] * (-0.5 * q_now + norm);
      logp_old += m[kz] * (-0.5 * q_old + norm);
    }
    s.logp_now[bz] = logp_now;
    rho[bz] =
        p.b * std::tanh(std::exp(std::clamp(logp_now - logp_old, -kLogRatioClamp, kLogRatioClamp)) / p.b);
    out.rho_mean += rho[bz];
    out.rho_max = std::max(out.rho_max, rho[bz]);
    // Critic inputs [s_j, u_{j-1}] and [s_{j+L}, u_{j+L-1}] (TNNLS eq. 30 at an episode start: u_{j-1} = a_j).
    const auto L = static_cast<size_t>(w.length[bz]);
    float* ip = &s.in_prev[bz * Cz];
    float* il = &s.in_last[bz * Cz];
    std::copy_n(&w.obs[bz * (nz + 1) * Oz], Oz, ip);
    std::copy_n(&w.obs[(bz * (nz + 1) + L) * Oz], Oz, il);
    for (size_t i = 0; i < Dz; ++i) {
      ip[Oz + i] = hp > 0.0f ? Ab[i] + static_cast<float>(p.alpha) * xp[i] : a[i];
      il[Oz + i] =
          Ab[L * Dz + i] + static_cast<float>(p.alpha) * (a[(L - 1) * Dz + i] - Ab[(L - 1) * Dz + i]);
    }
  }
  const float* W_prev = net.critic.forward(net.critic_params, s.in_prev.data(), B, s.critic_prev);
  const float* W_last = net.critic.forward(net.critic_params, s.in_last.data(), B, s.critic_last);

  // d (line 7), the losses' values and the gradients with respect to W.
  double penalty_sum = 0.0;
  for (int b = 0; b < B; ++b) {
    const auto bz = static_cast<size_t>(b);
    const int L = w.length[bz];
    const float* r = &w.reward[bz * nz];
    const float* m = &w.mask[bz * nz];
    double rsum = 0.0, gk = 1.0;
    for (int k = 0; k < n; ++k, gk *= p.gamma) rsum += gk * r[k] * m[k];
    if (p.compat_reward_discount_shift) rsum *= p.gamma;
    s.boot[bz] = std::pow(p.gamma, L) * (1.0 - w.terminal[bz]);
    const double d = rsum + s.boot[bz] * W_last[bz] - W_prev[bz];
    const double scale = p.compat_length_scaling ? 1.0 / L : 1.0;
    s.dr[bz] = d * rho[bz] * scale;
    out.d_mean += d;
    out.d_abs += std::abs(d);
    const float* Ab = A + bz * (nz + 1) * Dz;
    double penalty = 0.0;
    for (int k = 0; k < (p.compat_length_scaling ? n : 1); ++k)
      for (size_t i = 0; i < Dz; ++i) {
        const double over =
            std::max(0.0, std::abs(static_cast<double>(Ab[static_cast<size_t>(k) * Dz + i])) - 1.0);
        penalty += (p.compat_length_scaling ? m[k] / L : 1.0) * p.beta * over * over;
      }
    out.actor_loss += -(s.logp_now[bz] * s.dr[bz] + s.boot[bz] * W_last[bz] * rho[bz]) + penalty;
    penalty_sum += penalty;
    out.critic_loss += -W_prev[bz] * s.dr[bz];
    s.d_w_prev[bz] = static_cast<float>(-g * s.dr[bz]);
    s.d_w_last[bz] = static_cast<float>(-g * s.boot[bz] * rho[bz]);
  }
  out.bound_penalty = penalty_sum;
  out.sums_to_means(B);

  // Critic (line 10): nu gets the critic loss's gradient only.
  std::fill(critic_grad.begin(), critic_grad.end(), 0.0f);
  net.critic.backward(net.critic_params, s.critic_prev, s.d_w_prev.data(), critic_grad.data(), nullptr);
  // The gamma^L grad_theta W(u_{j+L-1}(theta), s_{j+L}) path: W's input gradient, no critic parameter gradient.
  net.critic.backward(net.critic_params, s.critic_last, s.d_w_last.data(), nullptr, s.d_in_last.data());

  // Actor (line 9): dLoss/dA for every row of the taped forward pass, then one backward pass.
  std::fill_n(s.d_actor.begin(), Bz * (nz + 1) * Dz, 0.0f);
  for (int b = 0; b < B; ++b) {
    const auto bz = static_cast<size_t>(b);
    const auto L = static_cast<size_t>(w.length[bz]);
    const float* ez = &s.e_over_sd[bz * nz * Dz];
    const float* Ab = A + bz * (nz + 1) * Dz;
    const float* m = &w.mask[bz * nz];
    float* dA = &s.d_actor[bz * (nz + 1) * Dz];
    const double w_lp = -g * s.dr[bz];
    for (size_t k = 0; k < nz; ++k)
      for (size_t i = 0; i < Dz; ++i) {
        double dlogp = ez[k * Dz + i];
        if (k + 1 < nz) dlogp -= p.alpha * ez[(k + 1) * Dz + i];
        dA[k * Dz + i] += static_cast<float>(w_lp * dlogp);
      }
    const float* du = &s.d_in_last[bz * Cz + Oz];
    for (size_t i = 0; i < Dz; ++i) {
      dA[L * Dz + i] += du[i];
      dA[(L - 1) * Dz + i] -= static_cast<float>(p.alpha) * du[i];
    }
    const size_t penalised = p.compat_length_scaling ? nz : 1;
    for (size_t k = 0; k < penalised; ++k) {
      const double weight = p.compat_length_scaling ? m[k] / static_cast<double>(L) : 1.0;
      for (size_t i = 0; i < Dz; ++i) {
        const double x = Ab[k * Dz + i], over = std::abs(x) - 1.0;
        if (over > 0.0)
          dA[k * Dz + i] += static_cast<float>(g * weight * 2.0 * p.beta * over * (x > 0 ? 1.0 : -1.0));
      }
    }
  }
  std::fill(actor_grad.begin(), actor_grad.end(), 0.0f);
  net.actor.backward(net.actor_params, s.actor, s.d_actor.data(), actor_grad.data(), nullptr);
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
      xi_(ctx.spec.action.dim()),
      std_(ctx.spec.action.dim(), static_cast<float>(cfg.common.std)) {
  core_.fields.object("agent/noise", noise_);
}

void AceracAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  core_.act_ar1(obs, explore, action, noise_, xi_);  // a_t = A(s_t) + xi_t, xi AR(1) (TNNLS eq. 4)
}

UpdateStats AceracAgent::update() {
  UpdateStats s;
  auto& c = core_;
  if (!c.replay->can_sample()) return s;
  const auto& w = c.sample_window_batch(n_);
  const auto l =
      acerac_gradients(w, {c.actor_net, c.actor_params.data(), c.critic_net, c.critic_params.data()}, std_,
                       params_, scratch_, c.actor_grad_span(), c.critic_grad_span());
  c.step_flat();
  c.finish_stats(s, l);
  return s;
}

}  // namespace finerl::acer
