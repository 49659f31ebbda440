// Shared baseline math: tanh-Gaussian density, Gaussian density, GAE, the PPO clipped loss, Polyak averaging,
// deterministic initialisation, the observation normaliser and the OU process in physical time.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "finerl/algo/baseline_common.hpp"
#include "finerl/algo/ppo.hpp"
#include "finerl/algo/ppo_agent.hpp"
#include "finerl/explore/ou_noise.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/optim.hpp"

namespace finerl {
namespace {

using baseline::gaussian_log_prob;
using baseline::tanh_gaussian_log_prob;

TEST(TanhGaussian, LogProbMatchesClosedForm) {
  // a = tanh(u), u ~ N(m, s^2): p(a) = N(atanh a; m, s) / (1 - a^2), per dimension, product over dimensions.
  const std::vector<double> m = {0.3, -1.2}, s = {0.5, 2.0};
  const std::vector<double> u = {0.9, -4.5};  // -4.5: 1 - tanh^2 ~ 5e-4, the naive form loses digits in float
  double want = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double z = (u[i] - m[i]) / s[i];
    const double a = std::tanh(u[i]);
    want += -0.5 * z * z - std::log(s[i]) - 0.5 * std::log(2 * M_PI) - std::log(1 - a * a);
  }
  const auto U = torch::tensor({u[0], u[1]}, torch::kFloat64).unsqueeze(0);
  const auto M = torch::tensor({m[0], m[1]}, torch::kFloat64).unsqueeze(0);
  const auto L = torch::tensor({std::log(s[0]), std::log(s[1])}, torch::kFloat64).unsqueeze(0);
  EXPECT_NEAR(tanh_gaussian_log_prob(U, M, L).item<double>(), want, 1e-10);
  // Large |u| stays finite in float (the naive ln(1 - tanh^2) gives -inf at u = 12).
  const auto big =
      tanh_gaussian_log_prob(torch::full({1, 1}, 12.0f), torch::zeros({1, 1}), torch::zeros({1, 1}));
  EXPECT_TRUE(std::isfinite(big.item<double>()));
}

TEST(TanhGaussian, DensityIntegratesToOneAndMatchesMonteCarlo) {
  // 1-d: integrate exp(ln pi(a)) over a in (-1, 1) on a fine grid (in u, da = (1 - a^2) du) and compare the
  // MC mean of sampled actions with the quadrature mean.
  const double m = 0.4, log_s = std::log(0.8);
  const int n = 20001;
  const auto u = torch::linspace(-8.0, 8.0, n, torch::kFloat64).unsqueeze(1);
  const auto lp = tanh_gaussian_log_prob(u, torch::full({n, 1}, m, torch::kFloat64),
                                         torch::full({n, 1}, log_s, torch::kFloat64));
  const auto a = torch::tanh(u.squeeze(1));
  const auto da_du = 1.0 - a.pow(2);
  const double du = 16.0 / (n - 1);
  const double mass = (lp.exp() * da_du).sum().item<double>() * du;
  const double mean_quad = (lp.exp() * da_du * a).sum().item<double>() * du;
  EXPECT_NEAR(mass, 1.0, 1e-6);

  at::Generator gen = nn::make_generator(7);
  const int N = 200000;
  const auto s = baseline::tanh_gaussian_sample(torch::full({N, 1}, m, torch::kFloat64),
                                                torch::full({N, 1}, log_s, torch::kFloat64), gen);
  const double mc = s.action.mean().item<double>();
  const double se = s.action.std().item<double>() / std::sqrt(N);
  EXPECT_NEAR(mc, mean_quad, 5 * se);
  // The sample's log-prob is the density at its own pre-tanh value.
  EXPECT_NEAR((s.log_prob - tanh_gaussian_log_prob(s.pre_tanh, torch::full({N, 1}, m, torch::kFloat64),
                                                   torch::full({N, 1}, log_s, torch::kFloat64)))
                  .abs()
                  .max()
                  .item<double>(),
              0.0, 1e-12);
  EXPECT_TRUE((s.action.abs() < 1.0).all().item<bool>());
}

TEST(Gaussian, LogProbAndEntropy) {
  const auto x = torch::tensor({{1.0, 2.0}}, torch::kFloat64);
  const auto mu = torch::tensor({{0.5, 3.0}}, torch::kFloat64);
  const auto ls = torch::tensor({{0.0, std::log(2.0)}}, torch::kFloat64);
  const double want =
      -0.5 * 0.25 - 0.5 * std::log(2 * M_PI) + (-0.5 * 0.25 - std::log(2.0) - 0.5 * std::log(2 * M_PI));
  EXPECT_NEAR(gaussian_log_prob(x, mu, ls).item<double>(), want, 1e-12);
  const double h = 0.5 * std::log(2 * M_PI * M_E) * 2 + std::log(2.0);
  EXPECT_NEAR(baseline::gaussian_entropy(ls).item<double>(), h, 1e-12);
}

TEST(Gae, HandComputedWithTruncationAndTerminal) {
  // Steps 0,1 form an episode cut by the time limit after step 1 (bootstrap from V(final obs) =
  // next_value[1]); steps 2,3 form an episode ending in a true terminal at step 3; step 4 is the rollout's
  // last step (bootstrap).
  const double g = 0.9, l = 0.8;
  const std::vector<float> r = {1, 2, 3, 4, 5}, v = {0.5f, 1.0f, 1.5f, 2.0f, 2.5f};
  const std::vector<float> vn = {1.0f, 7.0f, 2.0f, 99.0f, 3.0f};  // next_value[3] must be ignored (terminal)
  const std::vector<uint8_t> term = {0, 0, 0, 1, 0}, end = {0, 1, 0, 1, 0};
  std::vector<float> adv(5);
  compute_gae(r, v, vn, term, end, g, l, adv);
  const double d0 = 1 + g * 1.0 - 0.5, d1 = 2 + g * 7.0 - 1.0;
  const double d2 = 3 + g * 2.0 - 1.5, d3 = 4 - 2.0, d4 = 5 + g * 3.0 - 2.5;
  const double a1 = d1, a0 = d0 + g * l * a1, a3 = d3, a2 = d2 + g * l * a3, a4 = d4;
  EXPECT_NEAR(adv[0], a0, 1e-5);
  EXPECT_NEAR(adv[1], a1, 1e-5);
  EXPECT_NEAR(adv[2], a2, 1e-5);
  EXPECT_NEAR(adv[3], a3, 1e-5);
  EXPECT_NEAR(adv[4], a4, 1e-5);
  // lambda = 1, gamma = 1 without ends: advantage = discounted return to the bootstrap minus V.
  std::vector<float> adv1(3);
  const std::vector<float> r3 = {1, 1, 1}, v3 = {0, 0, 0}, vn3 = {0, 0, 10};
  const std::vector<uint8_t> z = {0, 0, 0};
  compute_gae(r3, v3, vn3, z, z, 1.0, 1.0, adv1);
  EXPECT_NEAR(adv1[0], 13.0, 1e-5);
}

TEST(PpoLoss, ClippedObjectiveTinyCase) {
  // ratios e^{0.5}=1.65 (A > 0: clipped to 1.2), e^{-0.5}=0.61 (A > 0: unclipped, min picks 0.61 A),
  // e^{0.1}=1.105 (A < 0: unclipped), e^{-0.7}=0.497 (A < 0: min(0.497 A, 0.8 A) = 0.8 A, clipped).
  const auto lp_old = torch::zeros({4}, torch::kFloat64);
  const auto lp = torch::tensor({0.5, -0.5, 0.1, -0.7}, torch::kFloat64);
  const auto adv = torch::tensor({2.0, 1.0, -1.0, -3.0}, torch::kFloat64);
  const auto v = torch::tensor({1.0, 5.0, 0.0, 0.0}, torch::kFloat64);
  const auto v_old = torch::tensor({0.0, 0.0, 0.0, 0.0}, torch::kFloat64);
  const auto ret = torch::tensor({3.0, 0.0, 1.0, 0.0}, torch::kFloat64);
  const auto l = ppo_loss(lp, lp_old, adv, v, v_old, ret, 0.2, 2.0);
  const double terms = 1.2 * 2.0 + std::exp(-0.5) * 1.0 + std::exp(0.1) * -1.0 + 0.8 * -3.0;
  EXPECT_NEAR(l.policy.item<double>(), -terms / 4, 1e-12);
  // Value: sample 0: v=1 unclipped (|1-0| <= 2): (1-3)^2 = 4; sample 1: v=5 clipped to 2: max(25, 4) = 25;
  // samples 2, 3: 1 and 0.
  EXPECT_NEAR(l.value.item<double>(), 0.5 * (4 + 25 + 1 + 0) / 4, 1e-12);
  EXPECT_NEAR(l.clip_frac.item<double>(), 0.75, 1e-12);  // |r - 1| > 0.2 for 3 of 4
  double kl = 0;
  for (double x : {0.5, -0.5, 0.1, -0.7}) kl += (std::exp(x) - 1) - x;
  EXPECT_NEAR(l.approx_kl.item<double>(), kl / 4, 1e-12);
  // Without value clipping: plain 1/2 MSE.
  EXPECT_NEAR(ppo_loss(lp, lp_old, adv, v, v_old, ret, 0.2, 0.0).value.item<double>(), 0.5 * (4 + 25 + 1) / 4,
              1e-12);
  // Gradient of the clipped branch is zero: the first sample's ratio is clipped, so d loss / d lp[0] = 0.
  auto lpg = lp.clone().requires_grad_(true);
  ppo_loss(lpg, lp_old, adv, v, v_old, ret, 0.2, 2.0).policy.backward();
  EXPECT_EQ(lpg.grad()[0].item<double>(), 0.0);
  EXPECT_NEAR(lpg.grad()[1].item<double>(), -std::exp(-0.5) * 1.0 / 4, 1e-12);
}

TEST(TwinQ, PolyakAndNegativeHead) {
  at::Generator gen = nn::make_generator(3);
  baseline::TwinQSpec spec{3, 2, {8, 8}, nn::Activation::ReLU, nn::Init::TorchDefault, false};
  baseline::TwinQ a(spec, gen), b(spec, gen);
  std::vector<torch::Tensor> before;
  for (const auto& p : b->parameters()) before.push_back(p.detach().clone());
  nn::polyak_update(*b, *a, 0.25);
  const auto pa = a->parameters(), pb = b->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i)
    EXPECT_LT((pb[i] - (0.75 * before[i] + 0.25 * pa[i])).abs().max().item<double>(), 1e-6);
  spec.negative = true;
  baseline::TwinQ neg(spec, gen);
  const auto [q1, q2] = neg->forward(torch::randn({64, 3}) * 10, torch::randn({64, 2}));
  EXPECT_TRUE((q1 <= 0).all().item<bool>());
  EXPECT_TRUE((q2 <= 0).all().item<bool>());
}

