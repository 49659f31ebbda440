#include "finerl/core/space.hpp"

#include <sstream>
#include <stdexcept>

namespace finerl {

Box::Box(std::vector<float> lo, std::vector<float> hi) : low(std::move(lo)), high(std::move(hi)) {
  if (low.size() != high.size()) throw std::invalid_argument("Box: low and high have different sizes");
  for (size_t i = 0; i < low.size(); ++i)
    if (low[i] > high[i]) throw std::invalid_argument("Box: low[" + std::to_string(i) + "] > high");
}

bool Box::contains(std::span<const float> x) const {
  if (x.size() != dim()) return false;
  for (size_t i = 0; i < x.size(); ++i)
    if (!(x[i] >= low[i] && x[i] <= high[i])) return false;
  return true;
}

std::string Box::describe() const {
  std::ostringstream s;
  bool same = true;
  for (size_t i = 1; i < dim(); ++i) same = same && low[i] == low[0] && high[i] == high[0];
  s << "Box(" << dim();
  if (dim() > 0 && same) {
    s << ", [" << low[0] << ", " << high[0] << "]";
  } else {
    s << ", low=[";
    for (size_t i = 0; i < dim(); ++i) s << (i ? ", " : "") << low[i];
    s << "], high=[";
    for (size_t i = 0; i < dim(); ++i) s << (i ? ", " : "") << high[i];
    s << "]";
  }
  s << ")";
  return s.str();
}

}  // namespace finerl
