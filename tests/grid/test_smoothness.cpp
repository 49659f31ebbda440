// Smoothness metrics against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/train/smoothness.hpp"

namespace finerl {
namespace {

std::vector<float> sine(int T, int dim, double dt, double hz, double amp = 0.7) {
  std::vector<float> a(static_cast<size_t>(T * dim));
  for (int t = 0; t < T; ++t)
    for (int i = 0; i < dim; ++i)
      a[static_cast<size_t>(t * dim + i)] =
          static_cast<float>(amp * std::sin(2.0 * std::numbers::pi * hz * t * dt + 0.3 * i) + 0.1 * i);
  return a;
}

TEST(Smoothness, ConstantSignalHasNoChangeAndNoEnergy) {
  std::vector<float> a(100 * 3);
  for (int t = 0; t < 100; ++t)
    for (int i = 0; i < 3; ++i) a[static_cast<size_t>(t * 3 + i)] = 0.25f * static_cast<float>(i) - 0.3f;
  EXPECT_EQ(mean_squared_action_change(a, 100, 3), 0.0);
  EXPECT_EQ(high_frequency_energy_share(a, 100, 3, 0.01, 1.0), 0.0);
}

TEST(Smoothness, MeanSquaredChangeClosedForm) {
  // a_t = c t in every dim: each step changes by c in each of dim coordinates -> dim c^2.
  const int T = 50, dim = 4;
  const float c = 0.125f;  // exact in binary
  std::vector<float> a(T * dim);
  for (int t = 0; t < T; ++t)
    for (int i = 0; i < dim; ++i) a[static_cast<size_t>(t * dim + i)] = c * static_cast<float>(t) - 1.0f;
  EXPECT_DOUBLE_EQ(mean_squared_action_change(a, T, dim), dim * 0.125 * 0.125);
  // Alternating +-1 in one dim: every change is 4.
  std::vector<float> b(T);
  for (int t = 0; t < T; ++t) b[static_cast<size_t>(t)] = (t % 2) ? 1.0f : -1.0f;
  EXPECT_DOUBLE_EQ(mean_squared_action_change(b, T, 1), 4.0);
  // Hand-computed: (0,0) -> (1,2) -> (1,0): (1 + 4 + 0 + 4) / 2.
  std::vector<float> h{0, 0, 1, 2, 1, 0};
  EXPECT_DOUBLE_EQ(mean_squared_action_change(h, 3, 2), 4.5);
  EXPECT_TRUE(std::isnan(mean_squared_action_change(std::vector<float>{0.5f}, 1, 1)));
}

TEST(Smoothness, DftMatchesNaiveForAnyLength) {
  std::mt19937_64 gen(7);
  std::normal_distribution<double> nd;
  for (int n : {1, 2, 3, 5, 8, 12, 17, 64, 100, 127}) {
    std::vector<std::complex<double>> x(static_cast<size_t>(n));
    for (auto& v : x) v = {nd(gen), nd(gen)};
    auto fast = x;
    dft_inplace(fast);
    for (int k = 0; k < n; ++k) {
      std::complex<double> s{};
      for (int t = 0; t < n; ++t)
        s += x[static_cast<size_t>(t)] * std::polar(1.0, -2.0 * std::numbers::pi * k * t / n);
      EXPECT_NEAR(std::abs(fast[static_cast<size_t>(k)] - s), 0.0, 1e-9 * n) << "n=" << n << " k=" << k;
    }
  }
}

TEST(Smoothness, SineBelowAndAboveCutoff) {
  // dt = 0.01 s (Nyquist 50 Hz), T = 1000 (Bluestein path) -> bins every 0.1 Hz; 2 Hz and 20 Hz are exact
  // bins.
  const double dt = 0.01;
  auto low = sine(1000, 3, dt, 2.0);
  auto high = sine(1000, 3, dt, 20.0);
  EXPECT_NEAR(high_frequency_energy_share(low, 1000, 3, dt, 5.0), 0.0, 1e-9);
  EXPECT_NEAR(high_frequency_energy_share(high, 1000, 3, dt, 5.0), 1.0, 1e-9);
  // Power-of-two length (radix-2 path): T = 1024, bins every 1/10.24 Hz; bin 20 = 1.953125 Hz.
  const double f_bin20 = 20.0 / (1024 * dt);
  auto p2 = sine(1024, 2, dt, f_bin20);
  EXPECT_NEAR(high_frequency_energy_share(p2, 1024, 2, dt, 1.9), 1.0, 1e-9);
  EXPECT_NEAR(high_frequency_energy_share(p2, 1024, 2, dt, 2.0), 0.0, 1e-9);
  // Mixture of two sines with amplitudes 1 and 2: energy share of the high one = 4 / (1 + 4).
  std::vector<float> mix(1000);
  for (int t = 0; t < 1000; ++t)
    mix[static_cast<size_t>(t)] = static_cast<float>(std::sin(2 * std::numbers::pi * 3.0 * t * dt) +
                                                     2.0 * std::sin(2 * std::numbers::pi * 30.0 * t * dt));
  EXPECT_NEAR(high_frequency_energy_share(mix, 1000, 1, dt, 10.0), 0.8, 1e-6);
  // Physical frequency: the same 2 Hz sine at a 10x finer control period is still below a 5 Hz cutoff.
  auto fine = sine(10000, 1, dt / 10, 2.0);
  EXPECT_NEAR(high_frequency_energy_share(fine, 10000, 1, dt / 10, 5.0), 0.0, 1e-9);
}

TEST(Smoothness, WhiteNoiseShareIsBandFraction) {
  // White noise has a flat expected spectrum: share ~ (f_N - cutoff) / f_N. dt = 0.05 -> f_N = 10 Hz.
  std::mt19937_64 gen(3);
  std::normal_distribution<float> nd;
  const int T = 4000, dim = 6;
  std::vector<float> a(static_cast<size_t>(T * dim));
  for (auto& v : a) v = nd(gen);
  const double dt = 0.05;
  for (double cutoff : {2.5, 5.0, 7.5}) {
    const double expected = (10.0 - cutoff) / 10.0;
    EXPECT_NEAR(high_frequency_energy_share(a, T, dim, dt, cutoff), expected, 0.02) << cutoff;
  }
  EXPECT_NEAR(high_frequency_energy_share(a, T, dim, dt, 0.0), 1.0, 1e-12);   // all energy above 0 Hz
  EXPECT_NEAR(high_frequency_energy_share(a, T, dim, dt, 10.0), 0.0, 1e-12);  // nothing above Nyquist
  // White noise: E||a_t - a_{t-1}||^2 = 2 dim (unit variance).
  EXPECT_NEAR(mean_squared_action_change(a, T, dim), 2.0 * dim, 0.15);
}

TEST(Smoothness, BadArgumentsThrow) {
  std::vector<float> a(10);
  EXPECT_THROW(mean_squared_action_change(a, 3, 3), UsageError);
  EXPECT_THROW(high_frequency_energy_share(a, 5, 2, 0.0, 1.0), UsageError);
  EXPECT_THROW(high_frequency_energy_share(a, 5, 2, 0.1, -1.0), UsageError);
  EXPECT_EQ(high_frequency_energy_share(std::vector<float>{1.f, 2.f}, 1, 2, 0.1, 1.0), 0.0);
}

}  // namespace
}  // namespace finerl
