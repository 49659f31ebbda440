// ACER-family agents: loss pieces against hand computations, a finite-difference check of ACERAC's
// grad_theta W(u(theta), s) path, ratio edge cases, presets, checkpoint round trips and Pendulum smoke runs.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "finerl/algo/acer.hpp"
#include "finerl/algo/acer_n.hpp"
#include "finerl/algo/acerac.hpp"
#include "finerl/algo/acerac2020.hpp"
#include "finerl/algo/presets.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/susacer.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/explore/ar1.hpp"
#include "finerl/explore/density.hpp"
#include "finerl/nn/allocator.hpp"

using namespace finerl;
using namespace finerl::acer;

namespace {
// The smoke runs train as the CLI does, with its allocator settings (nn/allocator.hpp).
[[maybe_unused]] const bool kAllocatorConfigured = finerl::nn::configure_allocator().applied;

constexpr double kLn2Pi = 1.8378770664093453;
double ln_normal(double x, double m, double s) {
  return -0.5 * std::pow((x - m) / s, 2) - std::log(s) - 0.5 * kLn2Pi;
}

// ---- a tiny hand-checkable setting: obs dim 2, action dim 2, n = 3, two windows
// --------------------------------- Window 0: L = 3, not terminal, has a previous step. Window 1: L = 2,
// terminal, starts an episode. Actor and critic are single linear layers with fixed weights.
struct Tiny {
  static constexpr int B = 2, n = 3, od = 2, ad = 2;
  WindowBatch w;
  nn::Mlp actor{nullptr}, critic{nullptr};
  std::vector<double> Wa = {0.5, -0.3, 0.2, 0.8},
                      ba = {0.1, -0.2};  // A(s) = Wa s + ba (row-major [act, obs])
  std::vector<double> Wc, bc = {0.3};    // critic over [s] or [s, u]
  double sd = 0.4;

  Tiny(int beh_dim, int critic_extra) {
    w.batch = B;
    w.max_len = n;
    w.obs = {0.1,  0.2, -0.3, 0.4, 0.5, -0.6, 0.7, 0.8,  // window 0: s_0..s_3
             -0.2, 0.1, 0.3,  0.3, 0.9, -0.4, 0,   0};   // window 1: s_0, s_1, s_2 = final obs, padding
    w.action = {0.3, -0.1, 0.2,  0.5,  -0.4, 0.1,        //
                0.6, 0.2,  -0.2, -0.3, 0,    0};
    w.reward = {-1.0, 0.5, 2.0, 1.5, -0.5, 0};
    w.mask = {1, 1, 1, 1, 1, 0};
    w.flagged = {1, 1, 1, 1, 1, 0};
    w.length = {3, 2};
    w.terminal = {0, 1};
    w.episode_end = {0, 1};
    w.has_prev = {1, 0};
    w.prev_obs = {0.4, -0.1, 0, 0};
    w.prev_action = {0.2, 0.3, 0, 0};
    w.behaviour.assign(static_cast<size_t>(B * n * beh_dim), 0.0f);
    w.prev_behaviour.assign(static_cast<size_t>(B * beh_dim), 0.0f);
    w.start = {10, 20};
    actor = nn::Mlp(nn::MlpSpec{od, {}, ad});
    critic = nn::Mlp(nn::MlpSpec{od + critic_extra, {}, 1});
    Wc = critic_extra ? std::vector<double>{0.7, -0.2, 0.4, 0.9} : std::vector<double>{0.7, -0.2};
    torch::NoGradGuard g;
    auto set = [](torch::Tensor t, const std::vector<double>& v) {
      auto a = t.accessor<float, 2>();
      for (int64_t i = 0; i < t.size(0); ++i)
        for (int64_t j = 0; j < t.size(1); ++j)
          a[i][j] = static_cast<float>(v[static_cast<size_t>(i * t.size(1) + j)]);
    };
    auto params = actor->named_parameters();
    set(params["linear0.weight"], Wa);
    for (int i = 0; i < ad; ++i) params["linear0.bias"][i] = ba[static_cast<size_t>(i)];
    auto cp = critic->named_parameters();
    set(cp["linear0.weight"], Wc);
    cp["linear0.bias"][0] = bc[0];
  }
  float obs(int b, int k, int i) const { return w.obs[static_cast<size_t>((b * (n + 1) + k) * od + i)]; }
  float act(int b, int k, int i) const { return w.action[static_cast<size_t>((b * n + k) * ad + i)]; }
  float rew(int b, int k) const { return w.reward[static_cast<size_t>(b * n + k)]; }
  std::vector<double> A(const float* s) const {
    std::vector<double> a(ad);
    for (int i = 0; i < ad; ++i) a[i] = Wa[i * od] * s[0] + Wa[i * od + 1] * s[1] + ba[i];
    return a;
  }
  std::vector<double> A(int b, int k) const { return A(&w.obs[static_cast<size_t>((b * (n + 1) + k) * od)]); }
  double V(int b, int k) const { return Wc[0] * obs(b, k, 0) + Wc[1] * obs(b, k, 1) + bc[0]; }
  double W(const float* s, const std::vector<double>& u) const {
    return Wc[0] * s[0] + Wc[1] * s[1] + Wc[2] * u[0] + Wc[3] * u[1] + bc[0];
  }
  double logpi(int b, int k, double s) const {  // ln N(a_k; A(s_k), s^2 I)
    const auto m = A(b, k);
    return ln_normal(act(b, k, 0), m[0], s) + ln_normal(act(b, k, 1), m[1], s);
  }
  WindowTensors tensors(int beh_dim) const { return window_tensors(w, od, ad, beh_dim); }
  torch::Tensor std_t() const { return torch::full({ad}, sd, torch::kFloat32); }
};

// ---- common math
// --------------------------------------------------------------------------------------------------

TEST(Common, SoftTruncationPenaltyAndGaussian) {
  const auto x = torch::tensor({0.0, 1.0, 10.0, 1e6}, torch::kFloat64);
  const auto y = soft_truncate(x, 2.0);
  EXPECT_NEAR(y[1].item<double>(), 2.0 * std::tanh(0.5), 1e-12);
  EXPECT_NEAR(y[3].item<double>(), 2.0, 1e-12);
  EXPECT_TRUE(std::isfinite(ratio_from_log(torch::tensor({1e5}, torch::kFloat32))[0].item<float>()));
  const auto mean = torch::tensor({{0.5, -1.5}, {2.0, 0.9}}, torch::kFloat64);
  const auto pen = bound_penalty(mean, 0.1);
  EXPECT_NEAR(pen[0].item<double>(), 0.1 * 0.25, 1e-12);
  EXPECT_NEAR(pen[1].item<double>(), 0.1 * 1.0, 1e-12);
  const auto lp = gaussian_log_density(torch::tensor({{0.3, -0.2}}, torch::kFloat64),
                                       torch::tensor({{0.1, 0.1}}, torch::kFloat64),
                                       torch::tensor({0.5, 2.0}, torch::kFloat64));
  EXPECT_NEAR(lp[0].item<double>(), ln_normal(0.3, 0.1, 0.5) + ln_normal(-0.2, 0.1, 2.0), 1e-12);
}

TEST(Common, Ar1TorchDensityEqualsExploreReference) {
  Rng rng(3);
  for (double alpha : {0.0, 0.5, 0.95}) {
    const int B = 2, L = 7, dim = 2;
    std::vector<double> xi(B * L * dim), prev(B * dim);
    for (auto& v : xi) v = rng.normal(0, 0.5);
    for (auto& v : prev) v = rng.normal(0, 0.5);
    const auto xt = torch::tensor(xi, torch::kFloat64).view({B, L, dim});
    const auto pt = torch::tensor(prev, torch::kFloat64).view({B, dim});
    const auto hp = torch::tensor({1.0, 0.0}, torch::kFloat64);
    const std::vector<double> sd = {0.4, 0.9};
    const auto terms = ar1_step_log_density(xt, pt, hp, alpha, torch::tensor(sd, torch::kFloat64));
    const auto cum = terms.cumsum(1);
    for (int b = 0; b < B; ++b)
      for (int l = 1; l <= L; ++l) {  // every prefix = the l-step marginal
        std::span<const double> x(&xi[static_cast<size_t>(b * L * dim)], static_cast<size_t>(l * dim));
        std::span<const double> p = b == 0 ? std::span<const double>(&prev[0], 2) : std::span<const double>();
        const double ref = ar1_sequence_log_density_dense(x, l, alpha, sd, p);
        EXPECT_NEAR(cum[b][l - 1].item<double>(), ref, 1e-9 * std::abs(ref) + 1e-9);
      }
  }
}

TEST(Common, NStepAdvantagesHandCase) {
  // n = 3; row 0: L = 3 not terminal; row 1: L = 2 terminal. gamma = 0.9.
  const auto r = torch::tensor({{1.0, 2.0, 3.0}, {1.0, -1.0, 0.0}}, torch::kFloat64);
  const auto v = torch::tensor({{10.0, 20.0, 30.0, 40.0}, {5.0, 6.0, 7.0, 99.0}}, torch::kFloat64);
  const auto L = torch::tensor({3, 2}, torch::kInt64);
  const auto term = torch::tensor({0.0, 1.0}, torch::kFloat64);
  const auto a = n_step_advantages(r, v, L, term, 0.9);
  EXPECT_NEAR(a[0][0].item<double>(), 1 + 0.9 * 20 - 10, 1e-12);
  EXPECT_NEAR(a[0][1].item<double>(), 1 + 0.9 * 2 + 0.81 * 30 - 10, 1e-12);
  EXPECT_NEAR(a[0][2].item<double>(), 1 + 0.9 * 2 + 0.81 * 3 + 0.729 * 40 - 10, 1e-12);
  EXPECT_NEAR(a[1][0].item<double>(), 1 + 0.9 * 6 - 5, 1e-12);
  EXPECT_NEAR(a[1][1].item<double>(), 1 - 0.9 - 5, 1e-12);  // terminal: no bootstrap
  EXPECT_NEAR(a[1][2].item<double>(), 1 - 0.9 - 5, 1e-12);  // m > L repeats m = L
  EXPECT_NEAR(discounted_sum(r, 0.9)[0].item<double>(), 1 + 1.8 + 2.43, 1e-12);
}

// ---- loss pieces vs hand computations
// ---------------------------------------------------------------------------

TEST(Losses, AcerTdEstimateActorAndCriticLossesMatchHandComputation) {
  Tiny t(1, 0);
  const double gamma = 0.9, b = 1.5, beta = 0.1;
  // Behaviour log-densities: the current density shifted so that ratios are e^0.3, e^-0.5, e^0.9 ...
  const double shift[2][3] = {{-0.3, 0.5, -0.9}, {0.2, -0.4, 0}};
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < 3; ++k)
      if (t.w.mask[static_cast<size_t>(bb * 3 + k)] > 0)
        t.w.behaviour[static_cast<size_t>(bb * 3 + k)] =
            static_cast<float>(t.logpi(bb, k, t.sd) + shift[bb][k]);
  const auto l = acer_losses(t.tensors(1), *t.actor, *t.critic, t.std_t(), gamma, b, beta);
  double actor = 0, critic = 0;
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.w.length[static_cast<size_t>(bb)];
    double d = 0, cum = 0;
    for (int k = 0; k < L; ++k) {
      cum += -shift[bb][k];
      const double c = std::min(std::exp(cum), b);
      const bool done = t.w.terminal[static_cast<size_t>(bb)] > 0 && k == L - 1;
      const double delta = t.rew(bb, k) + (done ? 0.0 : gamma * t.V(bb, k + 1)) - t.V(bb, k);
      d += std::pow(gamma, k) * delta * c;
    }
    EXPECT_NEAR(l.d[bb].item<double>(), d, 1e-5) << "window " << bb;
    const auto m0 = t.A(bb, 0);
    double pen = 0;
    for (double m : m0) pen += beta * std::pow(std::max(0.0, std::abs(m) - 1), 2);
    actor += (-t.logpi(bb, 0, t.sd) * d + pen) / 2;
    critic += -t.V(bb, 0) * d / 2;
  }
  EXPECT_NEAR(l.actor.item<double>(), actor, 1e-5);
  EXPECT_NEAR(l.critic.item<double>(), critic, 1e-5);
  EXPECT_LE(l.rho.max().item<double>(), b + 1e-6);
}