TEST(Init, DeterministicFromAgentGenerator) {
  nn::MlpSpec s;
  s.in = 4;
  s.hidden = {16};
  s.out = 2;
  s.init = nn::Init::TorchDefault;
  at::Generator g1 = nn::make_generator(11), g2 = nn::make_generator(11);
  torch::manual_seed(1);
  auto m1 = nn::Mlp(s, g1);
  torch::manual_seed(2);  // the global generator must not matter
  auto m2 = nn::Mlp(s, g2);
  const auto p1 = m1->parameters(), p2 = m2->parameters();
  for (size_t i = 0; i < p1.size(); ++i) EXPECT_TRUE(torch::equal(p1[i], p2[i]));
  // Torch-default bound 1/sqrt(in); normc rows have norm = gain.
  EXPECT_LE(p1[0].abs().max().item<double>(), 0.5 + 1e-7);
  s.init = nn::Init::Normc;
  s.head_gain = 0.01;
  auto m3 = nn::Mlp(s, g1);
  const auto p3 = m3->parameters();
  EXPECT_NEAR(p3[0].pow(2).sum(1).sqrt().mean().item<double>(), 1.0, 1e-5);
  EXPECT_NEAR(p3[2].pow(2).sum(1).sqrt().mean().item<double>(), 0.01, 1e-7);
  // Building a network leaves torch's global random stream where it was.
  torch::manual_seed(3);
  const auto want = torch::rand({4});
  torch::manual_seed(3);
  nn::Mlp m4(s, g1);
  EXPECT_TRUE(torch::equal(torch::rand({4}), want));
}

