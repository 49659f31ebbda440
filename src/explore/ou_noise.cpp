#include "finerl/explore/ou_noise.hpp"

#include <cmath>

#include "finerl/core/error.hpp"

namespace finerl {

void OuSpec::validate() const {
  if (dim == 0) throw ConfigError("ou.dim = 0 is out of range: must be >= 1");
  if (!(theta > 0.0) || !std::isfinite(theta))
    throw ConfigError("ou.theta = " + std::to_string(theta) + " is out of range: must be > 0");
  if (!(sigma >= 0.0) || !std::isfinite(sigma))
    throw ConfigError("ou.sigma = " + std::to_string(sigma) + " is out of range: must be >= 0");
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw ConfigError("ou.dt = " + std::to_string(dt) + " is out of range: must be > 0");
  if (euler && theta * dt >= 2.0)
    throw ConfigError("ou.theta * ou.dt = " + std::to_string(theta * dt) +
                      " is out of range for the Euler step: must be < 2 (the recursion diverges otherwise)");
}

double OuSpec::stationary_std() const {
  return sigma / std::sqrt(2.0 * theta);
}

OuNoise::OuNoise(const OuSpec& spec) : spec_(spec) {
  spec_.validate();
  if (spec_.euler) {
    decay_ = 1.0 - spec_.theta * spec_.dt;
    step_std_ = spec_.sigma * std::sqrt(spec_.dt);
  } else {
    decay_ = std::exp(-spec_.theta * spec_.dt);
    // Var of int_0^dt e^{-theta (dt - s)} sigma dW_s.
    step_std_ = spec_.sigma * std::sqrt(-std::expm1(-2.0 * spec_.theta * spec_.dt) / (2.0 * spec_.theta));
  }
  state_.x.assign(spec_.dim, 0.0);
}

void OuNoise::reset(Rng& rng) {
  const double s = spec_.stationary_std();
  for (double& v : state_.x) v = s * rng.normal();
}

std::span<const double> OuNoise::step(Rng& rng) {
  for (double& v : state_.x) v = decay_ * v + step_std_ * rng.normal();
  return state_.x;
}

void OuNoise::save(Archive& ar, const std::string& prefix) const {
  ar.put_vector(prefix + "/x", state_.x);
}

void OuNoise::load(const Archive& ar, const std::string& prefix) {
  auto x = ar.get_vector<double>(prefix + "/x");
  if (x.size() != spec_.dim)
    throw CheckpointError("OU noise '" + prefix + "': checkpoint has " + std::to_string(x.size()) +
                          " dimensions, this agent has " + std::to_string(spec_.dim));
  state_.x = std::move(x);
}

}  // namespace finerl