TEST(Losses, AcerNTdEstimateMatchesHandComputation) {
  Tiny t(1, 0);
  const double gamma = 0.9, b = 2.0;
  const double shift[2][3] = {{-0.3, 0.5, -0.9}, {0.2, -0.4, 0}};
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < 3; ++k)
      if (t.w.mask[static_cast<size_t>(bb * 3 + k)] > 0)
        t.w.behaviour[static_cast<size_t>(bb * 3 + k)] =
            static_cast<float>(t.logpi(bb, k, t.sd) + shift[bb][k]);
  const auto l = acer_n_losses(t.tensors(1), *t.actor, *t.critic, t.std_t(), gamma, b, 0.0);
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.w.length[static_cast<size_t>(bb)];
    const bool term = t.w.terminal[static_cast<size_t>(bb)] > 0;
    double d = 0;
    for (int m = 1; m <= 3; ++m) {
      const int me = std::min(m, L);
      double R = 0, cum = 0;
      for (int k = 0; k < me; ++k) {
        R += std::pow(gamma, k) * t.rew(bb, k);
        cum += -shift[bb][k];
      }
      const double adv = R + ((term && me == L) ? 0.0 : std::pow(gamma, me) * t.V(bb, me)) - t.V(bb, 0);
      d += adv * b * std::tanh(std::exp(cum) / b) / 3;
    }
    EXPECT_NEAR(l.d[bb].item<double>(), d, 1e-5) << "window " << bb;
  }
}

TEST(Losses, SusacerTdEstimateWithSustainedChosenAndForcedRatiosMatchesHandComputation) {
  Tiny t(kSusBehaviourDim, 0);
  const double gamma = 0.9, b = 3.0, p_now = 0.5, p_old = 0.25, s_now = 0.3, s_old = 0.4;
  // Window 0: k = 0 decision, k = 1 sustained (a_1 = a_0), k = 2 chosen. Window 1: k = 0 decision, k = 1
  // forced.
  for (int i = 0; i < 2; ++i) t.w.action[static_cast<size_t>(2 + i)] = t.w.action[static_cast<size_t>(i)];
  const int kinds[2][3] = {{2, 1, 0}, {2, 2, 0}};
  auto beh = [&](int bb, int k, int f) -> float& {
    return t.w.behaviour[static_cast<size_t>((bb * 3 + k) * kSusBehaviourDim + f)];
  };
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < t.w.length[static_cast<size_t>(bb)]; ++k) {
      const double la =
          t.logpi(bb, k, s_old) - 0.2 * (k + 1);  // behaviour actor differs from the current one
      beh(bb, k, kLogPiA) = static_cast<float>(la);
      beh(bb, k, kKind) = static_cast<float>(kinds[bb][k]);
      beh(bb, k, kLogPiEnv) = static_cast<float>(kinds[bb][k] == 1   ? std::log(1 - p_old)
                                                 : kinds[bb][k] == 0 ? std::log(p_old) + la
                                                                     : la);
    }
  const auto std_now = torch::full({2}, s_now, torch::kFloat32);
  const auto l = susacer_losses(t.tensors(kSusBehaviourDim), *t.actor, *t.critic, std_now,
                                SusacerParams{gamma, b, 0.0, p_now, 0.0});
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.w.length[static_cast<size_t>(bb)];
    const bool term = t.w.terminal[static_cast<size_t>(bb)] > 0;
    double d = 0;
    for (int m = 1; m <= 3; ++m) {
      const int me = std::min(m, L);
      double R = 0, is = 1;
      for (int k = 0; k < me; ++k) {
        R += std::pow(gamma, k) * t.rew(bb, k);
        const double pa = std::exp(t.logpi(bb, k, s_now) - beh(bb, k, kLogPiA));  // pi_a / pi_a,old
        if (k == 0 || kinds[bb][k] == 2)
          is *= pa;  // first step / forced: plain pi_a ratio
        else if (kinds[bb][k] == 1)
          is *= (1 - p_now) / (1 - p_old);  // sustained (eq. 4)
        else
          is *= p_now / p_old * pa;  // chosen (eq. 4)
      }
      const double adv = R + ((term && me == L) ? 0.0 : std::pow(gamma, me) * t.V(bb, me)) - t.V(bb, 0);
      d += adv * b * std::tanh(is / b) / 3;
    }
    EXPECT_NEAR(l.d[bb].item<double>(), d, 2e-5) << "window " << bb;
  }
}

