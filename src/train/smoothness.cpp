// Action-smoothness metrics; definitions in include/finerl/train/smoothness.hpp.
#include "finerl/train/smoothness.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string>

#include "finerl/core/error.hpp"

namespace finerl {
namespace {

using cd = std::complex<double>;

void check_shape(std::span<const float> actions, int T, int dim, const char* fn) {
  if (T < 0 || dim < 1 || actions.size() != static_cast<std::size_t>(T) * static_cast<std::size_t>(dim)) {
    throw UsageError(std::string(fn) + ": actions has " + std::to_string(actions.size()) +
                     " values, expected T * dim = " + std::to_string(T) + " * " + std::to_string(dim) +
                     " (T >= 0, dim >= 1)");
  }
}

// Iterative radix-2 Cooley-Tukey; n must be a power of two. sign = -1 forward, +1 inverse (unnormalised).
void fft_pow2(std::vector<cd>& a, int sign) {
  const std::size_t n = a.size();
  for (std::size_t i = 1, j = 0; i < n; ++i) {  // bit-reversal permutation
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const double ang = sign * 2.0 * std::numbers::pi / static_cast<double>(len);
    for (std::size_t i = 0; i < n; i += len) {
      for (std::size_t k = 0; k < len / 2; ++k) {
        // Twiddles computed directly (not by repeated multiplication) to keep the error at machine precision.
        const cd w = std::polar(1.0, ang * static_cast<double>(k));
        const cd u = a[i + k], v = a[i + k + len / 2] * w;
        a[i + k] = u + v;
        a[i + k + len / 2] = u - v;
      }
    }
  }
}

}  // namespace

void dft_inplace(std::vector<cd>& x) {
  const std::size_t n = x.size();
  if (n <= 1) return;
  if ((n & (n - 1)) == 0) {
    fft_pow2(x, -1);
    return;
  }
  // Bluestein: k t = (k^2 + t^2 - (k - t)^2) / 2 turns the DFT into a convolution with the chirp w[m] =
  // exp(j pi m^2 / n), evaluated exactly by a power-of-two FFT of length >= 2n - 1.
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  std::vector<cd> chirp(n);
  for (std::size_t t = 0; t < n; ++t) {
    // t^2 mod 2n keeps the angle argument small (exact in integers), so large n loses no precision.
    const auto t2 = static_cast<double>((static_cast<unsigned long long>(t) * t) % (2ULL * n));
    chirp[t] = std::polar(1.0, std::numbers::pi * t2 / static_cast<double>(n));
  }
  std::vector<cd> a(m, cd{}), b(m, cd{});
  for (std::size_t t = 0; t < n; ++t) a[t] = x[t] * std::conj(chirp[t]);
  b[0] = chirp[0];
  for (std::size_t t = 1; t < n; ++t) b[t] = b[m - t] = chirp[t];
  fft_pow2(a, -1);
  fft_pow2(b, -1);
  for (std::size_t i = 0; i < m; ++i) a[i] *= b[i];
  fft_pow2(a, +1);
  const double inv_m = 1.0 / static_cast<double>(m);
  for (std::size_t k = 0; k < n; ++k) x[k] = a[k] * inv_m * std::conj(chirp[k]);
}

double mean_squared_action_change(std::span<const float> actions, int T, int dim) {
  check_shape(actions, T, dim, "mean_squared_action_change");
  if (T < 2) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  const auto D = static_cast<std::size_t>(dim);
  for (std::size_t t = 1; t < static_cast<std::size_t>(T); ++t) {
    for (std::size_t i = 0; i < D; ++i) {
      const double diff =
          static_cast<double>(actions[t * D + i]) - static_cast<double>(actions[(t - 1) * D + i]);
      sum += diff * diff;
    }
  }
  return sum / static_cast<double>(T - 1);
}

double high_frequency_energy_share(std::span<const float> actions, int T, int dim, double dt,
                                   double cutoff_hz) {
  check_shape(actions, T, dim, "high_frequency_energy_share");
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw UsageError("high_frequency_energy_share: dt = " + std::to_string(dt) +
                     " must be a finite value > 0");
  }
  if (!(cutoff_hz >= 0.0)) {
    throw UsageError("high_frequency_energy_share: cutoff_hz = " + std::to_string(cutoff_hz) +
                     " must be >= 0");
  }
  if (T < 2) return 0.0;
  const auto n = static_cast<std::size_t>(T);
  const auto D = static_cast<std::size_t>(dim);
  const double df = 1.0 / (static_cast<double>(T) * dt);  // bin spacing in Hz
  std::vector<cd> x(n);
  double total = 0.0, high = 0.0;
  for (std::size_t i = 0; i < D; ++i) {
    double mean = 0.0;
    for (std::size_t t = 0; t < n; ++t) mean += actions[t * D + i];
    mean /= static_cast<double>(n);
    for (std::size_t t = 0; t < n; ++t) x[t] = cd(static_cast<double>(actions[t * D + i]) - mean, 0.0);
    dft_inplace(x);
    for (std::size_t k = 0; k < n; ++k) {
      const double e = std::norm(x[k]);
      const double f = static_cast<double>(std::min(k, n - k)) * df;
      total += e;
      if (f > cutoff_hz) high += e;
    }
  }
  // Relative threshold: a constant signal leaves only rounding noise (~1e-30 T) after mean removal.
  if (!(total > 1e-24 * static_cast<double>(n) * static_cast<double>(D))) return 0.0;
  return high / total;
}

}  // namespace finerl
