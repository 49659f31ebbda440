#pragma once
// White Gaussian exploration noise: xi_t ~ N(0, diag(std^2)), independent across steps. It has no memory, so
// its state struct is empty; it still offers reset/save/load so that every exploration process is used the
// same way.
#include <span>
#include <string>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/rng.hpp"

namespace finerl {

class WhiteGaussianNoise {
 public:
  explicit WhiteGaussianNoise(std::vector<double> std);  // ConfigError if empty or any std <= 0
  size_t dim() const { return std_.size(); }
  const std::vector<double>& stddev() const { return std_; }
  void reset() {}
  void sample(Rng& rng, std::span<float> out);
  void save(Archive&, const std::string&) const {}
  void load(const Archive&, const std::string&) {}

 private:
  std::vector<double> std_;
};

// Validates a per-dimension std vector (positive, finite); `what` names the config key in the error.
void check_stddev(const std::vector<double>& std, const std::string& what);

}  // namespace finerl