// ACERAC's expected quantities for the Tiny windows, from explore/density.hpp's plain-C++ O(L) density.
struct AceracExpect {
  double d[2], rho[2], actor;
};
AceracExpect acerac_expect(const Tiny& t, double alpha, double gamma, double b, double beta) {
  AceracExpect e{};
  const std::vector<double> sd(2, t.sd);
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.w.length[static_cast<size_t>(bb)];
    const bool hp = t.w.has_prev[static_cast<size_t>(bb)] > 0;
    std::vector<double> xn, xo, pn, po;
    for (int k = 0; k < L; ++k) {
      const auto m = t.A(bb, k);
      for (int i = 0; i < 2; ++i) {
        xn.push_back(t.act(bb, k, i) - m[static_cast<size_t>(i)]);
        xo.push_back(t.act(bb, k, i) - t.w.behaviour[static_cast<size_t>((bb * 3 + k) * 2 + i)]);
      }
    }
    std::vector<double> Ap;
    if (hp) {
      Ap = t.A(&t.w.prev_obs[static_cast<size_t>(bb * 2)]);
      for (int i = 0; i < 2; ++i) {
        pn.push_back(t.w.prev_action[static_cast<size_t>(bb * 2 + i)] - Ap[static_cast<size_t>(i)]);
        po.push_back(t.w.prev_action[static_cast<size_t>(bb * 2 + i)] -
                     t.w.prev_behaviour[static_cast<size_t>(bb * 2 + i)]);
      }
    }
    const double ln_now = ar1_sequence_log_density(xn, L, alpha, sd, pn);
    const double ln_old = ar1_sequence_log_density(xo, L, alpha, sd, po);
    e.rho[bb] = b * std::tanh(std::exp(ln_now - ln_old) / b);
    const auto A0 = t.A(bb, 0);
    std::vector<double> u_prev(2), u_last(2);
    const auto AL = t.A(bb, L), ALm1 = t.A(bb, L - 1);
    for (int i = 0; i < 2; ++i) {
      u_prev[static_cast<size_t>(i)] = hp ? A0[static_cast<size_t>(i)] + alpha * pn[static_cast<size_t>(i)]
                                          : t.act(bb, 0, i);  // TNNLS eq. 30 at an episode start
      u_last[static_cast<size_t>(i)] =
          AL[static_cast<size_t>(i)] + alpha * (t.act(bb, L - 1, i) - ALm1[static_cast<size_t>(i)]);
    }
    double R = 0;
    for (int k = 0; k < L; ++k) R += std::pow(gamma, k) * t.rew(bb, k);
    const bool term = t.w.terminal[static_cast<size_t>(bb)] > 0;
    const double boot = term ? 0.0 : std::pow(gamma, L);
    const double Wl = t.W(&t.w.obs[static_cast<size_t>((bb * 4 + L) * 2)], u_last);
    const double Wp = t.W(&t.w.obs[static_cast<size_t>((bb * 4) * 2)], u_prev);
    e.d[bb] = R + boot * Wl - Wp;
    double pen = 0;
    for (double m : A0) pen += beta * std::pow(std::max(0.0, std::abs(m) - 1), 2);
    e.actor += (-(ln_now * e.d[bb] * e.rho[bb] + boot * Wl * e.rho[bb]) + pen) / 2;
  }
  return e;
}

void set_acerac_behaviour(Tiny& t) {
  // Behaviour means = current means + offsets, so the ratio is non-trivial.
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < 3; ++k) {
      const auto m = t.A(bb, k);
      for (int i = 0; i < 2; ++i)
        t.w.behaviour[static_cast<size_t>((bb * 3 + k) * 2 + i)] =
            t.w.mask[static_cast<size_t>(bb * 3 + k)] > 0
                ? static_cast<float>(m[static_cast<size_t>(i)] + 0.05 * (i + 1) - 0.03 * k)
                : 0.0f;
    }
  t.w.prev_behaviour = {0.1f, 0.25f, 0.0f, 0.0f};
}

TEST(Losses, AceracTdEstimateRatioAndActorLossMatchHandComputation) {
  Tiny t(2, 2);
  set_acerac_behaviour(t);
  const AceracParams p{0.6, 0.9, 2.0, 0.1};
  const auto l = acerac_losses(t.tensors(2), *t.actor, *t.critic, t.std_t(), p);
  const auto e = acerac_expect(t, p.alpha, p.gamma, p.b, p.beta);
  for (int bb = 0; bb < 2; ++bb) {
    EXPECT_NEAR(l.d[bb].item<double>(), e.d[bb], 1e-5) << "window " << bb;
    EXPECT_NEAR(l.rho[bb].item<double>(), e.rho[bb], 1e-5) << "window " << bb;
  }
  EXPECT_NEAR(l.actor.item<double>(), e.actor, 1e-4);
  EXPECT_TRUE(std::isfinite(l.critic.item<double>()));
}

TEST(Losses, Acerac2020TdEstimateOverAllPrefixesMatchesHandComputation) {
  Tiny t(2, 0);
  set_acerac_behaviour(t);
  const Acerac2020Params p{0.6, 0.9, 2.0, 0.0};
  const auto l = acerac2020_losses(t.tensors(2), *t.actor, *t.critic, t.std_t(), p);
  const std::vector<double> sd(2, t.sd);
  for (int bb = 0; bb < 2; ++bb) {
    const int L = t.w.length[static_cast<size_t>(bb)];
    const bool hp = t.w.has_prev[static_cast<size_t>(bb)] > 0;
    const bool term = t.w.terminal[static_cast<size_t>(bb)] > 0;
    std::vector<double> pn, po;
    if (hp) {
      const auto Ap = t.A(&t.w.prev_obs[static_cast<size_t>(bb * 2)]);
      for (int i = 0; i < 2; ++i) {
        pn.push_back(t.w.prev_action[static_cast<size_t>(bb * 2 + i)] - Ap[static_cast<size_t>(i)]);
        po.push_back(t.w.prev_action[static_cast<size_t>(bb * 2 + i)] -
                     t.w.prev_behaviour[static_cast<size_t>(bb * 2 + i)]);
      }
    }
    double dsum = 0;
    for (int m = 1; m <= L; ++m) {  // d^n = 0 for n > L
      std::vector<double> xn, xo;
      double R = 0;
      for (int k = 0; k < m; ++k) {
        const auto mu = t.A(bb, k);
        for (int i = 0; i < 2; ++i) {
          xn.push_back(t.act(bb, k, i) - mu[static_cast<size_t>(i)]);
          xo.push_back(t.act(bb, k, i) - t.w.behaviour[static_cast<size_t>((bb * 3 + k) * 2 + i)]);
        }
        R += std::pow(p.gamma, k) * t.rew(bb, k);
      }
      const double rho = p.b * std::tanh(std::exp(ar1_sequence_log_density(xn, m, p.alpha, sd, pn) -
                                                  ar1_sequence_log_density(xo, m, p.alpha, sd, po)) /
                                         p.b);
      const double td = R + ((term && m == L) ? 0.0 : std::pow(p.gamma, m) * t.V(bb, m)) - t.V(bb, 0);
      dsum += td * rho / 3;  // 1/tau
    }
    EXPECT_NEAR(l.d[bb].item<double>(), dsum, 1e-5) << "window " << bb;
  }
}

// ---- finite differences: the gamma^L grad_theta W(u(theta), s) path
// ---------------------------------------------

