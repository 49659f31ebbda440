// The ACER family's math against numbers computed here from the papers' equations (no finerl helper computes an
// expected value): the ACERAC (TNNLS) critic loss and the ACER-n, SusACER and ACERAC-2020 actor and critic
// losses on two tiny windows; the AR(1) sequence log-density against a dense covariance built here; the
// time-divisor scaling of every ACER-family agent (docs/algorithms.md, "Time divisor d").
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "finerl/algo/acer.hpp"
#include "finerl/algo/acer_n.hpp"
#include "finerl/algo/acerac.hpp"
#include "finerl/algo/acerac2020.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/susacer.hpp"
#include "finerl/env/env.hpp"
#include "finerl/explore/density.hpp"

using namespace finerl;
using namespace finerl::acer;

namespace {

constexpr double kLnTwoPi = 1.8378770664093453;  // ln(2 pi)

// ln N(x; m, s^2) of one scalar.
double ln_n(double x, double m, double s) {
  const double z = (x - m) / s;
  return -0.5 * z * z - std::log(s) - 0.5 * kLnTwoPi;
}
// psi_b(x) = b tanh(x / b), TNNLS eq. 19.
double psi(double x, double b) {
  return b * std::tanh(x / b);
}
// The bound penalty of one action dim, beta max(0, |A| - 1)^2 (TNNLS Alg. 1, L(s, theta)), and its dA.
double pen(double A, double beta) {
  return beta * std::pow(std::max(0.0, std::abs(A) - 1.0), 2);
}
double pen_grad(double A, double beta) {
  return 2.0 * beta * std::max(0.0, std::abs(A) - 1.0) * (A > 0 ? 1.0 : -1.0);
}
// Float inputs, float32 losses: agreement to a few 1e-6 relative.
double tol(double expected) {
  return 2e-5 * std::max(1.0, std::abs(expected));
}

// ---- two tiny windows, obs and action dim 1, n = 3 ----------------------------------------------------------
// Window 0: L = 3, not terminal, step j-1 in the buffer (has_prev). Window 1: L = 2, terminal, starts an
// episode; its step k = 2 and s_3 are padding, filled with garbage that must change nothing.
// Actor A(s) = wa s + ba (the Gaussian mean); critic V(s) = wc s + bc, or W(u, s) = wc s + wu u + bc on [s, u].
struct Windows {
  static constexpr int B = 2, n = 3;
  double s[B][n + 1] = {{0.4, -0.2, 0.6, 1.0}, {2.2, -0.6, 0.3, 9.0}};  // A(2.2) = 1.2 > 1: penalty active
  double a[B][n] = {{0.5, 0.1, 0.2}, {1.0, -0.4, 7.0}};
  double r[B][n] = {{1.0, -0.5, 0.25}, {0.5, 2.0, 100.0}};
  int L[B] = {3, 2};
  bool terminal[B] = {false, true};
  bool has_prev[B] = {true, false};
  double prev_s[B] = {0.8, 0.0}, prev_a[B] = {0.3, 0.0};
  // Behaviour-policy means (the actor when the steps were taken): per step and at step j-1.
  double mu_old[B][n] = {{0.25, 0.05, 0.3}, {1.1, -0.1, 0.0}};
  double mu_old_prev[B] = {0.2, 0.0};
  double wa = 0.5, ba = 0.1, wc = 0.7, wu = 0.4, bc = 0.3;

  double A(double x) const { return wa * x + ba; }
  double V(double x) const { return wc * x + bc; }
  double W(double u, double x) const { return wc * x + wu * u + bc; }

  // The batch as the replay buffer hands it out; behaviour [B, n, beh_dim] and prev_behaviour [B, beh_dim].
  WindowBatch batch(const std::vector<float>& behaviour, const std::vector<float>& prev_behaviour) const {
    WindowBatch w;
    w.batch = B;
    w.max_len = n;
    for (int b = 0; b < B; ++b) {
      for (int k = 0; k <= n; ++k) w.obs.push_back(static_cast<float>(s[b][k]));
      for (int k = 0; k < n; ++k) {
        w.action.push_back(static_cast<float>(a[b][k]));
        w.reward.push_back(k < L[b] ? static_cast<float>(r[b][k]) : 0.0f);  // the buffer zero-fills past L
        w.mask.push_back(k < L[b] ? 1.0f : 0.0f);
        w.flagged.push_back(k < L[b] ? 1.0f : 0.0f);
      }
      w.length.push_back(L[b]);
      w.terminal.push_back(terminal[b] ? 1.0f : 0.0f);
      w.episode_end.push_back(terminal[b] ? 1.0f : 0.0f);
      w.has_prev.push_back(has_prev[b] ? 1.0f : 0.0f);
      w.prev_obs.push_back(static_cast<float>(prev_s[b]));
      w.prev_action.push_back(static_cast<float>(prev_a[b]));
      w.start.push_back(10 * (b + 1));
    }
    w.behaviour = behaviour;
    w.prev_behaviour = prev_behaviour;
    return w;
  }
  nn::Mlp actor() const { return linear({wa}, ba); }
  nn::Mlp critic(bool with_u) const { return with_u ? linear({wc, wu}, bc) : linear({wc}, bc); }