TEST(RunningMeanStd, MatchesBatchStatistics) {
  RunningMeanStd r(2);
  Rng rng(5);
  std::vector<double> xs;
  for (int i = 0; i < 5000; ++i) {
    const float x[2] = {static_cast<float>(rng.normal(3.0, 2.0)), static_cast<float>(rng.uniform(-1, 1))};
    r.update(x);
    xs.push_back(x[0]);
  }
  const double mean = std::accumulate(xs.begin(), xs.end(), 0.0) / xs.size();
  double var = 0;
  for (double x : xs) var += (x - mean) * (x - mean);
  var /= xs.size();
  EXPECT_NEAR(r.mean[0], mean, 1e-6);
  EXPECT_NEAR(r.var[0], var, 1e-3);
  float out[2];
  const float q[2] = {static_cast<float>(mean), 1000.0f};
  r.normalize(q, 10.0, out);
  EXPECT_NEAR(out[0], 0.0, 1e-5);
  EXPECT_EQ(out[1], 10.0f);  // clipped
}

// OU in physical time: from x = 0, after T = 2 s (theta T = 15) the law is N(0, sigma^2 / (2 theta)) up to
// e^-30; sampled over many independent chains the variance must match whatever dt is.
double ou_variance_after(double dt, bool euler, double seconds, int chains, double* lag_corr) {
  OuSpec spec{1, 7.5, 1.5, dt, euler};
  OuNoise ou(spec);
  Rng rng(Rng::derive(42, "ou-test"));
  const int steps = static_cast<int>(std::lround(seconds / dt));
  const int lag = static_cast<int>(std::lround(0.1 / dt));  // 0.1 s
  double sum2 = 0, sum_lag = 0;
  for (int c = 0; c < chains; ++c) {
    ou.reset(rng);
    double x_lag = 0;
    for (int k = 0; k < steps; ++k) {
      ou.step(rng);
      if (k == steps - 1 - lag) x_lag = ou.value()[0];
    }
    const double x = ou.value()[0];
    sum2 += x * x;
    sum_lag += x * x_lag;
  }
  *lag_corr = sum_lag / sum2;
  return sum2 / chains;
}

