// Exploration processes (white Gaussian, AR(1), sustain) and the AR(1) sequence densities.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/explore/ar1.hpp"
#include "finerl/explore/density.hpp"
#include "finerl/explore/gaussian.hpp"
#include "finerl/explore/sustain.hpp"

using namespace finerl;

namespace {

// ---- densities
// --------------------------------------------------------------------------------------------------

TEST(Ar1Density, FactorisedEqualsDenseReference) {
  Rng rng(7);
  const std::vector<double> std = {0.4, 1.3};
  for (double alpha : {0.0, 0.3, 0.5, 0.8, 0.9, 0.95}) {
    for (int L : {1, 2, 3, 5, 10, 20, 40}) {
      for (bool cond : {false, true}) {
        std::vector<double> xi(static_cast<size_t>(L) * 2), prev;
        for (auto& x : xi) x = rng.normal(0.0, 0.7);
        if (cond) prev = {rng.normal(), rng.normal()};
        const double fast = ar1_sequence_log_density(xi, L, alpha, std, prev);
        const double dense = ar1_sequence_log_density_dense(xi, L, alpha, std, prev);
        EXPECT_NEAR(fast, dense, 1e-5 * std::abs(dense))
            << "alpha " << alpha << " L " << L << " cond " << cond;
      }
    }
  }
}

TEST(Ar1Density, TwoStepEpisodeStartAndWhiteNoiseCasesMatchHandComputation) {
  // L = 2, dim 1, alpha 0.5, std 1, episode start: ln N(x0; 0, 1) + ln N(x1; 0.5 x0, 0.75).
  const std::vector<double> xi = {1.0, 0.0}, s = {1.0};
  const double expect = (-0.5 * 1.0 - 0.5 * std::log(2 * M_PI)) +
                        (-0.5 * 0.25 / 0.75 - 0.5 * std::log(0.75) - 0.5 * std::log(2 * M_PI));
  EXPECT_NEAR(ar1_sequence_log_density(xi, 2, 0.5, s, {}), expect, 1e-12);
  // alpha = 0 reduces to white noise.
  const std::vector<double> x2 = {0.3, -0.2}, m = {0.0, 0.0}, s2 = {0.5, 0.5};
  EXPECT_NEAR(
      ar1_sequence_log_density(x2, 2, 0.0, std::vector<double>{0.5}, std::vector<double>{3.0}),
      gaussian_log_density(std::vector<double>{0.3}, std::vector<double>{0.0}, std::vector<double>{0.5}) +
          gaussian_log_density(std::vector<double>{-0.2}, std::vector<double>{0.0}, std::vector<double>{0.5}),
      1e-12);
  EXPECT_NEAR(gaussian_log_density(x2, m, s2), -0.5 * (0.36 + 0.16) - 2 * std::log(0.5) - std::log(2 * M_PI),
              1e-12);
}

TEST(Ar1Density, ConditionalDiffersFromUnconditional) {
  const std::vector<double> xi = {0.5, 0.4, 0.3}, s = {1.0}, prev = {0.6};
  EXPECT_GT(
      std::abs(ar1_sequence_log_density(xi, 3, 0.8, s, prev) - ar1_sequence_log_density(xi, 3, 0.8, s, {})),
      0.1);
}

// ---- AR(1) process: Monte-Carlo moments
// --------------------------------------------------------------------------- M independent chains; each
// statistic uses one value (or one pair) per chain, so the M terms are i.i.d. and the standard error of their
// mean is sqrt(Var(term) / M). Tolerance = 5 standard errors (two-sided false-failure probability ~ 6e-7 per
// check; the seed is fixed anyway, so the check is deterministic). Per-term variances:
//  * x^2 with x ~ N(0, s^2): Var = 2 s^4;
//  * x y / s^2 for a standard bivariate normal pair with correlation r: Var = 1 + r^2;
//  * ||xi_t - xi_{t-1}||^2 = sum_i v_i z_i^2 with v_i = 2 (1 - alpha) s_i^2: Var = sum_i 2 v_i^2.
struct Chains {
  std::vector<std::vector<double>> x;  // [M][T * dim]
};

Chains run_chains(double alpha, const std::vector<double>& std, int M, int T, uint64_t seed) {
  Ar1Process p({alpha, std});
  Rng rng(seed);
  Chains c;
  c.x.resize(static_cast<size_t>(M));
  std::vector<float> out(std.size());
  for (auto& chain : c.x) {
    p.reset();
    chain.reserve(static_cast<size_t>(T) * std.size());
    for (int t = 0; t < T; ++t) {
      p.sample(rng, out);
      for (float v : out) chain.push_back(v);
    }
  }
  return c;
}

TEST(Ar1Process, StationaryVarianceAutocorrelationAndIncrements) {
  const std::vector<double> std = {0.4, 1.5};
  const int M = 40000, T = 8, dim = 2;
  for (double alpha : {0.0, 0.5, 0.9}) {
    const Chains c = run_chains(alpha, std, M, T, 11);
    const auto at = [&](const std::vector<double>& ch, int t, int i) {
      return ch[static_cast<size_t>(t * dim + i)];
    };
    for (int i = 0; i < dim; ++i) {
      const double s2 = std[static_cast<size_t>(i)] * std[static_cast<size_t>(i)];
      // Stationary variance at the first step (xi_1 = eps_1) and at a later step.
      for (int t : {0, T - 1}) {
        double m = 0;
        for (const auto& ch : c.x) m += at(ch, t, i) * at(ch, t, i);
        m /= M;
        EXPECT_NEAR(m, s2, 5 * s2 * std::sqrt(2.0 / M)) << "alpha " << alpha << " t " << t << " dim " << i;
      }
      // Lag-k autocorrelation alpha^k.
      for (int k = 1; k <= 4; ++k) {
        double m = 0;
        for (const auto& ch : c.x) m += at(ch, 2, i) * at(ch, 2 + k, i) / s2;
        m /= M;
        const double r = std::pow(alpha, k);
        EXPECT_NEAR(m, r, 5 * std::sqrt((1 + r * r) / M)) << "alpha " << alpha << " lag " << k;
      }
    }
    // E ||xi_t - xi_{t-1}||^2 = 2 (1 - alpha) tr C.
    double m = 0, trc = 0, var = 0;
    for (double s : std) {
      trc += s * s;
      const double v = 2 * (1 - alpha) * s * s;
      var += 2 * v * v;
    }
    for (const auto& ch : c.x) {
      double d2 = 0;
      for (int i = 0; i < dim; ++i) d2 += std::pow(at(ch, 5, i) - at(ch, 4, i), 2);
      m += d2;
    }
    m /= M;
    EXPECT_NEAR(m, 2 * (1 - alpha) * trc, 5 * std::sqrt(var / M)) << "alpha " << alpha;
  }
}

TEST(Ar1Process, ResetRestartsFromFreshNoise) {
  Ar1Process p({0.9, {1.0}});
  Rng a(3), b(3);
  std::vector<float> x(1), y(1);
  p.sample(a, x);
  p.sample(a, x);
  EXPECT_TRUE(p.has_prev());
  p.reset();
  EXPECT_FALSE(p.has_prev());
  // After reset the sample is eps itself: equal to a fresh process fed the same normal.
  Rng c = a;
  p.sample(a, x);
  Ar1Process q({0.9, {1.0}});
  q.sample(c, y);
  EXPECT_EQ(x[0], y[0]);
}

TEST(Ar1Process, CheckpointRoundTripContinuesExactly) {
  Ar1Process p({0.7, {0.3, 0.6, 0.9}});
  Rng rng(5);
  std::vector<float> out(3);
  for (int i = 0; i < 17; ++i) p.sample(rng, out);
  Archive ar;
  p.save(ar, "explore/ar1");
  ar.put_rng("rng", rng);
  const Archive restored = Archive::deserialize(ar.serialize());
  std::vector<float> ref;
  for (int i = 0; i < 9; ++i) {
    p.sample(rng, out);
    ref.insert(ref.end(), out.begin(), out.end());
  }
  Ar1Process q({0.7, {0.3, 0.6, 0.9}});
  Rng rng2(0);
  q.load(restored, "explore/ar1");
  restored.get_rng("rng", rng2);
  std::vector<float> got;
  for (int i = 0; i < 9; ++i) {
    q.sample(rng2, out);
    got.insert(got.end(), out.begin(), out.end());
  }
  EXPECT_EQ(ref, got);
  Ar1Process wrong({0.7, {0.3}});
  EXPECT_THROW(wrong.load(restored, "explore/ar1"), CheckpointError);
}

TEST(Ar1Process, RejectsBadParameters) {
  EXPECT_THROW(Ar1Process({1.0, {1.0}}), ConfigError);
  EXPECT_THROW(Ar1Process({-0.1, {1.0}}), ConfigError);
  EXPECT_THROW(Ar1Process({0.5, {0.0}}), ConfigError);
  EXPECT_THROW(Ar1Process({0.5, {}}), ConfigError);
}

TEST(WhiteGaussian, MomentsAndIndependence) {
  WhiteGaussianNoise n({0.5});
  Rng rng(9);
  const int M = 40000;
  std::vector<float> x(1);
  double m2 = 0, lag = 0, prev = 0;
  for (int i = 0; i < M; ++i) {
    n.sample(rng, x);
    m2 += x[0] * x[0];
    lag += x[0] * prev / 0.25;
    prev = x[0];
  }
  EXPECT_NEAR(m2 / M, 0.25, 5 * 0.25 * std::sqrt(2.0 / M));
  EXPECT_NEAR(lag / M, 0.0, 5 * std::sqrt(1.0 / M));
}

// ---- sustain
// ----------------------------------------------------------------------------------------------------

TEST(SustainSchedule, Eq11Values) {
  const SustainSchedule s{4.0, 100.0};
  EXPECT_DOUBLE_EQ(s.expected_duration(0), 4.0);
  EXPECT_DOUBLE_EQ(s.expected_duration(50), 2.5);
  EXPECT_DOUBLE_EQ(s.expected_duration(100), 1.0);
  EXPECT_DOUBLE_EQ(s.expected_duration(1000), 1.0);
  EXPECT_DOUBLE_EQ(s.decision_prob(0), 0.25);
  EXPECT_DOUBLE_EQ(s.decision_prob(50), 0.4);
  const SustainSchedule paper{2.0, 3e5};  // Hopper (E_0 = 2, T_E = 3e5)
  EXPECT_DOUBLE_EQ(paper.expected_duration(150000), 1.5);
}

TEST(SustainProcess, NeverSustainedAtEpisodeStartAndCappedAtLmax) {
  SustainProcess p({8.0, 1e9}, 3);
  Rng rng(1);
  int max_run = 0;
  for (int ep = 0; ep < 200; ++ep) {
    p.reset();
    for (int t = 0; t < 30; ++t) {
      const auto d = p.step(0, rng);
      if (t == 0) {
        EXPECT_EQ(d.kind, SustainKind::Forced);
      }
      max_run = std::max(max_run, p.run_length());
      EXPECT_LE(p.run_length(), 3);
    }
  }
  EXPECT_EQ(max_run, 3);
}

TEST(SustainProcess, GeometricDurations) {
  // With p fixed (t = 0, E_0 = 4 => p = 0.25) and L_max large, action durations are geometric on {1, 2, ...}
  // with mean 1/p = 4 and variance (1-p)/p^2 = 12; tolerance 5 standard errors of the mean of K durations.
  SustainProcess p({4.0, 1e9}, 100000);
  Rng rng(2);
  p.reset();
  std::vector<int> durations;
  int cur = 0;
  for (int t = 0; t < 200000; ++t) {
    const auto d = p.step(0, rng);
    if (!d.sustained()) {
      if (cur > 0) durations.push_back(cur);
      cur = 1;
    } else {
      ++cur;
    }
  }
  double mean = 0;
  for (int k : durations) mean += k;
  mean /= static_cast<double>(durations.size());
  EXPECT_NEAR(mean, 4.0, 5 * std::sqrt(12.0 / static_cast<double>(durations.size())));
}

TEST(SustainProcess, NoSustainWhenE1AndCheckpointRoundTrip) {
  SustainProcess p({1.0, 10.0}, 8);
  Rng rng(4);
  p.reset();
  for (int t = 0; t < 1000; ++t) EXPECT_FALSE(p.step(t, rng).sustained());

  SustainProcess q({6.0, 1e9}, 8);
  q.reset();
  for (int t = 0; t < 13; ++t) q.step(t, rng);
  Archive ar;
  q.save(ar, "s");
  ar.put_rng("r", rng);
  std::vector<int> ref, got;
  for (int t = 13; t < 60; ++t) ref.push_back(static_cast<int>(q.step(t, rng).kind));
  SustainProcess r({6.0, 1e9}, 8);
  Rng rng2;
  r.load(ar, "s");
  ar.get_rng("r", rng2);
  for (int t = 13; t < 60; ++t) got.push_back(static_cast<int>(r.step(t, rng2).kind));
  EXPECT_EQ(ref, got);
  EXPECT_THROW(SustainProcess({0.5, 10.0}, 8), ConfigError);
  EXPECT_THROW(SustainProcess({2.0, 0.0}, 8), ConfigError);
  EXPECT_THROW(SustainProcess({2.0, 10.0}, 0), ConfigError);
}

}  // namespace
