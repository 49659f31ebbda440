#pragma once
// Box space: per-dimension bounds of observations and actions.
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace finerl {

struct Box {
  std::vector<float> low, high;
  Box() = default;
  Box(std::vector<float> lo,
      std::vector<float> hi);  // throws std::invalid_argument on size mismatch / lo > hi
  static Box uniform(size_t dim, float lo, float hi) {
    return Box(std::vector<float>(dim, lo), std::vector<float>(dim, hi));
  }
  size_t dim() const { return low.size(); }
  bool contains(std::span<const float> x) const;
  std::string describe() const;  // "Box(3, [-1, 1])" or per-dim bounds
};

}  // namespace finerl
