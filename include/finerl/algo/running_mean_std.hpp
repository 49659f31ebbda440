#pragma once
// Running mean / variance of observations, the observation normaliser of PPO and of the ACER family
// (docs/algorithms.md, "Observation normalisation"). Torch-free.
#include <span>
#include <string>
#include <vector>

#include "finerl/core/archive.hpp"

namespace finerl {

// Stable-Baselines3 VecNormalize's RunningMeanStd: count starts at 1e-4, var at 1; each update merges one
// observation (the parallel-variance formula with a batch of one).
struct RunningMeanStd {
  std::vector<double> mean, var;
  double count = 1e-4;
  RunningMeanStd() = default;
  explicit RunningMeanStd(size_t dim) : mean(dim, 0.0), var(dim, 1.0) {}
  void update(std::span<const float> x);
  // out = clip((x - mean) / sqrt(var + 1e-8), -clip, clip)
  void normalize(std::span<const float> x, double clip, std::span<float> out) const;
  void save(Archive& ar, const std::string& prefix) const;
  // CheckpointError for another dimension or for non-finite / negative statistics.
  void load(const Archive& ar, const std::string& prefix);
};

}  // namespace finerl
