#pragma once
// Ornstein-Uhlenbeck exploration noise in physical time (CDAU, Tallec et al. 2019; docs/baselines.md,
// "OU noise"):
//   dx = -theta x dt + sigma dW.
// The stationary law is N(0, sigma^2 / (2 theta)) per dimension, independent of the control period, so the
// noise looks the same in seconds whatever the time divisor d. Two discretisations of one step of length dt:
//  * exact (default): x <- e^{-theta dt} x + sigma sqrt((1 - e^{-2 theta dt}) / (2 theta)) eps; its
//  stationary
//    variance is exactly sigma^2 / (2 theta) for every dt;
//  * euler (Tallec et al.'s code): x <- (1 - theta dt) x + sigma sqrt(dt) eps; stationary variance
//    sigma^2 / (2 theta - theta^2 dt), close to the exact one only for theta dt << 1.
// reset() draws x from the stationary law (as the CDAU code does), so every episode starts in stationarity.
// Torch-free; the whole mutable state (x) is checkpointed.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/rng.hpp"

namespace finerl {

struct OuSpec {
  size_t dim = 1;
  double theta = 7.5;             // mean-reversion rate, 1/s
  double sigma = 1.5;             // diffusion, units / sqrt(s)
  double dt = 0.05;               // step length, s (the env's control period)
  bool euler = false;             // Euler-Maruyama step (CDAU code) instead of the exact one
  void validate() const;          // ConfigError naming the field
  double stationary_std() const;  // sqrt(sigma^2 / (2 theta)), the continuous-time value
};

class OuNoise {
 public:
  explicit OuNoise(const OuSpec& spec);
  void reset(Rng& rng);                    // x ~ N(0, sigma^2 / (2 theta)) per dimension
  std::span<const double> step(Rng& rng);  // advances by dt and returns the new x
  std::span<const double> value() const { return state_.x; }
  const OuSpec& spec() const { return spec_; }
  double decay() const { return decay_; }        // x multiplier per step
  double step_std() const { return step_std_; }  // std of the innovation per step

  void save(Archive& ar, const std::string& prefix) const;
  void load(const Archive& ar, const std::string& prefix);

 private:
  struct State {
    std::vector<double> x;
  };
  OuSpec spec_;
  double decay_ = 0.0, step_std_ = 0.0;
  State state_;
};

}  // namespace finerl
