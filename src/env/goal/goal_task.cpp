#include "finerl/env/goal/goal_task.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "finerl/core/config.hpp"  // format_double
#include "finerl/core/error.hpp"

namespace finerl::goal {
namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

double key_distance(const KeySlice& k, std::span<const float> a, std::span<const float> b) {
  double sq = 0.0;
  for (int i = k.offset; i < k.offset + k.size; ++i) {
    const double d = static_cast<double>(a[static_cast<size_t>(i)]) - b[static_cast<size_t>(i)];
    sq += d * d;
  }
  return std::sqrt(sq);
}

template <class Pass>
bool all_keys(const KeyedLayout& layout, std::span<const float> a, std::span<const float> b,
              std::span<const double> thresholds, Pass pass) {
  const auto n = static_cast<size_t>(layout.dim());
  if (a.size() != n || b.size() != n || thresholds.size() != layout.keys.size())
    throw UsageError("goal comparison: sizes " + std::to_string(a.size()) + ", " + std::to_string(b.size()) +
                     " and " + std::to_string(thresholds.size()) + " thresholds do not fit a layout of " +
                     std::to_string(n) + " values in " + std::to_string(layout.keys.size()) + " keys");
  for (size_t k = 0; k < layout.keys.size(); ++k)
    if (!pass(key_distance(layout.keys[k], a, b), thresholds[k])) return false;
  return true;
}
}  // namespace

KeyedLayout KeyedLayout::sorted(std::vector<std::pair<std::string, int>> parts) {
  std::sort(parts.begin(), parts.end());
  KeyedLayout l;
  int offset = 0;
  for (const auto& [name, size] : parts) {
    if (size < 1) throw std::invalid_argument("KeyedLayout: key '" + name + "' has size < 1");
    if (!l.keys.empty() && l.keys.back().name == name)
      throw std::invalid_argument("KeyedLayout: key '" + name + "' given twice");
    l.keys.push_back({name, offset, size});
    offset += size;
  }
  return l;
}

int KeyedLayout::dim() const {
  return keys.empty() ? 0 : keys.back().offset + keys.back().size;
}

const KeySlice& KeyedLayout::find(std::string_view name, std::string_view what) const {
  for (const auto& k : keys)
    if (k.name == name) return k;
  throw UsageError("unknown " + std::string(what) + " key '" + std::string(name) +
                   "'; the keys are: " + join(names()));
}

std::vector<std::string> KeyedLayout::names() const {
  std::vector<std::string> n;
  for (const auto& k : keys) n.push_back(k.name);
  return n;
}

bool keys_within(const KeyedLayout& layout, std::span<const float> a, std::span<const float> b,
                 std::span<const double> thresholds) {
  return all_keys(layout, a, b, thresholds, [](double d, double eps) { return d < eps; });
}

bool keys_within_or_on(const KeyedLayout& layout, std::span<const float> a, std::span<const float> b,
                       std::span<const double> thresholds) {
  return all_keys(layout, a, b, thresholds, [](double d, double eps) { return d <= eps; });
}

int partial_observation_dim(const GoalTaskSpec& spec) {
  int n = 0;
  for (const auto& name : spec.partial_observation) n += spec.observation.find(name, "observation").size;
  return n;
}

void partial_observation(const GoalTaskSpec& spec, std::span<const float> observation, std::span<float> out) {
  size_t j = 0;
  for (const auto& name : spec.partial_observation) {
    const KeySlice& k = spec.observation.find(name, "observation");
    for (int i = 0; i < k.size; ++i) out[j++] = observation[static_cast<size_t>(k.offset + i)];
  }
}

void check_thresholds(const KeyedLayout& layout, std::span<const double> thresholds,
                      const std::string& field) {
  if (thresholds.size() != layout.keys.size())
    throw ConfigError(field + " has " + std::to_string(thresholds.size()) +
                      " values: must have one per key (" + std::to_string(layout.keys.size()) + ": " +
                      join(layout.names()) + ")");
  for (size_t k = 0; k < thresholds.size(); ++k)
    if (!(std::isfinite(thresholds[k]) && thresholds[k] > 0.0))
      throw ConfigError(field + "[" + std::to_string(k) + "] (" + layout.keys[k].name +
                        ") = " + format_double(thresholds[k]) + " is out of range: must be > 0");
}

void check_in_space(const KeyedLayout& layout, const Box& bounds, std::span<const float> goal,
                    const std::string& what) {
  if (goal.size() != static_cast<size_t>(layout.dim()))
    throw UsageError(what + " has " + std::to_string(goal.size()) + " values, expected " +
                     std::to_string(layout.dim()) + " (" + join(layout.names()) + ")");
  for (const auto& k : layout.keys)
    for (int i = k.offset; i < k.offset + k.size; ++i) {
      const auto u = static_cast<size_t>(i);
      if (!(goal[u] >= bounds.low[u] && goal[u] <= bounds.high[u]))
        throw UsageError(what + " key '" + k.name + "'" +
                         (k.size > 1 ? "[" + std::to_string(i - k.offset) + "]" : "") + " = " +
                         format_double(goal[u]) + " is outside the goal space [" +
                         format_double(bounds.low[u]) + ", " + format_double(bounds.high[u]) + "]");
    }
}

}  // namespace finerl::goal