 private:
  static nn::Mlp linear(const std::vector<double>& weight, double bias) {
    nn::Mlp m(nn::MlpSpec{static_cast<int64_t>(weight.size()), {}, 1});
    torch::NoGradGuard g;
    auto p = m->named_parameters();
    for (size_t i = 0; i < weight.size(); ++i) p["linear0.weight"][0][static_cast<int64_t>(i)] = weight[i];
    p["linear0.bias"][0] = bias;
    return m;
  }
};

// d loss / d (weight, bias) of a one-layer Mlp.
std::vector<double> grads(const torch::Tensor& loss, nn::Mlp& m) {
  auto p = m->named_parameters();
  const auto g = torch::autograd::grad({loss}, {p["linear0.weight"], p["linear0.bias"]}, {}, true);
  std::vector<double> out;
  for (int64_t i = 0; i < g[0].numel(); ++i) out.push_back(g[0].view(-1)[i].item<double>());
  out.push_back(g[1].view(-1)[0].item<double>());
  return out;
}

// ---- ACER-n ---------------------------------------------------------------------------------------------

TEST(HandLosses, AcerNActorAndCriticLossesAndGradients) {
  const Windows t;
  const double sigma = 0.5, gamma = 0.9, b = 2.0, beta = 0.1;
  // Behaviour data: ln pi_old(a_k | s_k) = ln N(a_k; mu_old_k, sigma^2); garbage in the padded step.
  std::vector<float> beh;
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < 3; ++k)
      beh.push_back(k < t.L[bb] ? static_cast<float>(ln_n(t.a[bb][k], t.mu_old[bb][k], sigma)) : 5.0f);
  const auto w = t.batch(beh, {0.0f, 0.0f});
  auto actor = t.actor(), critic = t.critic(false);
  const auto l =
      acer_n_losses(window_tensors(w, 1, 1, 1), *actor, *critic, torch::full({1}, sigma), gamma, b, beta);
  double actor_loss = 0, critic_loss = 0, g_wa = 0, g_ba = 0, g_wc = 0, g_bc = 0;
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.L[bb];
    double d = 0, rho_n = 0;
    for (int m = 1; m <= 3; ++m) {
      const int me = std::min(m, L);  // beyond a cut window the m = L values repeat (docs/algorithms.md)
      // A^m = sum_{k<m} gamma^k r_k + gamma^m (1 - done [m = L]) V(s_m) - V(s_0)
      double R = 0;
      for (int k = 0; k < me; ++k) R += std::pow(gamma, k) * t.r[bb][k];
      const double boot = (t.terminal[bb] && me == L) ? 0.0 : std::pow(gamma, me) * t.V(t.s[bb][me]);
      const double Am = R + boot - t.V(t.s[bb][0]);
      // IS^m = prod_{k<m} pi(a_k|s_k) / pi_old(a_k|s_k), rho^m = psi_b(IS^m)
      double is = 1;
      for (int k = 0; k < me; ++k)
        is *= std::exp(ln_n(t.a[bb][k], t.A(t.s[bb][k]), sigma) - ln_n(t.a[bb][k], t.mu_old[bb][k], sigma));
      rho_n = psi(is, b);
      d += Am * rho_n / 3.0;  // d = (1/n) sum_m A^m rho^m
    }
    EXPECT_NEAR(l.d[bb].item<double>(), d, tol(d)) << "window " << bb;
    EXPECT_NEAR(l.rho[bb].item<double>(), rho_n, tol(rho_n)) << "window " << bb;  // rho^n
    const double s0 = t.s[bb][0], a0 = t.a[bb][0], A0 = t.A(s0);
    // actor: -ln pi(a_0|s_0) d + L(s_0); critic: -V(s_0) d (mean over the batch)
    actor_loss += (-ln_n(a0, A0, sigma) * d + pen(A0, beta)) / 2;
    critic_loss += -t.V(s0) * d / 2;
    // d/dA [-ln N(a; A, sigma^2) d] = -d (a - A) / sigma^2; dA/dwa = s_0, dA/dba = 1; d is a constant.
    const double dA = -d * (a0 - A0) / (sigma * sigma) + pen_grad(A0, beta);
    g_wa += dA * s0 / 2;
    g_ba += dA / 2;
    g_wc += -d * s0 / 2;
    g_bc += -d / 2;
  }
  EXPECT_NEAR(l.actor.item<double>(), actor_loss, tol(actor_loss));
  EXPECT_NEAR(l.critic.item<double>(), critic_loss, tol(critic_loss));
  const auto ga = grads(l.actor, actor), gc = grads(l.critic, critic);
  EXPECT_NEAR(ga[0], g_wa, tol(g_wa));
  EXPECT_NEAR(ga[1], g_ba, tol(g_ba));
  EXPECT_NEAR(gc[0], g_wc, tol(g_wc));
  EXPECT_NEAR(gc[1], g_bc, tol(g_bc));
}

// ---- SusACER --------------------------------------------------------------------------------------------