TEST(OuNoise, StationaryVarianceAndCorrelationInPhysicalTime) {
  const double want = 1.5 * 1.5 / (2 * 7.5);  // 0.15
  const int chains = 20000;
  const double tol = 5.0 * want * std::sqrt(2.0 / chains);  // 5 standard errors of a variance estimate
  for (double dt : {0.05, 0.005}) {
    double corr = 0;
    const double v = ou_variance_after(dt, false, 2.0, chains, &corr);
    EXPECT_NEAR(v, want, tol) << "dt = " << dt;
    EXPECT_NEAR(corr, std::exp(-7.5 * 0.1), 0.03) << "dt = " << dt;  // e^{-theta tau}, tau = 0.1 s
  }
  // The Euler step (CDAU code) has stationary variance sigma^2 / (2 theta - theta^2 dt): 23% too large at
  // 0.05 s, so the variance test above would catch it.
  double corr = 0;
  const double ve = ou_variance_after(0.05, true, 2.0, chains, &corr);
  EXPECT_NEAR(ve, 1.5 * 1.5 / (2 * 7.5 - 7.5 * 7.5 * 0.05), tol);
  EXPECT_GT(std::abs(ve - want), 3 * tol);
}

TEST(OuNoise, ResetDrawsStationaryAndSaveLoadResumes) {
  OuNoise a(OuSpec{3, 7.5, 1.5, 0.01, false}), b(OuSpec{3, 7.5, 1.5, 0.01, false});
  Rng ra(1);
  a.reset(ra);
  for (int k = 0; k < 10; ++k) a.step(ra);
  Archive ar;
  a.save(ar, "ou");
  Rng rb = ra;
  b.load(Archive::deserialize(ar.serialize()), "ou");
  for (int k = 0; k < 5; ++k) {
    const auto xa = a.step(ra);
    const auto xb = b.step(rb);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(xa[i], xb[i]);
  }
  OuNoise c(OuSpec{2, 7.5, 1.5, 0.01, false});
  EXPECT_THROW(c.load(ar, "ou"), CheckpointError);
  EXPECT_THROW(OuNoise(OuSpec{1, -1.0, 1.0, 0.01, false}), ConfigError);
  EXPECT_THROW(OuNoise(OuSpec{1, 7.5, 1.0, 0.3, true}), ConfigError);  // Euler diverges for theta dt >= 2
}

}  // namespace
}  // namespace finerl
