#include "finerl/core/quantile.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "finerl/core/config.hpp"  // format_double

namespace finerl {

double quantile_linear(std::span<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("quantile_linear: no values: needs at least one value");
  if (!(q >= 0.0 && q <= 1.0))
    throw std::invalid_argument("quantile_linear: q = " + format_double(q) +
                                " is out of range: must be in [0, 1]");
  // std::nth_element needs a strict weak order, which NaN breaks (its partitions could run past the range).
  for (size_t i = 0; i < values.size(); ++i)
    if (std::isnan(values[i]))
      throw std::invalid_argument("quantile_linear: value " + std::to_string(i) + " is NaN");

  const size_t n = values.size();
  const double h = static_cast<double>(n - 1) * q;  // numpy's virtual index for "linear"
  const double lo_f = std::floor(h);
  const auto lo = std::min(static_cast<size_t>(lo_f), n - 1);
  const double t = h - lo_f;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(lo), values.end());
  const double a = values[lo];
  if (lo + 1 >= n) return a;  // q = 1 (or N = 1): numpy clips the upper index to N - 1
  // After the selection every value behind position lo is >= x_lo, so x_{lo+1} is their minimum.
  const double b = *std::min_element(values.begin() + static_cast<std::ptrdiff_t>(lo + 1), values.end());
  // numpy's _lerp: a + (b - a) t, or b - (b - a)(1 - t) for t >= 0.5 (exact at both ends, monotone in t).
  const double diff = b - a;
  return t >= 0.5 ? b - diff * (1.0 - t) : a + diff * t;
}

}  // namespace finerl