TEST(Gradients, AceracActorGradientThroughCriticInputMatchesFiniteDifferences) {
  torch::manual_seed(0);  // test-only: the random tiny networks below
  Tiny t(2, 2);
  set_acerac_behaviour(t);
  // Double-precision copies with a hidden layer, so the path through u is non-linear.
  nn::Mlp actor(nn::MlpSpec{2, {5}, 2}), critic(nn::MlpSpec{4, {6}, 1});
  actor->to(torch::kFloat64);
  critic->to(torch::kFloat64);
  auto w = t.tensors(2);
  for (auto* x : {&w.obs, &w.action, &w.reward, &w.behaviour, &w.mask, &w.terminal, &w.has_prev, &w.prev_obs,
                  &w.prev_action, &w.prev_behaviour})
    *x = x->to(torch::kFloat64);
  const auto sd = torch::full({2}, 0.4, torch::kFloat64);
  const AceracParams p{0.6, 0.9, 2.0, 0.1};
  const auto l = acerac_losses(w, *actor, *critic, sd, p);
  const auto params = actor->parameters();
  const auto grads = torch::autograd::grad({l.actor}, params);
  // The surrogate whose gradient Alg. 1 line 9 is: d, rho and X_{j-1} held at their current values.
  const auto d0 = l.d.detach(), rho0 = l.rho.detach();
  const auto Xp = [&] {
    torch::NoGradGuard g;
    return (w.prev_action - actor->forward(w.prev_obs)) * w.has_prev.unsqueeze(1);
  }();
  auto surrogate = [&]() {
    torch::NoGradGuard g;
    const auto A = actor->forward(w.obs);
    const auto lp =
        (ar1_step_log_density(w.action - A.narrow(1, 0, 3), Xp, w.has_prev, p.alpha, sd) * w.mask).sum(1);
    const auto L = w.length;
    auto idx = [&](const torch::Tensor& x, const torch::Tensor& i) {
      return x.gather(1, i.view({-1, 1, 1}).expand({x.size(0), 1, x.size(2)})).squeeze(1);
    };
    const auto u_last = idx(A, L) + p.alpha * (idx(w.action, L - 1) - idx(A, L - 1));
    const auto Wl = critic->forward(torch::cat({idx(w.obs, L), u_last}, 1)).squeeze(-1);
    const auto boot = torch::pow(p.gamma, L.to(torch::kFloat64)) * (1.0 - w.terminal);
    return ((-(lp * d0 * rho0 + boot * Wl * rho0)) + bound_penalty(A.select(1, 0), p.beta))
        .mean()
        .item<double>();
  };
  double max_rel = 0;
  int checked = 0;
  for (size_t pi = 0; pi < params.size(); ++pi) {
    auto flat = params[pi].view(-1);
    for (int64_t j = 0; j < flat.numel(); j += 3) {
      const double h = 1e-6;
      double f_plus, f_minus;
      {
        torch::NoGradGuard g;
        const double v = flat[j].item<double>();
        flat[j] = v + h;
        f_plus = surrogate();
        flat[j] = v - h;
        f_minus = surrogate();
        flat[j] = v;
      }
      const double fd = (f_plus - f_minus) / (2 * h);
      const double an = grads[pi].view(-1)[j].item<double>();
      max_rel = std::max(max_rel, std::abs(fd - an) / std::max(1e-6, std::abs(fd) + std::abs(an)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 10);
  EXPECT_LT(max_rel, 1e-5);
}

// ---- ratio edge cases
// ---------------------------------------------------------------------------------------------

TEST(Ratios, EpisodeStartAndUnchangedPolicyGiveRatioOne) {
  Tiny t(2, 2);
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < 3; ++k) {
      const auto m = t.A(bb, k);
      for (int i = 0; i < 2; ++i)
        t.w.behaviour[static_cast<size_t>((bb * 3 + k) * 2 + i)] =
            static_cast<float>(m[static_cast<size_t>(i)]);
    }
  const auto Ap = t.A(&t.w.prev_obs[0]);
  t.w.prev_behaviour = {static_cast<float>(Ap[0]), static_cast<float>(Ap[1]), 0, 0};
  const auto l = acerac_losses(t.tensors(2), *t.actor, *t.critic, t.std_t(), {0.6, 0.9, 2.0, 0.0});
  for (int bb = 0; bb < 2; ++bb) EXPECT_NEAR(l.rho[bb].item<double>(), 2.0 * std::tanh(0.5), 1e-5);
}

TEST(Ratios, CutWindowIgnoresPaddedSteps) {
  Tiny t(2, 2);
  set_acerac_behaviour(t);
  const AceracParams p{0.6, 0.9, 2.0, 0.1};
  const auto a = acerac_losses(t.tensors(2), *t.actor, *t.critic, t.std_t(), p);
  // Garbage in the padded step of window 1 (k = 2, and the obs beyond s_L) must change nothing.
  t.w.action[10] = 5.0f;
  t.w.action[11] = -7.0f;
  t.w.reward[5] = 100.0f;
  t.w.behaviour[10] = 3.0f;
  t.w.obs[14] = 9.0f;
  t.w.obs[15] = -9.0f;
  const auto b = acerac_losses(t.tensors(2), *t.actor, *t.critic, t.std_t(), p);
  EXPECT_NEAR(a.actor.item<double>(), b.actor.item<double>(), 1e-6);
  EXPECT_NEAR(a.critic.item<double>(), b.critic.item<double>(), 1e-6);
  EXPECT_NEAR(a.rho[1].item<double>(), b.rho[1].item<double>(), 1e-7);
  // The same for the actor gradient.
  t.actor->zero_grad();
  b.actor.backward({}, false, false, t.actor->parameters());
  const auto g1 = t.actor->parameters()[0].grad().clone();
  Tiny u(2, 2);
  set_acerac_behaviour(u);
  const auto c = acerac_losses(u.tensors(2), *u.actor, *u.critic, u.std_t(), p);
  c.actor.backward({}, false, false, u.actor->parameters());
  EXPECT_TRUE(torch::allclose(g1, u.actor->parameters()[0].grad(), 1e-5, 1e-6));
}

TEST(Ratios, SustainedStepsAsPToOneAndOverflowClamp) {
  Tiny t(kSusBehaviourDim, 0);
  for (int i = 0; i < 2; ++i) t.w.action[static_cast<size_t>(2 + i)] = t.w.action[static_cast<size_t>(i)];
  auto beh = [&](int bb, int k, int f) -> float& {
    return t.w.behaviour[static_cast<size_t>((bb * 3 + k) * kSusBehaviourDim + f)];
  };
  for (int bb = 0; bb < 2; ++bb)
    for (int k = 0; k < 3; ++k) {
      beh(bb, k, kLogPiA) = static_cast<float>(t.logpi(bb, k, t.sd));
      beh(bb, k, kKind) = (bb == 0 && k == 1) ? 1.0f : 2.0f;  // window 0: step 1 sustained
      beh(bb, k, kLogPiEnv) = (bb == 0 && k == 1) ? static_cast<float>(std::log(0.5)) : beh(bb, k, kLogPiA);
    }
  const auto sd = t.std_t();
  std::vector<double> rho_m2;
  for (double p : {0.5, 0.9, 0.999, 1.0}) {
    const auto l =
        susacer_losses(t.tensors(kSusBehaviourDim), *t.actor, *t.critic, sd, {0.9, 3.0, 0.0, p, 0.0});
    EXPECT_TRUE(std::isfinite(l.actor.item<double>())) << p;
    EXPECT_TRUE(std::isfinite(l.d[0].item<double>())) << p;
    rho_m2.push_back(l.rho[0].item<double>());  // rho^3 of window 0 includes the sustained step
  }
  EXPECT_NEAR(rho_m2[0], 3.0 * std::tanh(1.0 / 3.0), 1e-5);  // p = p_t: every ratio is 1
  EXPECT_GT(rho_m2[0], rho_m2[1]);
  EXPECT_GT(rho_m2[1], rho_m2[2]);
  EXPECT_LT(rho_m2[3], 1e-6);  // p = 1: sustaining is impossible now, the trajectory's weight vanishes
  // Overflow: a behaviour density 1e4 nats below the current one gives exactly the cap.
  Tiny a(1, 0);
  a.w.behaviour = {-1e4f, -1e4f, -1e4f, -1e4f, -1e4f, 0.0f};
  const auto l1 = acer_losses(a.tensors(1), *a.actor, *a.critic, a.std_t(), 0.9, 2.0, 0.0);
  EXPECT_NEAR(l1.rho.max().item<double>(), 2.0, 1e-6);
  EXPECT_TRUE(std::isfinite(l1.actor.item<double>()));
  const auto l2 = acer_n_losses(a.tensors(1), *a.actor, *a.critic, a.std_t(), 0.9, 2.0, 0.0);
  EXPECT_NEAR(l2.rho.max().item<double>(), 2.0, 1e-6);
  EXPECT_TRUE(std::isfinite(l2.actor.item<double>()));
}

// ---- presets
// ------------------------------------------------------------------------------------------------------

TEST(Presets, ListedAndResolvedPerEnvAndDivisor) {
  const auto all = list_presets();
  std::vector<std::string> names;
  for (const auto& p : all) names.push_back(p.name);
  for (const char* want : {"acer/tnnls", "acer/iconip2020", "acer-n/iconip2023", "acerac/tnnls",
                           "acerac2020/iconip2020", "susacer/iconip2023", "susacer/ablation-e8-t3e5"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  // The ACER-family presets (the baselines add theirs under presets/<algo>/ too).
  size_t ours = 0;
  for (const auto& p : all)
    for (const auto& e : acer_family_agents()) ours += p.algo == e.name;
  EXPECT_EQ(ours, 24u);  // 15 from the papers + 5 Pendulum + 4 MuJoCo presets
  // A MuJoCo preset is its paper preset plus the velocity scale and the reward scale.
  const auto mj = preset_config("acerac/mujoco", "Walker2d", 1),
             paper = preset_config("acerac/tnnls", "Walker2d", 1);
  EXPECT_DOUBLE_EQ(mj.get_double("env.velocity_scale", 1.0), 0.1);
  EXPECT_DOUBLE_EQ(mj.get_double("acerac.reward_scale", 1.0), 0.1);
  for (const char* p : {"acer/mujoco", "acer-n/mujoco", "susacer/mujoco"}) {
    const std::string algo = std::string(p).substr(0, std::string(p).find('/'));
    EXPECT_DOUBLE_EQ(preset_config(p, "Hopper", 3).get_double(algo + ".reward_scale", 1.0), 0.1) << p;
    EXPECT_DOUBLE_EQ(preset_config(p, "Hopper", 3).get_double("env.velocity_scale", 1.0), 0.1) << p;
  }
  for (const char* k : {"acerac.actor_lr", "acerac.critic_lr", "acerac.std", "acerac.n", "acerac.alpha"})
    EXPECT_DOUBLE_EQ(mj.get_double(k, -1), paper.get_double(k, -2)) << k;
  const auto hc3 = preset_config("acer/tnnls", "HalfCheetah-v4", 3);
  EXPECT_DOUBLE_EQ(hc3.get_double("acer.actor_lr", 0), 3e-6);
  EXPECT_DOUBLE_EQ(hc3.get_double("acer.critic_lr", 0), 3e-5);
  const auto hop3 = preset_config("acer/tnnls", "Hopper", 3);
  EXPECT_DOUBLE_EQ(hop3.get_double("acer.b", 0), 3);
  EXPECT_EQ(hop3.get_int("acer.learning_starts", 0), 10000);
  const auto hop1 = preset_config("acer/tnnls", "Hopper", 1);
  EXPECT_DOUBLE_EQ(hop1.get_double("acer.b", 0), 2);
  EXPECT_DOUBLE_EQ(preset_config("susacer/iconip2023", "Hopper", 1).get_double("susacer.e0", 0), 2);
  // SusACER paper, Table 4: trajectory length n = 4 for SusACER (L_max = n) and its constant-n ACER baseline.
  EXPECT_EQ(preset_config("susacer/iconip2023", "Hopper", 1).get_int("susacer.n", 0), 4);
  EXPECT_EQ(preset_config("susacer/ablation-e8-t3e5", "Ant", 1).get_int("susacer.n", 0), 4);
  EXPECT_EQ(preset_config("acer-n/iconip2023", "Hopper", 1).get_int("acer-n.n", 0), 4);
  EXPECT_DOUBLE_EQ(preset_config("acerac2020/iconip2020", "Hopper", 1).get_double("acerac2020.std", 0), 0.3);
  EXPECT_THROW(preset_config("acerac/nope", "Hopper", 1), UsageError);
  try {
    preset_config("acerac/nope", "Hopper", 1);
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("acerac/tnnls"), std::string::npos);
  }
}

TEST(Presets, EveryPresetBuildsItsAgentAndUsesEveryKey) {
  auto env = make_env("Pendulum");
  for (const auto& info : list_presets()) {
    bool ours = false;
    for (const auto& e : acer_family_agents()) ours = ours || e.name == info.algo;
    if (!ours) continue;  // baselines test their own presets
    for (int d : {1, 3, 10}) {
      Config cfg = preset_config(info.name, "Hopper", d);
      cfg.set(info.algo + ".memory_size", "100");
      cfg.set_assignment(info.algo + ".actor_hidden=[8]");
      cfg.set_assignment(info.algo + ".critic_hidden=[8]");
      AgentContext ctx{env->spec(), cfg, 1};
      std::unique_ptr<Agent> agent;
      for (auto& e : acer_family_agents())
        if (e.name == info.algo) agent = e.make(ctx);
      ASSERT_TRUE(agent) << info.name;
      env_options_from_config(cfg);  // the env's keys (the mujoco presets set env.velocity_scale)
      EXPECT_NO_THROW(cfg.check_all_used()) << info.name;
    }
  }
}

TEST(Config, RejectsOutOfRangeValues) {
  auto env = make_env("Pendulum");
  Config cfg;
  cfg.set("acerac.alpha", "1.5");
  EXPECT_THROW(AceracConfig::from(cfg, env->spec()), ConfigError);
  Config c2;
  c2.set("susacer.e0", "0.5");
  EXPECT_THROW(SusacerConfig::from(c2, env->spec()), ConfigError);
  Config c3;
  c3.set("acer.lambda", "1");
  EXPECT_THROW(AcerConfig::from(c3, env->spec()), ConfigError);
}

// ---- agents on Pendulum
// -----------------------------------------------------------------------------------------

Config small_config(const std::string& algo, int64_t learning_starts) {
  Config c;
  c.set(algo + ".memory_size", "20000");
  c.set(algo + ".batch_size", "32");
  c.set(algo + ".learning_starts", std::to_string(learning_starts));
  c.set_assignment(algo + ".actor_hidden=[32, 32]");
  c.set_assignment(algo + ".critic_hidden=[32, 32]");
  c.set(algo + ".actor_lr", "1e-4");
  c.set(algo + ".critic_lr", "1e-3");
  c.set(algo + ".gamma", "0.9");
  if (algo == "susacer") {
    c.set("susacer.t_e", "2000");
    c.set("susacer.n", "4");
  }
  if (algo == "acer-n") c.set("acer-n.n", "4");
  return c;
}

std::unique_ptr<Agent> make(const std::string& algo, const EnvSpec& spec, const Config& cfg, uint64_t seed) {
  for (auto& e : acer_family_agents())
    if (e.name == algo) return e.make(AgentContext{spec, cfg, seed});
  return nullptr;
}

// Runs `steps` env steps with updates per the agent's schedule; calls on_update with each update's stats.
struct Runner {
  std::unique_ptr<Env> env = make_env("Pendulum");
  std::vector<float> obs, action;
  uint64_t episode = 0;
  bool need_reset = true;
  void run(Agent& agent, int steps, const std::function<void(const UpdateStats&)>& on_update,
           std::vector<float>* actions_out = nullptr) {
    const auto sched = agent.schedule();
    action.resize(env->spec().action.dim());
    for (int t = 0; t < steps; ++t) {
      if (need_reset) {
        auto o = env->reset(1000 + episode++);
        obs.assign(o.begin(), o.end());
        agent.on_episode_start();
        need_reset = false;
      }
      agent.act(obs, true, action);
      if (actions_out) actions_out->insert(actions_out->end(), action.begin(), action.end());
      const auto r = env->step(action);
      Transition tr{obs, action, r.reward, r.terminated, r.truncated, r.obs};
      agent.observe(tr);
      obs.assign(r.obs.begin(), r.obs.end());
      need_reset = r.terminated || r.truncated;
      const int64_t n = static_cast<int64_t>(total_++) + 1;
      if (n >= sched.learning_starts && n % sched.update_every == 0) on_update(agent.update());
    }
  }
  size_t total_ = 0;
};

double stat(const UpdateStats& s, const std::string& name) {
  for (const auto& [k, v] : s.values)
    if (k == name) return v;
  return std::nan("");
}

class AgentTest : public ::testing::TestWithParam<std::string> {};

// Runs an agent, checkpoints it, and continues it and a restored copy side by side: same actions and stats.
void expect_round_trip(const std::string& algo, const Config& cfg) {
  Runner run1;
  auto a = make(algo, run1.env->spec(), cfg, 7);
  run1.run(*a, 260, [](const UpdateStats&) {});  // crosses an episode end (200 steps)
  Archive ar;
  a->save(ar);
  const Archive restored = Archive::deserialize(ar.serialize());
  const auto env_state = run1.env->get_state();
  Runner run2;
  run2.env->reset(0);
  run2.env->set_state(env_state);
  run2.obs = run1.obs;
  run2.episode = run1.episode;
  run2.need_reset = run1.need_reset;
  run2.total_ = run1.total_;
  std::vector<float> act1, act2;
  std::vector<double> st1, st2;
  run1.run(
      *a, 40, [&](const UpdateStats& s) { st1.push_back(stat(s, "critic_loss")); }, &act1);
  auto b = make(algo, run2.env->spec(), cfg, 999);  // a different seed: everything must come from the archive
  b->load(restored);
  run2.run(
      *b, 40, [&](const UpdateStats& s) { st2.push_back(stat(s, "critic_loss")); }, &act2);
  EXPECT_EQ(act1, act2);
  EXPECT_EQ(st1, st2);
  EXPECT_FALSE(st1.empty());
}

TEST_P(AgentTest, SaveLoadRoundTripGivesIdenticalActionsAndUpdates) {
  expect_round_trip(GetParam(), small_config(GetParam(), 50));
}

// The observation normaliser is part of the checkpoint (and the reward scale of the config).
TEST_P(AgentTest, SaveLoadRoundTripWithObservationNormaliserAndRewardScale) {
  const std::string algo = GetParam();
  Config cfg = small_config(algo, 50);
  cfg.set(algo + ".normalize_obs", "true");
  cfg.set(algo + ".reward_scale", "0.1");
  expect_round_trip(algo, cfg);
}

// A policy file carries the normaliser: the restored agent acts the same; one without normaliser is refused.
TEST_P(AgentTest, PolicyFileCarriesTheObservationNormaliser) {
  const std::string algo = GetParam();
  Config cfg = small_config(algo, 50);
  cfg.set(algo + ".normalize_obs", "true");
  Runner run;
  auto a = make(algo, run.env->spec(), cfg, 7);
  run.run(*a, 120, [](const UpdateStats&) {});
  Archive policy;
  a->save_policy(policy);
  auto b = make(algo, run.env->spec(), cfg, 999);
  b->load_policy(policy);
  std::vector<float> x(1), y(1);
  a->act(run.obs, false, x);
  b->act(run.obs, false, y);
  EXPECT_EQ(x, y);
  auto plain = make(algo, run.env->spec(), small_config(algo, 50), 999);
  EXPECT_THROW(plain->load_policy(policy), CheckpointError);
  Archive plain_policy;
  plain->save_policy(plain_policy);
  EXPECT_THROW(b->load_policy(plain_policy), CheckpointError);
}

// The diagnostics (docs/algorithms.md, "Diagnostics") are reported by every update as shares in [0, 1].
TEST_P(AgentTest, UpdatesReportDiagnosticShares) {
  const std::string algo = GetParam();
  Runner run;
  auto a = make(algo, run.env->spec(), small_config(algo, 50), 5);
  int updates = 0;
  run.run(*a, 120, [&](const UpdateStats& s) {
    ++updates;
    for (const char* k : {"actor_sat", "actor_sat_l1", "critic_sat_l1", "mean_oob", "action_oob"}) {
      const double v = stat(s, k);
      EXPECT_TRUE(v >= 0.0 && v <= 1.0) << algo << " " << k << " = " << v;
    }
  });
  EXPECT_GT(updates, 0);
}

// Checkpoints written before the agents shared one key scheme (agent/actor_opt, agent/critic_opt,
// agent/env_steps instead of agent/opt/actor, agent/opt/critic, agent/steps) still load, whole
// (docs/algorithms.md, "Checkpoints").
TEST_P(AgentTest, LoadsCheckpointWithOldKeyNames) {
  const std::string algo = GetParam();
  const Config cfg = small_config(algo, 50);
  Runner run;
  auto a = make(algo, run.env->spec(), cfg, 7);
  run.run(*a, 120, [](const UpdateStats&) {});
  Archive now;
  a->save(now);
  const std::map<std::string, std::string> old_names = {{"agent/opt/actor", "agent/actor_opt"},
                                                        {"agent/opt/critic", "agent/critic_opt"},
                                                        {"agent/steps", "agent/env_steps"}};
  Archive old;
  for (const auto& k : now.keys()) {
    const auto it = old_names.find(k);
    old.put_bytes(it == old_names.end() ? k : it->second, now.get_bytes(k));
  }
  for (const auto& [k, o] : old_names) ASSERT_TRUE(old.has(o) && !old.has(k)) << k;
  auto b = make(algo, run.env->spec(), cfg, 999);
  b->load(old);
  Archive resaved;
  b->save(resaved);
  EXPECT_EQ(resaved.get<int64_t>("agent/steps"), 120);
  std::vector<float> x(1), y(1);
  std::vector<double> sa, sb;
  for (int i = 0; i < 3; ++i) {  // later updates depend on the Adam moments loaded from the old keys
    a->act(run.obs, true, x);
    b->act(run.obs, true, y);
    EXPECT_EQ(x, y);
    sa.push_back(stat(a->update(), "actor_loss"));
    sb.push_back(stat(b->update(), "actor_loss"));
  }
  EXPECT_EQ(sa, sb);
}

TEST_P(AgentTest, PendulumSmokeRunFiniteLossesAndFallingTdError) {
  const std::string algo = GetParam();
  Runner run;
  auto a = make(algo, run.env->spec(), small_config(algo, 300), 1);
  std::vector<double> td;
  bool finite = true;
  run.run(*a, 2500, [&](const UpdateStats& s) {
    for (const auto& [k, v] : s.values) finite = finite && std::isfinite(v);
    td.push_back(stat(s, "d_abs"));
  });
  ASSERT_TRUE(finite);
  ASSERT_GT(td.size(), 400u);
  double first = 0, last = 0;
  for (size_t i = 0; i < 200; ++i) {
    first += td[i] / 200;
    last += td[td.size() - 1 - i] / 200;
  }
  // The critic learns: the TD estimate's magnitude falls (it starts at ~|sum of rewards| with V ~ 0).
  EXPECT_LT(last, 0.6 * first) << algo << ": first " << first << " last " << last;
}

TEST_P(AgentTest, EvaluationActionIsDeterministicAndLeavesStateAlone) {
  const std::string algo = GetParam();
  Runner run;
  auto a = make(algo, run.env->spec(), small_config(algo, 1000000), 3);
  run.run(*a, 30, [](const UpdateStats&) {});
  Archive before;
  a->save(before);
  std::vector<float> x(1), y(1), e1(1), e2(1);
  a->act(run.obs, false, x);
  a->act(run.obs, false, y);
  EXPECT_EQ(x, y);
  a->act(run.obs, true, e1);  // after two evaluation actions ...
  a->load(before);
  a->act(run.obs, true, e2);  // ... the exploration stream is where it was
  EXPECT_EQ(e1, e2);
  EXPECT_NE(x, e1);
}

INSTANTIATE_TEST_SUITE_P(AcerFamily, AgentTest,
                         ::testing::Values("acer", "acer-n", "acerac", "acerac2020", "susacer"),
                         [](const auto& param_info) {
                           std::string s = param_info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

TEST(Susacer, SustainsAtFirstAndStdFollowsSchedule) {
  Runner run;
  Config cfg = small_config("susacer", 1000000);
  cfg.set("susacer.e0", "4");
  cfg.set("susacer.t_e", "1000");
  auto a = make("susacer", run.env->spec(), cfg, 5);
  auto* s = dynamic_cast<SusacerAgent*>(a.get());
  ASSERT_TRUE(s);
  EXPECT_NEAR(s->behaviour_std(), 0.4 / 2.0, 1e-12);  // sigma / sqrt(E_0)
  std::vector<float> acts;
  run.run(
      *a, 300, [](const UpdateStats&) {}, &acts);
  int repeats = 0;
  for (size_t i = 1; i < 300; ++i) repeats += acts[i] == acts[i - 1];
  EXPECT_GT(repeats, 50);  // E starts at 4: many sustained steps early on
  EXPECT_NEAR(s->behaviour_std(), 0.4 / std::sqrt(4.0 - 3.0 * 0.3), 1e-9);
}

}  // namespace

// ---- MuJoCo options of the shared core: reward scale, observation normaliser, saturation diagnostics

namespace {
EnvSpec box_spec(int obs_dim, int act_dim) {
  EnvSpec spec;
  spec.id = "Box";
  spec.observation = Box::uniform(obs_dim, -INFINITY, INFINITY);
  spec.action = Box::uniform(act_dim, -1.0f, 1.0f);
  spec.max_episode_steps = 1000;
  return spec;
}
void push_steps(AcerCore& core, int steps, const std::function<float(int, int)>& obs_of, float reward) {
  std::vector<float> obs(static_cast<size_t>(core.obs_dim)), next(obs.size()), action(core.act_dim, 0.5f);
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < core.obs_dim; ++i) {
      obs[static_cast<size_t>(i)] = obs_of(t, i);
      next[static_cast<size_t>(i)] = obs_of(t + 1, i);
    }
    core.push(Transition{obs, action, reward, false, t == steps - 1, next});
  }
}
}  // namespace

TEST(CoreOptions, RewardScaleMultipliesEverySampledReward) {
  const EnvSpec spec = box_spec(3, 2);
  Config cfg;
  cfg.set("acer-n.reward_scale", "0.25");
  const auto cc = CommonConfig::from(cfg, "acer-n", CommonConfig{}, spec);
  EXPECT_EQ(cc.reward_scale, 0.25);
  AcerCore core(AgentContext{spec, cfg, 1}, "acer-n", cc, 0, 1);
  push_steps(
      core, 50, [](int t, int i) { return static_cast<float>(t + i); }, 2.0f);
  core.sample_windows(3);
  for (size_t k = 0; k < core.window.reward.size(); ++k)
    EXPECT_FLOAT_EQ(core.window.reward[k], core.window.mask[k] > 0 ? 0.5f : 0.0f) << k;
}

TEST(CoreOptions, NormaliserAppliesTheRunningStatisticsInActingAndInSampledWindows) {
  const EnvSpec spec = box_spec(2, 1);
  Config cfg;
  cfg.set("acer-n.normalize_obs", "true");
  cfg.set("acer-n.obs_clip", "3");
  const auto cc = CommonConfig::from(cfg, "acer-n", CommonConfig{}, spec);
  AcerCore core(AgentContext{spec, cfg, 1}, "acer-n", cc, 0, 1);
  // Dimension 0 ~ 100 + t (mean about 124.5 over 50 steps), dimension 1 alternates +-7.
  push_steps(
      core, 50, [](int t, int i) { return i == 0 ? 100.0f + t : (t % 2 ? 7.0f : -7.0f); }, 1.0f);
  double m0 = 0.0, v0 = 0.0;
  for (int t = 0; t < 50; ++t) m0 += (100.0 + t) / 50.0;
  for (int t = 0; t < 50; ++t) v0 += std::pow(100.0 + t - m0, 2) / 50.0;
  EXPECT_NEAR(core.obs_rms.mean[0], m0, 1e-3);  // the 1e-4 prior count moves it by ~1e-4 relative
  EXPECT_NEAR(core.obs_rms.var[0], v0, 1e-2 * v0);
  EXPECT_NEAR(core.obs_rms.mean[1], 0.0, 1e-3);
  // Acting: A(normalised s), which equals the actor evaluated on the normalised observation.
  const std::vector<float> s = {130.0f, 7.0f};
  std::vector<float> z(2), a(1), expect(1);
  core.obs_rms.normalize(s, 3.0, z);
  EXPECT_NEAR(z[0], (130.0 - m0) / std::sqrt(v0), 1e-2);
  core.actor_mean(s, a);
  {
    torch::NoGradGuard g;
    expect[0] = core.actor->forward(torch::tensor({z[0], z[1]}).view({1, 2}))[0][0].item<float>();
  }
  EXPECT_NEAR(a[0], expect[0], 1e-5);
  // Sampled windows: every valid position normalised (and clipped to +-3), padding left at zero.
  core.sample_windows(4);
  const auto& w = core.window;
  for (int b = 0; b < w.batch; ++b)
    for (int k = 0; k <= w.max_len; ++k)
      for (int i = 0; i < 2; ++i) {
        const float v = w.obs[static_cast<size_t>((b * (w.max_len + 1) + k) * 2 + i)];
        if (k <= w.length[static_cast<size_t>(b)])
          EXPECT_LE(std::abs(v), 3.0f);
        else
          EXPECT_EQ(v, 0.0f);
      }
}

TEST(CoreOptions, LargeObservationsSaturateTheActorAndNormalisingRemovesIt) {
  const EnvSpec spec = box_spec(17, 6);
  for (const bool normalise : {false, true}) {
    Config cfg;
    cfg.set("acerac.normalize_obs", normalise ? "true" : "false");
    const auto cc = CommonConfig::from(cfg, "acerac", CommonConfig{}, spec);
    AcerCore core(AgentContext{spec, cfg, 3}, "acerac", cc, 6, 6);
    Rng rng(11);
    // Velocities of +-10 as in MuJoCo's locomotion tasks.
    push_steps(
        core, 300, [&](int, int) { return static_cast<float>(10.0 * rng.normal()); }, 0.0f);
    std::vector<float> s(17), a(6), xi(6);
    Ar1Process noise(Ar1Spec{0.5, std::vector<double>(6, 0.4)});
    for (int t = 0; t < 200; ++t) {
      for (auto& v : s) v = static_cast<float>(10.0 * rng.normal());
      core.act_ar1(s, true, a, noise, xi);
    }
    core.sample_windows(2);
    UpdateStats st;
    core.add_diagnostics(st);
    const double sat = stat(st, "actor_sat_l1"), critic_sat = stat(st, "critic_sat_l1");
    if (!normalise) {
      // normc rows have unit norm: the pre-activation is ~ N(0, 10^2); P(|z| > 2) = 0.84.
      EXPECT_GT(sat, 0.7);
      EXPECT_GT(critic_sat, 0.6);
    } else {
      // ~ N(0, 1): P(|z| > 2) = 0.046.
      EXPECT_LT(sat, 0.12);
      EXPECT_LT(critic_sat, 0.15);
    }
    EXPECT_FALSE(std::isnan(stat(st, "mean_oob")));
    UpdateStats again;
    core.add_diagnostics(again);  // the acting counts were reset
    EXPECT_EQ(stat(again, "actor_sat_l1"), 0.0);
  }
}

// ---- ACERAC's update on the flat-buffer engine against LibTorch autograd on acerac_losses

namespace {
struct GradientCase {
  int n;
  double alpha;
  bool compat_length, compat_shift;
};

// Random trajectories of 5-dim observations with terminals and truncations every ~8 steps, so that windows mix
// full, cut, terminal and episode-start ones. At each step `behave(mean, action, rng)` gets the current actor's
// mean A(s_t), writes the action and fills core.behaviour, the behaviour data of a slightly older policy (ratios
// of order 1, so every term of the gradients is exercised).
using Behave = std::function<void(const std::vector<float>&, std::vector<float>&, Rng&)>;
void push_trajectories(AcerCore& core, int steps, uint64_t seed, const Behave& behave) {
  Rng rng(seed);
  const auto od = static_cast<size_t>(core.obs_dim), ad = static_cast<size_t>(core.act_dim);
  std::vector<float> obs(od), next(od), action(ad), mean(ad);
  auto draw = [&rng](std::vector<float>& v, double scale) {
    for (auto& x : v) x = static_cast<float>(scale * rng.normal());
  };
  draw(obs, 2.0);
  for (int t = 0; t < steps; ++t) {
    core.actor_mean(obs, mean);
    behave(mean, action, rng);
    draw(next, 2.0);
    const bool terminated = rng.bernoulli(0.06), truncated = !terminated && rng.bernoulli(0.06);
    core.push(Transition{obs, action, rng.normal(), terminated, terminated || truncated, next});
    if (terminated || truncated)
      draw(obs, 2.0);
    else
      obs = next;
  }
}

// ACERAC's behaviour data: the older policy's mean (A(s_t) plus a small offset); action = that + N(0, 0.4^2).
void push_random_steps(AcerCore& core, int steps, uint64_t seed) {
  push_trajectories(core, steps, seed,
                    [&core](const std::vector<float>& mean, std::vector<float>& action, Rng& rng) {
                      for (size_t i = 0; i < mean.size(); ++i) {
                        core.behaviour[i] = mean[i] + static_cast<float>(0.05 * rng.normal());
                        action[i] = core.behaviour[i] + static_cast<float>(0.4 * rng.normal());
                      }
                    });
}

// d loss / d params by autograd, flattened in the networks' parameter order (the engine's layout).
torch::Tensor flat_grad(const torch::Tensor& loss, const std::vector<torch::Tensor>& params) {
  std::vector<torch::Tensor> v;
  for (const auto& t : torch::autograd::grad({loss}, params, {}, true)) v.push_back(t.reshape(-1));
  return torch::cat(v);
}

void expect_same_gradient(const torch::Tensor& ref, const std::vector<float>& mine, const char* what) {
  ASSERT_EQ(ref.numel(), static_cast<int64_t>(mine.size())) << what;
  const double scale = ref.abs().max().item<double>();
  EXPECT_GT(scale, 1e-6) << what;
  double worst = 0.0;
  for (size_t i = 0; i < mine.size(); ++i)
    worst = std::max(worst, std::abs(ref[static_cast<int64_t>(i)].item<double>() - mine[i]));
  EXPECT_LT(worst / scale, 2e-5) << what << ": worst |difference| " << worst << " of max |gradient| "
                                 << scale;
}

// The engine's losses and ratio / d statistics against the LibTorch reference's.
void expect_same_stats(const LossStats& got, const Losses& ref) {
  const double tol = 1e-4;
  EXPECT_NEAR(got.actor_loss, ref.actor.item<double>(), tol * (1 + std::abs(got.actor_loss)));
  EXPECT_NEAR(got.critic_loss, ref.critic.item<double>(), tol * (1 + std::abs(got.critic_loss)));
  EXPECT_NEAR(got.rho_mean, ref.rho.mean().item<double>(), tol);
  EXPECT_NEAR(got.rho_max, ref.rho.max().item<double>(), tol);
  EXPECT_NEAR(got.d_mean, ref.d.mean().item<double>(), tol * (1 + std::abs(got.d_mean)));
  EXPECT_NEAR(got.d_abs, ref.d.abs().mean().item<double>(), tol * (1 + got.d_abs));
}
}  // namespace

TEST(Gradients, AceracEngineGradientsEqualAutogradOfTheLibTorchLosses) {
  const EnvSpec spec = box_spec(5, 3);
  for (const GradientCase gc : {GradientCase{2, 0.5, false, false}, GradientCase{1, 0.5, false, false},
                                GradientCase{4, 0.8, false, false}, GradientCase{3, 0.3, true, true},
                                GradientCase{6, 0.0, true, false}}) {
    SCOPED_TRACE("n = " + std::to_string(gc.n) + ", alpha = " + std::to_string(gc.alpha) +
                 (gc.compat_length ? ", compat_length_scaling" : "") +
                 (gc.compat_shift ? ", compat_reward_discount_shift" : ""));
    CommonConfig cc;
    cc.batch_size = 64;
    cc.actor_hidden = {16, 8};
    cc.critic_hidden = {12, 6};
    cc.memory_size = 1000;
    cc.beta = 0.3;
    AcerCore core(AgentContext{spec, Config{}, 7}, "acerac", cc, 3, 3);
    {
      // Larger actor weights put some means outside [-1, 1], so the bound penalty's gradient is exercised.
      torch::NoGradGuard g;
      for (float& x : core.actor_params.values()) x *= 3.0f;
    }
    push_random_steps(core, 400, 11);
    const AceracParams p{gc.alpha, 0.95, 1.5, cc.beta, gc.compat_length, gc.compat_shift};
    const auto& w = core.sample_window_batch(gc.n);
    int cut = 0, starts = 0, terminal = 0;
    for (int b = 0; b < w.batch; ++b) {
      cut += w.length[static_cast<size_t>(b)] < gc.n;
      starts += w.has_prev[static_cast<size_t>(b)] == 0.0f;
      terminal += w.terminal[static_cast<size_t>(b)] > 0.0f;
    }
    if (gc.n > 1) {
      EXPECT_GT(cut, 0);
    }
    EXPECT_GT(starts, 0);
    EXPECT_GT(terminal, 0);

    // The engine.
    AceracScratch scratch;
    std::vector<float> ga(core.actor_params.size(), 1.0f), gcr(core.critic_params.size(), 1.0f);
    const std::vector<float> sd(3, static_cast<float>(cc.std));
    const auto got = acerac_gradients(
        w, {core.actor_net, core.actor_params.data(), core.critic_net, core.critic_params.data()}, sd, p,
        scratch, ga, gcr);
    int outside = 0;
    for (int b = 0; b < w.batch; ++b)
      for (int i = 0; i < 3; ++i)
        outside += std::abs(scratch.actor.output.back()[static_cast<size_t>(b * (gc.n + 1) * 3 + i)]) > 1.0f;
    EXPECT_GT(outside, 0);

    // LibTorch autograd on the reference losses, over the same memory.
    const auto l = acerac_losses(window_tensors(w, 5, 3, 3), *core.actor, *core.critic, core.std_t, p);
    expect_same_gradient(flat_grad(l.actor, core.actor->parameters()), ga, "actor gradient");
    expect_same_gradient(flat_grad(l.critic, core.critic->parameters()), gcr, "critic gradient");
    expect_same_stats(got, l);
    const double tol = 1e-4;
    EXPECT_GT(got.rho_mean, 0.2);
    {
      torch::NoGradGuard no_grad;  // the penalty's value: Alg. 1 line 9's L(s_j), or the compat window mean
      const auto A = core.actor->forward(window_tensors(w, 5, 3, 3).obs);
      const auto wt = window_tensors(w, 5, 3, 3);
      const auto penalty = gc.compat_length
                               ? ((bound_penalty(A.narrow(1, 0, gc.n), p.beta) * wt.mask).sum(1) /
                                  wt.length.to(torch::kFloat32))
                                     .mean()
                               : bound_penalty(A.select(1, 0), p.beta).mean();
      EXPECT_NEAR(got.bound_penalty, penalty.item<double>(), tol * (1 + got.bound_penalty));
      EXPECT_GT(got.bound_penalty, 0.0);
    }  // the ratios are of order 1, so every term of the gradients is exercised
  }
}

// ---- ACER's, ACER-n's and SusACER's updates on the engine against LibTorch autograd on their losses

namespace {
// Random trajectories (as push_random_steps) with the behaviour data of a slightly older Gaussian policy:
// ACER and ACER-n store ln pi_old(a_t); SusACER ln pi_env, ln pi_a and the step kind (chosen, sustained, forced) of a
// policy whose decision probability was p_old.
void push_white_steps(AcerCore& core, int steps, uint64_t seed, bool susacer, double std, double p_old) {
  push_trajectories(core, steps, seed,
                    [&](const std::vector<float>& mean, std::vector<float>& action, Rng& rng) {
                      double logp_old = 0.0;
                      for (size_t i = 0; i < mean.size(); ++i) {
                        const double m_old = mean[i] + 0.05 * rng.normal();
                        action[i] = static_cast<float>(m_old + std * rng.normal());
                        logp_old += ln_normal(action[i], m_old, std);
                      }
                      if (!susacer) {
                        core.behaviour[0] = static_cast<float>(logp_old);
                        return;
                      }
                      const int kind = static_cast<int>(rng.below(3));  // 0 chosen, 1 sustained, 2 forced
                      core.behaviour[kLogPiA] = static_cast<float>(logp_old);
                      core.behaviour[kLogPiEnv] = static_cast<float>(kind == 1   ? std::log(1.0 - p_old)
                                                                     : kind == 0 ? std::log(p_old) + logp_old
                                                                                 : logp_old);
                      core.behaviour[kKind] = static_cast<float>(kind);
                    });
}
}  // namespace

TEST(Gradients, AcerAcerNAndSusacerEngineGradientsEqualAutogradOfTheLibTorchLosses) {
  const EnvSpec spec = box_spec(5, 3);
  for (const std::string name : {"acer-n", "susacer", "acer"})
    for (const int n : {1, 4, 7}) {
      SCOPED_TRACE(name + ", n = " + std::to_string(n));
      const bool susacer = name == "susacer", acer = name == "acer";
      CommonConfig cc;
      cc.batch_size = 64;
      cc.actor_hidden = {16, 8};
      cc.critic_hidden = {12, 6};
      cc.memory_size = 1000;
      cc.beta = 0.3;
      AcerCore core(AgentContext{spec, Config{}, 5}, name, cc, 0, susacer ? kSusBehaviourDim : 1);
      {
        torch::NoGradGuard g;  // some means outside [-1, 1]: the bound penalty's gradient is exercised
        for (float& x : core.actor_params.values()) x *= 3.0f;
      }
      const double sd = 0.35;
      push_white_steps(core, 400, 13, susacer, sd, 0.5);
      if (acer) {  // ACER's windows: a length per window (here 1..n), padded to the longest
        std::vector<int32_t> lengths(static_cast<size_t>(cc.batch_size));
        Rng lr(3);
        for (auto& l : lengths) l = 1 + static_cast<int32_t>(lr.below(static_cast<uint64_t>(n)));
        WindowRequest req;
        req.batch = static_cast<int>(cc.batch_size);
        req.max_len = n;
        req.lengths = lengths;
        core.replay->sample_windows(req, core.replay_rng, core.window);
        core.transform_window();
      } else {
        core.sample_window_batch(n, /*flagged_starts=*/false);
      }
      const auto& w = core.window;
      WhiteWindowScratch scratch;
      std::vector<float> ga(core.actor_params.size(), 1.0f), gc(core.critic_params.size(), 1.0f);
      LossStats got;
      Losses ref;
      const auto sd_t = torch::full({3}, sd, torch::kFloat32);
      const auto wt = window_tensors(w, 5, 3, susacer ? kSusBehaviourDim : 1);
      if (acer) {
        got = acer_gradients(w, core.dense_nets(), sd, 0.95, 2.5, cc.beta, scratch, ga, gc);
        ref = acer_losses(wt, *core.actor, *core.critic, sd_t, 0.95, 2.5, cc.beta);
      } else if (susacer) {
        const SusacerParams p{.gamma = 0.95, .b = 2.5, .beta = cc.beta, .p = 0.4, .log_weight = -0.2};
        got = susacer_gradients(w, core.dense_nets(), sd, p, scratch, ga, gc);
        ref = susacer_losses(wt, *core.actor, *core.critic, sd_t, p);
      } else {
        got = acer_n_gradients(w, core.dense_nets(), sd, 0.95, 2.5, cc.beta, scratch, ga, gc);
        ref = acer_n_losses(wt, *core.actor, *core.critic, sd_t, 0.95, 2.5, cc.beta);
      }
      expect_same_gradient(flat_grad(ref.actor, core.actor->parameters()), ga, "actor gradient");
      expect_same_gradient(flat_grad(ref.critic, core.critic->parameters()), gc, "critic gradient");
      expect_same_stats(got, ref);
      EXPECT_GT(got.rho_mean, 0.1);  // ratios of order 1: the advantage terms are exercised
      EXPECT_GT(got.bound_penalty, 0.0);
      int cut = 0;
      for (int b = 0; b < w.batch; ++b) cut += w.length[static_cast<size_t>(b)] < n;
      if (n > 1) {
        EXPECT_GT(cut, 0);  // windows cut at episode ends: the m > L repetition is exercised
      }
    }
}
