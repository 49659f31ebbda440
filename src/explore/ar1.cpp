#include "finerl/explore/ar1.hpp"

#include <cmath>

#include "finerl/core/error.hpp"
#include "finerl/explore/gaussian.hpp"

namespace finerl {

Ar1Process::Ar1Process(Ar1Spec spec) : spec_(std::move(spec)) {
  if (!(spec_.alpha >= 0.0 && spec_.alpha < 1.0))
    throw ConfigError("AR(1) alpha = " + std::to_string(spec_.alpha) + " is out of range: must be in [0, 1)");
  check_stddev(spec_.std, "AR(1) std");
  state_.xi.assign(spec_.std.size(), 0.0);
}

void Ar1Process::reset() {
  state_.started = false;
  std::fill(state_.xi.begin(), state_.xi.end(), 0.0);
}

void Ar1Process::sample(Rng& rng, std::span<float> out) {
  const double a = spec_.alpha, c = std::sqrt(1.0 - a * a);
  for (size_t i = 0; i < state_.xi.size(); ++i) {
    const double eps = spec_.std[i] * rng.normal();
    // TNNLS eq. 4: xi_1 = eps_1; xi_t = alpha xi_{t-1} + sqrt(1 - alpha^2) eps_t.
    state_.xi[i] = state_.started ? a * state_.xi[i] + c * eps : eps;
    out[i] = static_cast<float>(state_.xi[i]);
  }
  state_.started = true;
}

void Ar1Process::save(Archive& ar, const std::string& prefix) const {
  ar.put_vector(prefix + "/xi", state_.xi);
  ar.put<uint8_t>(prefix + "/started", state_.started ? 1 : 0);
}

void Ar1Process::load(const Archive& ar, const std::string& prefix) {
  auto xi = ar.get_vector<double>(prefix + "/xi");
  if (xi.size() != state_.xi.size())
    throw CheckpointError(prefix + "/xi: " + std::to_string(xi.size()) + " values stored, the process has " +
                          std::to_string(state_.xi.size()) + " action dims");
  state_.xi = std::move(xi);
  state_.started = ar.get<uint8_t>(prefix + "/started") != 0;
}

}  // namespace finerl