TEST(HandLosses, SusacerActorAndCriticLossesAndGradients) {
  Windows t;
  t.a[0][1] = t.a[0][0];  // window 0, step 1 is sustained: the action of step 0 again
  const double sigma_old = 0.5, sigma_now = 0.3, p_old = 0.25, p_now = 0.5;
  const double gamma = 0.9, b = 3.0, beta = 0.1;
  // Step kinds: 0 chosen, 1 sustained, 2 forced. Window 0: chosen, sustained, forced; window 1: forced, chosen.
  const int kind[2][3] = {{0, 1, 2}, {2, 0, 2}};
  // Stored per step (behaviour p_k = p_old, behaviour std sigma_old): ln pi_env = ln(1 - p_k) if sustained,
  // ln p_k + ln pi_a,old if chosen, ln pi_a,old if forced; ln pi_a,old of the fresh draw (for a sustained step a
  // discarded draw: an unrelated number that must not matter); the kind.
  std::vector<float> beh;
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < 3; ++k) {
      const double la = ln_n(t.a[bb][k], t.mu_old[bb][k], sigma_old);
      const int kd = kind[bb][k];
      const double env = kd == 1 ? std::log(1 - p_old) : kd == 0 ? std::log(p_old) + la : la;
      if (k >= t.L[bb]) {
        beh.insert(beh.end(), {4.0f, 4.0f, 0.0f});  // padding
        continue;
      }
      beh.push_back(static_cast<float>(env));
      beh.push_back(static_cast<float>(kd == 1 ? -3.0 : la));
      beh.push_back(static_cast<float>(kd));
    }
  ASSERT_EQ(kLogPiEnv, 0);
  ASSERT_EQ(kLogPiA, 1);
  ASSERT_EQ(kKind, 2);
  const auto w = t.batch(beh, {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f});
  auto actor = t.actor(), critic = t.critic(false);
  const auto l = susacer_losses(window_tensors(w, 1, 1, kSusBehaviourDim), *actor, *critic,
                                torch::full({1}, sigma_now), SusacerParams{gamma, b, beta, p_now, 0.0});
  double actor_loss = 0, critic_loss = 0, g_wa = 0, g_ba = 0, g_wc = 0, g_bc = 0;
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.L[bb];
    // Per-step ratios with the CURRENT p and sigma (SusACER eq. 3 for the first step, eq. 4 after it).
    double ratio[3];
    for (int k = 0; k < L; ++k) {
      const double pa = std::exp(ln_n(t.a[bb][k], t.A(t.s[bb][k]), sigma_now) -
                                 ln_n(t.a[bb][k], t.mu_old[bb][k], sigma_old));  // pi_a / pi_a,old
      if (k == 0)
        ratio[k] = pa;  // eq. 3: the trajectory starts with a decision
      else if (kind[bb][k] == 1)
        ratio[k] = (1 - p_now) / (1 - p_old);  // sustained
      else if (kind[bb][k] == 0)
        ratio[k] = (p_now / p_old) * pa;  // chosen
      else
        ratio[k] = pa;  // forced (L_max reached)
    }
    double d = 0;
    for (int m = 1; m <= 3; ++m) {
      const int me = std::min(m, L);
      double R = 0, is = 1;
      for (int k = 0; k < me; ++k) {
        R += std::pow(gamma, k) * t.r[bb][k];
        is *= ratio[k];
      }
      const double boot = (t.terminal[bb] && me == L) ? 0.0 : std::pow(gamma, me) * t.V(t.s[bb][me]);
      d += (R + boot - t.V(t.s[bb][0])) * psi(is, b) / 3.0;  // eq. 9, 10; Alg. 1 line 6: (1/n) sum_m
    }
    EXPECT_NEAR(l.d[bb].item<double>(), d, tol(d)) << "window " << bb;
    const double s0 = t.s[bb][0], a0 = t.a[bb][0], A0 = t.A(s0);
    // Alg. 1 line 8 (first action only, current std) plus finerl's bound penalty; critic -V(s_tau) d.
    actor_loss += (-ln_n(a0, A0, sigma_now) * d + pen(A0, beta)) / 2;
    critic_loss += -t.V(s0) * d / 2;
    const double dA = -d * (a0 - A0) / (sigma_now * sigma_now) + pen_grad(A0, beta);
    g_wa += dA * s0 / 2;
    g_ba += dA / 2;
    g_wc += -d * s0 / 2;
    g_bc += -d / 2;
  }
  EXPECT_NEAR(l.actor.item<double>(), actor_loss, tol(actor_loss));
  EXPECT_NEAR(l.critic.item<double>(), critic_loss, tol(critic_loss));
  const auto ga = grads(l.actor, actor), gc = grads(l.critic, critic);
  EXPECT_NEAR(ga[0], g_wa, tol(g_wa));
  EXPECT_NEAR(ga[1], g_ba, tol(g_ba));
  EXPECT_NEAR(gc[0], g_wc, tol(g_wc));
  EXPECT_NEAR(gc[1], g_bc, tol(g_bc));
}

// ---- the AR(1) agents -----------------------------------------------------------------------------------

// ln pi of the first m noise values of a window, from the AR(1) definition (TNNLS eq. 4): xi_k | xi_{k-1} ~
// N(alpha xi_{k-1}, (1 - alpha^2) sigma^2) with xi_{-1} = prev; at an episode start xi_0 ~ N(0, sigma^2).
double ar1_prefix(const double* xi, int m, double prev, bool has_prev, double alpha, double sigma) {
  double s = 0;
  for (int k = 0; k < m; ++k) {
    if (k == 0 && !has_prev)
      s += ln_n(xi[0], 0.0, sigma);
    else
      s += ln_n(xi[k], alpha * (k == 0 ? prev : xi[k - 1]), std::sqrt(1 - alpha * alpha) * sigma);
  }
  return s;
}

