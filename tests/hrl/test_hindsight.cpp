// Hindsight goal indices of HAC and HiTS as the graph_rl reference code draws them: the index ranges and counts
// (exhaustive over small episodes), HiTS's stochastic count (Monte Carlo mean within 4 standard errors), uniformity of
// the indices, and the refused arguments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/replay/hindsight.hpp"

namespace finerl {
namespace {

TEST(Hindsight, ParseStrategy) {
  EXPECT_EQ(parse_hindsight_strategy("future", "hac.level0.strategy"), HindsightStrategy::Future);
  EXPECT_EQ(parse_hindsight_strategy("episode", "hac.level0.strategy"), HindsightStrategy::Episode);
  EXPECT_EQ(to_string(HindsightStrategy::Future), "future");
  EXPECT_EQ(to_string(HindsightStrategy::Episode), "episode");
  try {
    parse_hindsight_strategy("final", "hac.level0.strategy");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "hac.level0.strategy = final is not allowed: must be one of future, episode");
  }
}

TEST(Hindsight, HacRangesAndCountsExhaustive) {
  Rng rng(1);
  std::vector<int> out;
  for (int n = 1; n <= 9; ++n)
    for (int idx = 0; idx < n; ++idx)
      for (int n_hg = 0; n_hg <= 6; ++n_hg)
        for (int rep = 0; rep < 20; ++rep) {
          out.assign(3, -99);  // cleared first
          hac_hindsight_indices(HindsightStrategy::Future, idx, n, n_hg, rng, out);
          ASSERT_EQ(static_cast<int>(out.size()), std::min(n_hg, n - idx - 1))
              << n << " " << idx << " " << n_hg;
          for (int i : out) ASSERT_TRUE(i > idx && i < n) << i << " not in (" << idx << ", " << n << ")";
          out.assign(3, -99);
          hac_hindsight_indices(HindsightStrategy::Episode, idx, n, n_hg, rng, out);
          ASSERT_EQ(static_cast<int>(out.size()), std::min(n_hg, n)) << n << " " << idx << " " << n_hg;
          for (int i : out) ASSERT_TRUE(i >= 0 && i < n) << i << " not in [0, " << n << ")";
        }
  // The last transition gets no future goal, whatever n_hg.
  hac_hindsight_indices(HindsightStrategy::Future, 4, 5, 100, rng, out);
  EXPECT_TRUE(out.empty());
}

TEST(Hindsight, HitsRangesAndCountsExhaustive) {
  Rng rng(2);
  std::vector<int> out;
  for (int n = 1; n <= 9; ++n)
    for (int idx = 0; idx < n; ++idx)
      for (int n_hg = 0; n_hg <= 6; ++n_hg) {
        const double mean = 2.0 * (n - idx) / n * n_hg;
        for (int rep = 0; rep < 20; ++rep) {
          out.assign(3, -99);
          hits_hindsight_indices(idx, n, n_hg, rng, out);
          const auto count = static_cast<double>(out.size());
          ASSERT_TRUE(count == std::floor(mean) || count == std::ceil(mean))
              << count << " for mean " << mean << " (n " << n << " idx " << idx << " n_hg " << n_hg << ")";
          for (int i : out) ASSERT_TRUE(i >= idx && i < n) << i << " not in [" << idx << ", " << n << ")";
        }
      }
  // idx = 0 always gets exactly 2 n_hg goals; the last transition gets 2 n_hg / n on average, all equal to idx.
  hits_hindsight_indices(0, 5, 3, rng, out);
  EXPECT_EQ(out.size(), 6u);
  for (int rep = 0; rep < 50; ++rep) {
    hits_hindsight_indices(9, 10, 5, rng, out);  // mean 1 exactly
    ASSERT_EQ(out, std::vector<int>{9});
  }
}

TEST(Hindsight, HitsStochasticCountHasTheRightMean) {
  struct Case {
    int idx, n, n_hg;
  };
  Rng rng(3);
  std::vector<int> out;
  for (const Case c : {Case{2, 7, 3}, Case{1, 3, 1}, Case{5, 8, 3}, Case{11, 12, 3}, Case{1, 50, 3}}) {
    const double mean = 2.0 * (c.n - c.idx) / c.n * c.n_hg;
    const double frac = mean - std::floor(mean);
    const int trials = 40000;
    double sum = 0.0;
    for (int t = 0; t < trials; ++t) {
      hits_hindsight_indices(c.idx, c.n, c.n_hg, rng, out);
      sum += static_cast<double>(out.size());
    }
    // count = floor(mean) + Bernoulli(frac): standard error sqrt(frac (1 - frac) / trials).
    const double se = std::sqrt(frac * (1.0 - frac) / trials);
    ASSERT_GT(se, 0.0);
    EXPECT_NEAR(sum / trials, mean, 4.0 * se) << "idx " << c.idx << " n " << c.n << " n_hg " << c.n_hg;
  }
}

// Chi-square-free check: every index's count within 4 standard errors of the uniform expectation.
void expect_uniform(const std::vector<long>& counts, int lo, int hi, const char* what) {
  long total = 0;
  for (long c : counts) total += c;
  const double p = 1.0 / (hi - lo), expect = p * static_cast<double>(total);
  const double se = std::sqrt(static_cast<double>(total) * p * (1.0 - p));
  for (int i = 0; i < static_cast<int>(counts.size()); ++i) {
    const auto c = static_cast<double>(counts[static_cast<size_t>(i)]);
    if (i < lo || i >= hi)
      EXPECT_EQ(c, 0.0) << what << ": index " << i << " outside [" << lo << ", " << hi << ")";
    else
      EXPECT_NEAR(c, expect, 4.0 * se) << what << ": index " << i;
  }
}

TEST(Hindsight, IndicesAreUniform) {
  Rng rng(4);
  std::vector<int> out;
  const int n = 10, idx = 3, n_hg = 4, trials = 30000;
  std::vector<long> future(n), episode(n), hits(n);
  for (int t = 0; t < trials; ++t) {
    hac_hindsight_indices(HindsightStrategy::Future, idx, n, n_hg, rng, out);
    for (int i : out) ++future[static_cast<size_t>(i)];
    hac_hindsight_indices(HindsightStrategy::Episode, idx, n, n_hg, rng, out);
    for (int i : out) ++episode[static_cast<size_t>(i)];
    hits_hindsight_indices(idx, n, n_hg, rng, out);
    for (int i : out) ++hits[static_cast<size_t>(i)];
  }
  expect_uniform(future, idx + 1, n, "HAC future");
  expect_uniform(episode, 0, n, "HAC episode");
  expect_uniform(hits, idx, n, "HiTS");
}

TEST(Hindsight, ReproducibleFromTheStream) {
  Rng a(9), b(9);
  std::vector<int> x, y;
  for (int i = 0; i < 100; ++i) {
    hits_hindsight_indices(i % 7, 7, 3, a, x);
    hits_hindsight_indices(i % 7, 7, 3, b, y);
    ASSERT_EQ(x, y);
    hac_hindsight_indices(HindsightStrategy::Future, i % 7, 7, 3, a, x);
    hac_hindsight_indices(HindsightStrategy::Future, i % 7, 7, 3, b, y);
    ASSERT_EQ(x, y);
  }
}

TEST(Hindsight, RefusesBadArguments) {
  Rng rng(5);
  std::vector<int> out;
  for (auto [idx, n, n_hg] :
       {std::tuple{5, 5, 3}, std::tuple{-1, 5, 3}, std::tuple{0, 0, 3}, std::tuple{0, 5, -1}}) {
    EXPECT_THROW(hac_hindsight_indices(HindsightStrategy::Future, idx, n, n_hg, rng, out),
                 std::invalid_argument);
    EXPECT_THROW(hac_hindsight_indices(HindsightStrategy::Episode, idx, n, n_hg, rng, out),
                 std::invalid_argument);
    EXPECT_THROW(hits_hindsight_indices(idx, n, n_hg, rng, out), std::invalid_argument);
  }
  try {
    hits_hindsight_indices(5, 5, 3, rng, out);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "hits_hindsight_indices: idx = 5, n = 5, n_hg = 3: must have 0 <= idx < n and n_hg >= 0");
  }
}

}  // namespace
}  // namespace finerl
