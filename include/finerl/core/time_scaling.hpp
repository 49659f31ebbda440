#pragma once
// Fine time discretization rules (docs/algorithms.md, "Time divisor d"; their sources: docs/presets.md).
// Config values are the base (d = 1) values; agents convert them to the control period of the env with these
// helpers, so one preset serves every time divisor d.
#include <cmath>
#include <cstdint>

namespace finerl {

struct TimeScaling {
  int d = 1;
  double gamma(double g) const { return std::pow(g, 1.0 / d); }  // discount per step
  double alpha(double a) const { return std::pow(a, 1.0 / d); }  // AR(1) autocorrelation per step
  double lambda(double l) const { return 1.0 - (1.0 - l) / d; }  // ACER trace parameter
  int64_t steps(int64_t n) const { return n * d; }               // window length, buffer size, starts ...
  double reward(double r) const { return r / d; }                // per-step reward (done by envs)
};

}  // namespace finerl
