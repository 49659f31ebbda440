// Rng: distribution moments with tolerances derived from the sample size (5 standard errors, so a correct
// generator fails with probability < 1e-6 per check, and the fixed seeds make every run identical), stream
// independence of derive(), and exact state round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "finerl/core/rng.hpp"

namespace finerl {
namespace {

constexpr int kN = 200000;
const double kZ = 5.0;  // standard errors allowed

struct Moments {
  double mean = 0, var = 0, skew = 0, kurt = 0;
};
Moments moments(const std::vector<double>& x) {
  Moments m;
  for (double v : x) m.mean += v;
  m.mean /= static_cast<double>(x.size());
  double m2 = 0, m3 = 0, m4 = 0;
  for (double v : x) {
    const double d = v - m.mean;
    m2 += d * d;
    m3 += d * d * d;
    m4 += d * d * d * d;
  }
  const double n = static_cast<double>(x.size());
  m2 /= n;
  m3 /= n;
  m4 /= n;
  m.var = m2;
  m.skew = m3 / std::pow(m2, 1.5);
  m.kurt = m4 / (m2 * m2);
  return m;
}

TEST(Rng, UniformMomentsAndHistogram) {
  Rng rng(1);
  std::vector<double> x(kN);
  constexpr int kBins = 20;
  std::vector<int> hist(kBins, 0);
  for (auto& v : x) {
    v = rng.uniform();
    ASSERT_GE(v, 0.0);
    ASSERT_LT(v, 1.0);
    ++hist[static_cast<int>(v * kBins)];
  }
  const auto m = moments(x);
  // U(0,1): mean 1/2 (sd 1/sqrt(12)), variance 1/12 (Var of (u-1/2)^2 = 1/80 - 1/144).
  EXPECT_NEAR(m.mean, 0.5, kZ * std::sqrt(1.0 / 12.0 / kN));
  EXPECT_NEAR(m.var, 1.0 / 12.0, kZ * std::sqrt((1.0 / 80.0 - 1.0 / 144.0) / kN));
  // Chi-square over 20 equal bins: 19 degrees of freedom, mean 19, sd sqrt(38).
  const double expected = static_cast<double>(kN) / kBins;
  double chi2 = 0;
  for (int h : hist) chi2 += (h - expected) * (h - expected) / expected;
  EXPECT_LT(chi2, 19.0 + kZ * std::sqrt(38.0));
  // uniform(lo, hi) maps affinely.
  Rng r2(2);
  double s = 0;
  for (int i = 0; i < kN; ++i) {
    const double v = r2.uniform(-3.0, 1.0);
    ASSERT_GE(v, -3.0);
    ASSERT_LT(v, 1.0);
    s += v;
  }
  EXPECT_NEAR(s / kN, -1.0, kZ * 4.0 / std::sqrt(12.0 * kN));
}

TEST(Rng, NormalMoments) {
  Rng rng(3);
  std::vector<double> x(kN);
  for (auto& v : x) v = rng.normal();
  const auto m = moments(x);
  const double n = kN;
  EXPECT_NEAR(m.mean, 0.0, kZ / std::sqrt(n));
  EXPECT_NEAR(m.var, 1.0, kZ * std::sqrt(2.0 / n));
  EXPECT_NEAR(m.skew, 0.0, kZ * std::sqrt(6.0 / n));
  EXPECT_NEAR(m.kurt, 3.0, kZ * std::sqrt(24.0 / n));
  // Consecutive values (the two halves of a Box-Muller pair) are uncorrelated.
  double c = 0;
  for (int i = 0; i + 1 < kN; i += 2) c += x[i] * x[i + 1];
  EXPECT_NEAR(c / (kN / 2), 0.0, kZ / std::sqrt(n / 2));

  Rng r2(4);
  std::vector<double> y(kN);
  for (auto& v : y) v = r2.normal(2.0, 0.5);
  const auto my = moments(y);
  EXPECT_NEAR(my.mean, 2.0, kZ * 0.5 / std::sqrt(n));
  EXPECT_NEAR(my.var, 0.25, kZ * 0.25 * std::sqrt(2.0 / n));
}

TEST(Rng, GeometricMeanIsOneOverP) {
  for (double p : {0.05, 0.2, 0.5, 0.9}) {
    Rng rng(5);
    double s = 0;
    int64_t lo = 1 << 30;
    for (int i = 0; i < kN; ++i) {
      const int64_t k = rng.geometric(p);
      lo = std::min(lo, k);
      s += static_cast<double>(k);
    }
    EXPECT_EQ(lo, 1) << p;  // support starts at 1
    // Var = (1 - p) / p^2.
    EXPECT_NEAR(s / kN, 1.0 / p, kZ * std::sqrt((1 - p) / (p * p) / kN)) << p;
  }
  Rng rng(6);
  EXPECT_EQ(rng.geometric(1.0), 1);
  EXPECT_THROW(rng.geometric(0.0), std::invalid_argument);
  EXPECT_THROW(rng.geometric(1.5), std::invalid_argument);
  EXPECT_THROW(rng.geometric(std::nan("")), std::invalid_argument);
}

TEST(Rng, BelowAndBernoulli) {
  Rng rng(7);
  constexpr int kK = 7;
  std::vector<int> count(kK, 0);
  for (int i = 0; i < kN; ++i) {
    const int64_t v = rng.below(kK);
    ASSERT_GE(v, 0);
    ASSERT_LT(v, kK);
    ++count[v];
  }
  const double p = 1.0 / kK;
  for (int c : count) EXPECT_NEAR(c, kN * p, kZ * std::sqrt(kN * p * (1 - p)));
  EXPECT_EQ(rng.below(1), 0);
  EXPECT_THROW(rng.below(0), std::invalid_argument);
  int hits = 0;
  for (int i = 0; i < kN; ++i) hits += rng.bernoulli(0.3);
  EXPECT_NEAR(hits, 0.3 * kN, kZ * std::sqrt(kN * 0.3 * 0.7));
}

TEST(Rng, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  bool all_same_c = true;
  for (int i = 0; i < 1000; ++i) {
    const uint64_t va = a.next_u64();
    EXPECT_EQ(va, b.next_u64());
    all_same_c = all_same_c && va == c.next_u64();
  }
  EXPECT_FALSE(all_same_c);
}

TEST(Rng, DerivedStreamsAreIndependent) {
  // Same (seed, name) -> same stream; different names or seeds -> different, uncorrelated streams.
  Rng a = Rng::derive(0, "explore"), a2 = Rng::derive(0, "explore");
  Rng b = Rng::derive(0, "eval"), c = Rng::derive(1, "explore");
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u64(), a2.next_u64());
  a = Rng::derive(0, "explore");
  std::vector<double> xa(kN), xb(kN), xc(kN);
  for (int i = 0; i < kN; ++i) {
    xa[i] = a.uniform() - 0.5;
    xb[i] = b.uniform() - 0.5;
    xc[i] = c.uniform() - 0.5;
  }
  const auto corr = [](const std::vector<double>& x, const std::vector<double>& y, int lag) {
    double s = 0, sx = 0, sy = 0;
    for (size_t i = 0; i + lag < x.size(); ++i) {
      s += x[i] * y[i + lag];
      sx += x[i] * x[i];
      sy += y[i + lag] * y[i + lag];
    }
    return s / std::sqrt(sx * sy);
  };
  // Sample correlation of independent sequences has sd 1/sqrt(N); check lags 0..2 (a shifted copy would
  // show).
  for (int lag = 0; lag < 3; ++lag) {
    EXPECT_NEAR(corr(xa, xb, lag), 0.0, kZ / std::sqrt(kN)) << lag;
    EXPECT_NEAR(corr(xa, xc, lag), 0.0, kZ / std::sqrt(kN)) << lag;
    EXPECT_NEAR(corr(xb, xa, lag), 0.0, kZ / std::sqrt(kN)) << lag;
  }
  // Many names from one seed: all first outputs distinct (no collisions among derived streams).
  std::set<uint64_t> firsts;
  for (int i = 0; i < 1000; ++i) firsts.insert(Rng::derive(0, "env/" + std::to_string(i)).next_u64());
  EXPECT_EQ(firsts.size(), 1000u);
  // Consuming one stream does not move another (evaluation never disturbs training).
  Rng t1 = Rng::derive(9, "train"), t2 = Rng::derive(9, "train"), e = Rng::derive(9, "eval");
  for (int i = 0; i < 10; ++i) e.normal();
  for (int i = 0; i < 100; ++i) ASSERT_EQ(t1.next_u64(), t2.next_u64());
  EXPECT_EQ(hash_name("a"), 0xaf63dc4c8601ec8cULL);  // FNV-1a test vector
}

TEST(Rng, StateRoundTripReproducesTheSequence) {
  Rng rng(11);
  for (int i = 0; i < 37; ++i) rng.uniform();
  rng.normal();  // leaves a spare normal in the state: it must be part of the round trip
  ASSERT_TRUE(rng.state().has_spare);
  const RngState saved = rng.state();
  std::vector<double> first;
  for (int i = 0; i < 50; ++i) first.push_back(i % 3 == 0 ? rng.normal() : rng.uniform());
  Rng other(999);
  other.set_state(saved);
  for (int i = 0; i < 50; ++i) {
    const double v = i % 3 == 0 ? other.normal() : other.uniform();
    ASSERT_EQ(v, first[i]) << i;  // bit for bit
  }
}

}  // namespace
}  // namespace finerl
