#include "finerl/explore/gaussian.hpp"

#include <cmath>

#include "finerl/core/error.hpp"

namespace finerl {

void check_stddev(const std::vector<double>& std, const std::string& what) {
  if (std.empty())
    throw ConfigError(what + ": the std vector is empty; give one positive value per action dim");
  for (size_t i = 0; i < std.size(); ++i)
    if (!(std[i] > 0.0) || !std::isfinite(std[i]))
      throw ConfigError(what + "[" + std::to_string(i) + "] = " + std::to_string(std[i]) +
                        " is out of range: must be > 0 and finite");
}

WhiteGaussianNoise::WhiteGaussianNoise(std::vector<double> std) : std_(std::move(std)) {
  check_stddev(std_, "white noise std");
}

void WhiteGaussianNoise::sample(Rng& rng, std::span<float> out) {
  for (size_t i = 0; i < std_.size(); ++i) out[i] = static_cast<float>(std_[i] * rng.normal());
}

}  // namespace finerl