std::vector<float> stored_means(const Windows& t) {
  std::vector<float> beh;
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < 3; ++k) beh.push_back(k < t.L[bb] ? static_cast<float>(t.mu_old[bb][k]) : 3.0f);
  return beh;
}

TEST(HandLosses, AceracTnnlsCriticAndActorLossesAndCriticGradient) {
  const Windows t;
  const double sigma = 0.5, alpha = 0.6, gamma = 0.9, b = 2.0, beta = 0.1;
  const auto w = t.batch(stored_means(t), {static_cast<float>(t.mu_old_prev[0]), 0.0f});
  auto actor = t.actor(), critic = t.critic(true);
  const auto l = acerac_losses(window_tensors(w, 1, 1, 1), *actor, *critic, torch::full({1}, sigma),
                               AceracParams{alpha, gamma, b, beta});
  double actor_loss = 0, critic_loss = 0, g_ws = 0, g_wu = 0, g_b = 0;
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.L[bb];
    const bool hp = t.has_prev[bb];
    // Noise now (current actor) and at behaviour time (stored means): xi_k = a_k - A(s_k).
    double xi_now[3], xi_old[3];
    for (int k = 0; k < L; ++k) {
      xi_now[k] = t.a[bb][k] - t.A(t.s[bb][k]);
      xi_old[k] = t.a[bb][k] - t.mu_old[bb][k];
    }
    const double X = hp ? t.prev_a[bb] - t.A(t.prev_s[bb]) : 0.0;  // X_{j-1}, current actor
    const double X_old = hp ? t.prev_a[bb] - t.mu_old_prev[bb] : 0.0;
    // Alg. 1 line 8: rho = psi_b(pi(a_j..a_{j+L-1} | s, X_{j-1}; theta) / pi_old), the L-step marginal.
    const double ln_now = ar1_prefix(xi_now, L, X, hp, alpha, sigma);
    const double rho = psi(std::exp(ln_now - ar1_prefix(xi_old, L, X_old, hp, alpha, sigma)), b);
    // u_{j-1} = A(s_j) + alpha X_{j-1} (an episode start: u_{j-1} = a_j, TNNLS eq. 30);
    // u_{j+L-1} = A(s_{j+L}) + alpha (a_{j+L-1} - A(s_{j+L-1})).
    const double u_prev = hp ? t.A(t.s[bb][0]) + alpha * X : t.a[bb][0];
    const double u_last = t.A(t.s[bb][L]) + alpha * (t.a[bb][L - 1] - t.A(t.s[bb][L - 1]));
    // Alg. 1 line 7: d = sum_{i<L} gamma^i r_{j+i} + gamma^L W(u_{j+L-1}, s_{j+L}) [0 if terminal] - W(u_{j-1}, s_j)
    double R = 0;
    for (int i = 0; i < L; ++i) R += std::pow(gamma, i) * t.r[bb][i];
    const double boot = t.terminal[bb] ? 0.0 : std::pow(gamma, L);
    const double W_last = t.W(u_last, t.s[bb][L]), W_prev = t.W(u_prev, t.s[bb][0]);
    const double d = R + boot * W_last - W_prev;
    EXPECT_NEAR(l.d[bb].item<double>(), d, tol(d)) << "window " << bb;
    EXPECT_NEAR(l.rho[bb].item<double>(), rho, tol(rho)) << "window " << bb;
    // Line 10, critic ascent grad_nu W(u_{j-1}, s_j) d rho: loss -W(u_{j-1}, s_j) d rho, d and rho constants;
    // W = wc s + wu u + bc, so dW/d(wc, wu, bc) = (s_j, u_{j-1}, 1).
    critic_loss += -W_prev * d * rho / 2;
    g_ws += -t.s[bb][0] * d * rho / 2;
    g_wu += -u_prev * d * rho / 2;
    g_b += -d * rho / 2;
    // Line 9: -(ln pi d rho + gamma^L W(u_{j+L-1}(theta), s_{j+L}) rho) + L(s_j, theta).
    actor_loss += (-(ln_now * d * rho + boot * W_last * rho) + pen(t.A(t.s[bb][0]), beta)) / 2;
  }
  EXPECT_NEAR(l.critic.item<double>(), critic_loss, tol(critic_loss));
  EXPECT_NEAR(l.actor.item<double>(), actor_loss, tol(actor_loss));
  const auto gc = grads(l.critic, critic);
  ASSERT_EQ(gc.size(), 3u);  // weight [s, u], bias
  EXPECT_NEAR(gc[0], g_ws, tol(g_ws));
  EXPECT_NEAR(gc[1], g_wu, tol(g_wu));
  EXPECT_NEAR(gc[2], g_b, tol(g_b));
}

