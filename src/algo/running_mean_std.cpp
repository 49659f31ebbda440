#include "finerl/algo/running_mean_std.hpp"

#include <algorithm>
#include <cmath>

#include "finerl/core/error.hpp"

namespace finerl {

void RunningMeanStd::update(std::span<const float> x) {
  // Parallel-variance merge with a batch of one (batch mean x, batch var 0).
  const double total = count + 1.0;
  for (size_t i = 0; i < mean.size(); ++i) {
    const double delta = x[i] - mean[i];
    mean[i] += delta / total;
    var[i] = (var[i] * count + delta * delta * count / total) / total;
  }
  count = total;
}

void RunningMeanStd::normalize(std::span<const float> x, double clip, std::span<float> out) const {
  for (size_t i = 0; i < mean.size(); ++i)
    out[i] = static_cast<float>(std::clamp((x[i] - mean[i]) / std::sqrt(var[i] + 1e-8), -clip, clip));
}

void RunningMeanStd::save(Archive& ar, const std::string& prefix) const {
  ar.put_vector(prefix + "/mean", mean);
  ar.put_vector(prefix + "/var", var);
  ar.put(prefix + "/count", count);
}

void RunningMeanStd::load(const Archive& ar, const std::string& prefix) {
  auto m = ar.get_vector<double>(prefix + "/mean");
  auto v = ar.get_vector<double>(prefix + "/var");
  if (m.size() != mean.size() || v.size() != var.size())
    throw CheckpointError("observation normaliser '" + prefix + "' has " + std::to_string(m.size()) +
                          " dimensions, this agent has " + std::to_string(mean.size()));
  const double c = ar.get<double>(prefix + "/count");
  for (size_t i = 0; i < m.size(); ++i)
    if (!std::isfinite(m[i]) || !std::isfinite(v[i]) || v[i] < 0.0)
      throw CheckpointError("observation normaliser '" + prefix + "': entry " + std::to_string(i) +
                            " has mean " + std::to_string(m[i]) + ", var " + std::to_string(v[i]) +
                            " (must be finite, var >= 0)");
  if (!std::isfinite(c) || c <= 0.0)
    throw CheckpointError("observation normaliser '" + prefix + "': count " + std::to_string(c) +
                          " must be finite and > 0");
  mean = std::move(m);
  var = std::move(v);
  count = c;
}

}  // namespace finerl
