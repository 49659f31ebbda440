#include "finerl/replay/hindsight.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "finerl/core/error.hpp"

namespace finerl {
namespace {
void check_args(const char* who, int idx, int n, int n_hg) {
  if (!(n >= 1 && idx >= 0 && idx < n && n_hg >= 0))
    throw std::invalid_argument(std::string(who) + ": idx = " + std::to_string(idx) +
                                ", n = " + std::to_string(n) + ", n_hg = " + std::to_string(n_hg) +
                                ": must have 0 <= idx < n and n_hg >= 0");
}
}  // namespace

HindsightStrategy parse_hindsight_strategy(std::string_view name, const std::string& field) {
  if (name == "future") return HindsightStrategy::Future;
  if (name == "episode") return HindsightStrategy::Episode;
  throw ConfigError(field + " = " + std::string(name) + " is not allowed: must be one of future, episode");
}

std::string_view to_string(HindsightStrategy s) {
  return s == HindsightStrategy::Future ? "future" : "episode";
}

void hac_hindsight_indices(HindsightStrategy s, int idx, int n, int n_hg, Rng& rng, std::vector<int>& out) {
  check_args("hac_hindsight_indices", idx, n, n_hg);
  out.clear();
  const int lo = s == HindsightStrategy::Future ? idx + 1 : 0;
  const int count = std::min(n_hg, n - lo);
  for (int i = 0; i < count; ++i) out.push_back(lo + static_cast<int>(rng.below(n - lo)));
}

void hits_hindsight_indices(int idx, int n, int n_hg, Rng& rng, std::vector<int>& out) {
  check_args("hits_hindsight_indices", idx, n, n_hg);
  out.clear();
  const double mean = 2.0 * (n - idx) / n * n_hg;  // in [2 n_hg / n, 2 n_hg]
  const double whole = std::floor(mean);
  const int count = static_cast<int>(whole) + (rng.uniform() < mean - whole ? 1 : 0);
  for (int i = 0; i < count; ++i) out.push_back(idx + static_cast<int>(rng.below(n - idx)));
}

}  // namespace finerl