TEST(HandLosses, Acerac2020ActorAndCriticLossesAndCriticGradient) {
  const Windows t;
  const double sigma = 0.5, alpha = 0.6, gamma = 0.9, b = 2.0, beta = 0.1;
  const int tau = 3;
  const auto w = t.batch(stored_means(t), {static_cast<float>(t.mu_old_prev[0]), 0.0f});
  auto actor = t.actor(), critic = t.critic(false);
  const auto l = acerac2020_losses(window_tensors(w, 1, 1, 1), *actor, *critic, torch::full({1}, sigma),
                                   Acerac2020Params{alpha, gamma, b, beta});
  double actor_loss = 0, critic_loss = 0, g_wc = 0, g_bc = 0;
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.L[bb];
    const bool hp = t.has_prev[bb];
    double xi_now[3], xi_old[3];
    for (int k = 0; k < L; ++k) {
      xi_now[k] = t.a[bb][k] - t.A(t.s[bb][k]);
      xi_old[k] = t.a[bb][k] - t.mu_old[bb][k];
    }
    const double X = hp ? t.prev_a[bb] - t.A(t.prev_s[bb]) : 0.0;
    const double X_old = hp ? t.prev_a[bb] - t.mu_old_prev[bb] : 0.0;
    // ICONIP 2020 eq. 13: d_i^n = (n-step TD) psi_b(pi^n / pi_old^n) for n = 1..tau, 0 for n > L (cut window).
    double dsum = 0, actor_term = 0;
    for (int m = 1; m <= std::min(tau, L); ++m) {
      const double ln_now = ar1_prefix(xi_now, m, X, hp, alpha, sigma);
      const double rho = psi(std::exp(ln_now - ar1_prefix(xi_old, m, X_old, hp, alpha, sigma)), b);
      double R = 0;
      for (int k = 0; k < m; ++k) R += std::pow(gamma, k) * t.r[bb][k];
      const double boot = (t.terminal[bb] && m == L) ? 0.0 : std::pow(gamma, m) * t.V(t.s[bb][m]);
      const double dn = (R + boot - t.V(t.s[bb][0])) * rho / tau;  // d^n / tau
      dsum += dn;
      actor_term += ln_now * dn;  // eq. 14: (1/tau) sum_n grad ln pi^n d^n
    }
    EXPECT_NEAR(l.d[bb].item<double>(), dsum, tol(dsum)) << "window " << bb;
    const double s0 = t.s[bb][0];
    actor_loss += (-actor_term + pen(t.A(s0), beta)) / 2;  // eq. 14, minus the bound penalty L(s_i)
    critic_loss += -t.V(s0) * dsum / 2;                    // eq. 15: (1/tau) sum_n grad V(s_i) d^n
    g_wc += -s0 * dsum / 2;
    g_bc += -dsum / 2;
  }
  EXPECT_NEAR(l.actor.item<double>(), actor_loss, tol(actor_loss));
  EXPECT_NEAR(l.critic.item<double>(), critic_loss, tol(critic_loss));
  const auto gc = grads(l.critic, critic);
  EXPECT_NEAR(gc[0], g_wc, tol(g_wc));
  EXPECT_NEAR(gc[1], g_bc, tol(g_bc));
}

// ---- the AR(1) sequence density vs a dense covariance built here ---------------------------------------

// Cov(xi_i, xi_j) = alpha^|i-j| C, C = diag(sd^2), of T consecutive steps of the stationary process (TNNLS
// Sec. IV), stacked time-outer, dim-inner.
Eigen::MatrixXd stationary_cov(int T, double alpha, const std::vector<double>& sd) {
  const int D = static_cast<int>(sd.size());
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(T * D, T * D);
  for (int i = 0; i < T; ++i)
    for (int j = 0; j < T; ++j)
      for (int k = 0; k < D; ++k) S(i * D + k, j * D + k) = std::pow(alpha, std::abs(i - j)) * sd[k] * sd[k];
  return S;
}

// ln N(x; mu, S) with Eigen's LDLT: -1/2 (x - mu)^T S^-1 (x - mu) - 1/2 ln det S - N/2 ln 2 pi.
double dense_log_density(const Eigen::VectorXd& x, const Eigen::VectorXd& mu, const Eigen::MatrixXd& S) {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(S);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  EXPECT_TRUE(ldlt.isPositive());
  const Eigen::VectorXd r = x - mu;
  const double q = r.dot(ldlt.solve(r));
  const double logdet = ldlt.vectorD().array().log().sum();
  return -0.5 * q - 0.5 * logdet - 0.5 * static_cast<double>(x.size()) * kLnTwoPi;
}

// ln p(xi_0..xi_{L-1}) (xi row-major [L, dim]); with `prev` (dim values) conditional on xi_{-1} = prev: the
// Gaussian conditional of the stationary joint of [xi_{-1}; xi_0..xi_{L-1}] (Schur complement).
double reference_log_density(const std::vector<double>& xi, int L, double alpha,
                             const std::vector<double>& sd, const std::vector<double>& prev) {
  const int D = static_cast<int>(sd.size()), N = L * D;
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(xi.data(), N);
  if (prev.empty()) return dense_log_density(x, Eigen::VectorXd::Zero(N), stationary_cov(L, alpha, sd));
  const Eigen::MatrixXd J = stationary_cov(L + 1, alpha, sd);  // [xi_{-1}; xi_0; ...]
  const Eigen::MatrixXd Spp = J.topLeftCorner(D, D), Sxp = J.bottomLeftCorner(N, D);
  const Eigen::MatrixXd Sxx = J.bottomRightCorner(N, N);
  const Eigen::LDLT<Eigen::MatrixXd> pp(Spp);
  const Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(prev.data(), D);
  const Eigen::VectorXd mu = Sxp * pp.solve(p);
  const Eigen::MatrixXd S = Sxx - Sxp * pp.solve(Sxp.transpose());
  return dense_log_density(x, mu, S);
}

