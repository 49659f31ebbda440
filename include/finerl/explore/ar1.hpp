#pragma once
// Autoregressive AR(1) action noise (TNNLS eq. 4, thesis eq. 3.3):
//   xi_1 = eps_1,   xi_t = alpha xi_{t-1} + sqrt(1 - alpha^2) eps_t,   eps_t ~ N(0, C),  C = diag(std^2).
// The process is stationary N(0, C) with E xi_t xi_{t+k}^T = alpha^|k| C. It restarts (xi = eps) at every
// episode start; all mutable state lives in Ar1Process::State (saved/loaded whole).
#include <span>
#include <string>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/rng.hpp"

namespace finerl {

struct Ar1Spec {
  double alpha = 0.5;       // autocorrelation per step, in [0, 1)
  std::vector<double> std;  // per-dimension stationary std (sqrt of diag C)
};

class Ar1Process {
 public:
  explicit Ar1Process(Ar1Spec spec);  // ConfigError on alpha outside [0, 1) or a non-positive std
  const Ar1Spec& spec() const { return spec_; }
  size_t dim() const { return spec_.std.size(); }
  // Next sample is xi_1 = eps_1 (episode start).
  void reset();
  // Draws xi_t, stores it as the process state and writes it to `out` (size dim()).
  void sample(Rng& rng, std::span<float> out);
  // xi_{t-1} of the last sample; only meaningful if has_prev().
  std::span<const double> last() const { return state_.xi; }
  bool has_prev() const { return state_.started; }
  void save(Archive& ar, const std::string& prefix) const;
  void load(const Archive& ar, const std::string& prefix);

 private:
  struct State {
    std::vector<double> xi;  // last noise value
    bool started = false;    // false: the next sample starts an episode
  };
  Ar1Spec spec_;
  State state_;
};

}  // namespace finerl