// xi_{-1}, xi_0, ..., xi_{L-1} of the AR(1) process (TNNLS eq. 4), started in its stationary law N(0, C).
std::vector<double> ar1_path(int L, double alpha, const std::vector<double>& sd, std::mt19937_64& gen) {
  std::normal_distribution<double> n01;
  std::vector<double> x;
  for (double s : sd) x.push_back(s * n01(gen));
  const size_t D = sd.size();
  for (int k = 0; k < L; ++k)
    for (size_t i = 0; i < D; ++i)
      x.push_back(alpha * x[x.size() - D] + std::sqrt(1 - alpha * alpha) * sd[i] * n01(gen));
  return x;
}

TEST(Ar1DenseCovariance, FactorisedDensitiesEqualTheGaussianOfTheStackedWindow) {
  std::mt19937_64 gen(11);
  const std::vector<double> all_sd = {0.4, 0.9, 1.7};
  int checked = 0;
  for (double alpha : {0.0, 0.5, 0.9, 0.99})
    for (int D = 1; D <= 3; ++D)
      for (int L = 1; L <= 8; ++L) {
        const std::vector<double> sd(all_sd.begin(), all_sd.begin() + D);
        const auto path = ar1_path(L, alpha, sd, gen);
        const std::vector<double> prev(path.begin(), path.begin() + D), xi(path.begin() + D, path.end());
        // Window 0 conditional on xi_{-1} = prev, window 1 (the same values) at an episode start.
        const double ref_c = reference_log_density(xi, L, alpha, sd, prev);
        const double ref_u = reference_log_density(xi, L, alpha, sd, {});
        const auto tol9 = [](double ref) { return 1e-9 * std::max(1.0, std::abs(ref)); };
        const std::string at =
            "alpha " + std::to_string(alpha) + " dim " + std::to_string(D) + " L " + std::to_string(L);
        // The plain-C++ O(L) density the agents' tests and docs rely on, and the dense one shipped with it.
        EXPECT_NEAR(ar1_sequence_log_density(xi, L, alpha, sd, prev), ref_c, tol9(ref_c)) << at;
        EXPECT_NEAR(ar1_sequence_log_density(xi, L, alpha, sd, {}), ref_u, tol9(ref_u)) << at;
        EXPECT_NEAR(ar1_sequence_log_density_dense(xi, L, alpha, sd, prev), ref_c, tol9(ref_c)) << at;
        EXPECT_NEAR(ar1_sequence_log_density_dense(xi, L, alpha, sd, {}), ref_u, tol9(ref_u)) << at;
        // The LibTorch per-step terms the agents train with: their sum over the L steps (double and float).
        std::vector<double> x2(xi);
        x2.insert(x2.end(), xi.begin(), xi.end());
        std::vector<double> p2(prev);
        p2.insert(p2.end(), prev.begin(), prev.end());
        for (auto dtype : {torch::kFloat64, torch::kFloat32}) {
          const auto X = torch::tensor(x2, torch::kFloat64).view({2, L, D}).to(dtype);
          const auto P = torch::tensor(p2, torch::kFloat64).view({2, D}).to(dtype);
          const auto hp = torch::tensor({1.0, 0.0}, torch::kFloat64).to(dtype);
          const auto S = torch::tensor(sd, torch::kFloat64).to(dtype);
          const auto sum = ar1_step_log_density(X, P, hp, alpha, S).sum(1).to(torch::kFloat64);
          if (dtype == torch::kFloat64) {
            EXPECT_NEAR(sum[0].item<double>(), ref_c, tol9(ref_c)) << at;
            EXPECT_NEAR(sum[1].item<double>(), ref_u, tol9(ref_u)) << at;
          } else {  // reference on the float-rounded inputs, so only the arithmetic is compared
            std::vector<double> xf(xi.size()), pf(prev.size()), sf(sd.size());
            for (size_t i = 0; i < xi.size(); ++i) xf[i] = static_cast<float>(xi[i]);
            for (size_t i = 0; i < prev.size(); ++i) pf[i] = static_cast<float>(prev[i]);
            for (size_t i = 0; i < sd.size(); ++i) sf[i] = static_cast<float>(sd[i]);
            const double rc = reference_log_density(xf, L, alpha, sf, pf);
            const double ru = reference_log_density(xf, L, alpha, sf, {});
            EXPECT_NEAR(sum[0].item<double>(), rc, 1e-4 * std::max(1.0, std::abs(rc))) << at;
            EXPECT_NEAR(sum[1].item<double>(), ru, 1e-4 * std::max(1.0, std::abs(ru))) << at;
          }
        }
        ++checked;
      }
  EXPECT_EQ(checked, 4 * 3 * 8);
}

TEST(Ar1DenseCovariance, ReferenceMatchesTheClosedFormOfOneStep) {
  // The reference itself on L = 1, dim 1, where the conditional is N(alpha p, (1 - alpha^2) s^2) (TNNLS eq. 4)
  // and the unconditional N(0, s^2): written out, so a mistake in the Schur complement shows here.
  const double alpha = 0.9, s = 0.7, p = 0.5, x = -0.2;
  const double var_c = (1 - alpha * alpha) * s * s;
  EXPECT_NEAR(reference_log_density({x}, 1, alpha, {s}, {p}),
              -0.5 * std::pow(x - alpha * p, 2) / var_c - 0.5 * std::log(var_c) - 0.5 * kLnTwoPi, 1e-13);
  EXPECT_NEAR(reference_log_density({x}, 1, alpha, {s}, {}),
              -0.5 * x * x / (s * s) - std::log(s) - 0.5 * kLnTwoPi, 1e-13);
}

// ---- time-divisor scaling (docs/algorithms.md, "Time divisor d") ------------------------------------------

// The env spec at time divisor d (Pendulum: cheap to build, its time_divisor is what the agents read).
EnvSpec spec_at(int d) {
  return make_env("Pendulum", {.time_divisor = d})->spec();
}

// Base (d = 1) values different from every default, so a value that skipped its rule, or took a default, shows.
Config base_config(const std::string& algo) {
  Config c;
  c.set(algo + ".gamma", "0.97");
  c.set(algo + ".memory_size", "5000");
  c.set(algo + ".learning_starts", "700");
  c.set(algo + ".update_every", "2");
  c.set(algo + ".batch_size", "16");
  c.set_assignment(algo + ".actor_hidden=[8]");
  c.set_assignment(algo + ".critic_hidden=[8]");
  return c;
}

// gamma^(1/d), memory, learning start and update interval x d (TNNLS Sec. VI-A and its tables).
void expect_common_scaled(const CommonConfig& c, int d, double gamma, int64_t memory, int64_t start,
                          int64_t every) {
  EXPECT_NEAR(c.gamma, std::pow(gamma, 1.0 / d), 1e-15) << "d " << d;
  EXPECT_EQ(c.memory_size, memory * d) << "d " << d;
  EXPECT_EQ(c.learning_starts, start * d) << "d " << d;
  EXPECT_EQ(c.update_every, every * d) << "d " << d;
}

TEST(TimeDivisorScaling, AcerFamilyConfigsScaleEveryRuleFromExplicitBaseValues) {
  for (int d : {1, 3, 10}) {
    const EnvSpec spec = spec_at(d);
    ASSERT_EQ(spec.time_divisor, d);
    {
      Config c = base_config("acer");
      c.set("acer.lambda", "0.8");
      c.set("acer.max_len", "12");
      const auto cfg = AcerConfig::from(c, spec);
      expect_common_scaled(cfg.common, d, 0.97, 5000, 700, 2);
      EXPECT_EQ(cfg.max_len, 12 * d) << "d " << d;  // a base length, like every ACER-family length
      EXPECT_NEAR(cfg.lambda, 1.0 - (1.0 - 0.8) / d, 1e-15) << "d " << d;  // lambda_d (TNNLS Table II)
      EXPECT_EQ(cfg.common.batch_size, 16);
    }
    {
      Config c = base_config("acer-n");
      c.set("acer-n.n", "5");
      const auto cfg = AcerNConfig::from(c, spec);
      expect_common_scaled(cfg.common, d, 0.97, 5000, 700, 2);
      EXPECT_EQ(cfg.n, 5 * d) << "d " << d;
    }
    {
      Config c = base_config("acerac");
      c.set("acerac.n", "3");
      c.set("acerac.alpha", "0.7");
      const auto cfg = AceracConfig::from(c, spec);
      expect_common_scaled(cfg.common, d, 0.97, 5000, 700, 2);
      EXPECT_EQ(cfg.n, 3 * d) << "d " << d;
      EXPECT_NEAR(cfg.alpha, std::pow(0.7, 1.0 / d), 1e-15) << "d " << d;
    }
    {
      Config c = base_config("acerac2020");
      c.set("acerac2020.n", "6");
      c.set("acerac2020.alpha", "0.3");
      const auto cfg = Acerac2020Config::from(c, spec);
      expect_common_scaled(cfg.common, d, 0.97, 5000, 700, 2);
      EXPECT_EQ(cfg.n, 6 * d) << "d " << d;
      EXPECT_NEAR(cfg.alpha, std::pow(0.3, 1.0 / d), 1e-15) << "d " << d;
    }
    {
      Config c = base_config("susacer");
      c.set("susacer.n", "3");
      c.set("susacer.e0", "6");
      c.set("susacer.t_e", "20000");
      const auto cfg = SusacerConfig::from(c, spec);
      expect_common_scaled(cfg.common, d, 0.97, 5000, 700, 2);
      EXPECT_EQ(cfg.n, 3 * d) << "d " << d;                  // L_max = n
      EXPECT_NEAR(cfg.t_e, 20000.0 * d, 1e-9) << "d " << d;  // T_E x d
      EXPECT_NEAR(cfg.e0, 6.0, 1e-15) << "d " << d;          // E_0 is not scaled
    }
  }
}

TEST(TimeDivisorScaling, AcerFamilyDefaultsAreTheDocumentedBaseValuesScaled) {
  // The built-in defaults of docs/algorithms.md ("Config keys"), scaled: gamma 0.99, memory 1e6, update every 1
  // for all; learning start 1e3 (acer, acerac2020) or 1e4 (the others).
  for (int d : {1, 3, 10}) {
    const EnvSpec spec = spec_at(d);
    const Config none;
    const auto acer = AcerConfig::from(none, spec);
    expect_common_scaled(acer.common, d, 0.99, 1'000'000, 1000, 1);
    EXPECT_NEAR(acer.lambda, 1.0 - (1.0 - 0.9) / d, 1e-15);
    const auto acer_n = AcerNConfig::from(none, spec);
    expect_common_scaled(acer_n.common, d, 0.99, 1'000'000, 10000, 1);
    EXPECT_EQ(acer_n.n, 8 * d);
    const auto acerac = AceracConfig::from(none, spec);
    expect_common_scaled(acerac.common, d, 0.99, 1'000'000, 10000, 1);
    EXPECT_EQ(acerac.n, 2 * d);
    EXPECT_NEAR(acerac.alpha, std::pow(0.5, 1.0 / d), 1e-15);
    const auto acerac2020 = Acerac2020Config::from(none, spec);
    expect_common_scaled(acerac2020.common, d, 0.99, 1'000'000, 1000, 1);
    EXPECT_EQ(acerac2020.n, 4 * d);
    EXPECT_NEAR(acerac2020.alpha, std::pow(0.5, 1.0 / d), 1e-15);
    const auto sus = SusacerConfig::from(none, spec);
    expect_common_scaled(sus.common, d, 0.99, 1'000'000, 10000, 1);
    EXPECT_EQ(sus.n, 8 * d);
    EXPECT_NEAR(sus.t_e, 1e5 * d, 1e-9);
    EXPECT_NEAR(sus.e0, 4.0, 1e-15);
  }
}

std::unique_ptr<Agent> make_acer_family(const std::string& algo, const EnvSpec& spec, const Config& cfg) {
  for (auto& e : acer_family_agents())
    if (e.name == algo) return e.make(AgentContext{spec, cfg, 1});
  return nullptr;
}

TEST(TimeDivisorScaling, AcerFamilyAgentsScheduleLearningStartAndUpdatesTimesD) {
  for (const char* algo : {"acer", "acer-n", "acerac", "acerac2020", "susacer"})
    for (int d : {1, 3, 10}) {
      const EnvSpec spec = spec_at(d);
      auto agent = make_acer_family(algo, spec, base_config(algo));
      ASSERT_TRUE(agent) << algo;
      const UpdateSchedule s = agent->schedule();
      EXPECT_EQ(s.learning_starts, 700 * d) << algo << " d " << d;
      EXPECT_EQ(s.update_every, 2 * d) << algo << " d " << d;  // the same updates per physical second
      EXPECT_EQ(s.updates_per_call, 1) << algo << " d " << d;
    }
}

TEST(TimeDivisorScaling, SusacerAgentSustainsUpToNTimesDAndItsScheduleTakesTeTimesD) {
  for (int d : {1, 3, 10}) {
    const EnvSpec spec = spec_at(d);
    Config c = base_config("susacer");
    c.set("susacer.n", "3");
    c.set("susacer.e0", "1e9");    // p ~ 1e-9: every step after a decision is sustained until L_max
    c.set("susacer.t_e", "1e12");  // E_t stays ~E_0 over this test
    auto agent = make_acer_family("susacer", spec, c);
    ASSERT_TRUE(agent);
    std::vector<float> obs(spec.observation.dim(), 0.1f), action(spec.action.dim());
    std::vector<float> actions;
    agent->on_episode_start();
    for (int t = 0; t < 3 * 3 * d + 1; ++t) {
      agent->act(obs, true, action);
      actions.push_back(action[0]);
      agent->observe(Transition{obs, action, 0.0, false, false, obs});
    }
    // Runs of one repeated action: exactly L_max = n d steps each (then a new action is forced).
    std::vector<int> runs{1};
    for (size_t i = 1; i < actions.size(); ++i) {
      if (actions[i] == actions[i - 1])
        ++runs.back();
      else
        runs.push_back(1);
    }
    ASSERT_GE(runs.size(), 3u) << "d " << d;
    for (size_t i = 0; i + 1 < runs.size(); ++i) EXPECT_EQ(runs[i], 3 * d) << "run " << i << " d " << d;

    // E_t = E_0 + (1 - E_0) min(t / T_E, 1) with T_E = t_e d env steps (SusACER eq. 11).
    Config c2 = base_config("susacer");
    c2.set("susacer.e0", "4");
    c2.set("susacer.t_e", "20");
    auto a2 = make_acer_family("susacer", spec, c2);
    auto* sus = dynamic_cast<SusacerAgent*>(a2.get());
    ASSERT_TRUE(sus);
    for (int t = 0; t < 5 * d; ++t) {
      a2->act(obs, true, action);
      a2->observe(Transition{obs, action, 0.0, false, false, obs});
    }
    const double t_e = 20.0 * d;
    EXPECT_NEAR(sus->expected_duration(), 4.0 + (1.0 - 4.0) * std::min(5.0 * d / t_e, 1.0), 1e-12)
        << "d " << d;
  }
}

}  // namespace
