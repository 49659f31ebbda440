#include "finerl/hrl/subgoal_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "finerl/core/error.hpp"
#include "finerl/core/quantile.hpp"

namespace finerl::hrl {
namespace {
std::string key(const std::string& prefix, const char* name) {
  return prefix.empty() ? std::string(name) : prefix + "/" + name;
}
std::string range_error(const std::string& field, double v, const Range& r) {
  return field + " = " + format_double(v) + " is out of range: must be " +
         (std::isfinite(r.lo) && std::isfinite(r.hi) ? "in " : "") + r.describe();
}
}  // namespace

std::string_view to_string(SrdMode m) {
  return m == SrdMode::Fixed ? "fixed" : "asrd";
}
std::string_view to_string(SrdFactor f) {
  return f == SrdFactor::PerKey ? "per_key" : "per_dimension";
}

SrdConfig SrdConfig::from(const Config& c) {
  SrdConfig r;
  r.mode = c.get_string("srd.mode", "fixed", {"fixed", "asrd"}) == "asrd" ? SrdMode::Asrd : SrdMode::Fixed;
  r.q = c.get_double("srd.q", r.q, Range::open(0.0, 1.0));
  r.window = c.get_int("srd.window", r.window, Range::at_least(1));
  r.multiplier = c.get_double("srd.multiplier", r.multiplier, Range::positive());
  r.factor = c.get_string("srd.factor", "per_key", {"per_key", "per_dimension"}) == "per_dimension"
                 ? SrdFactor::PerDimension
                 : SrdFactor::PerKey;
  r.push_truncated = c.get_bool("srd.push_truncated", r.push_truncated);
  return r;
}

void SrdConfig::validate() const {
  if (!Range::open(0.0, 1.0).contains(q)) throw ConfigError(range_error("srd.q", q, Range::open(0.0, 1.0)));
  if (window < 1)
    throw ConfigError("srd.window = " + std::to_string(window) + " is out of range: must be " +
                      Range::at_least(1).describe());
  if (!Range::positive().contains(multiplier))
    throw ConfigError(range_error("srd.multiplier", multiplier, Range::positive()));
}

SubgoalThreshold::SubgoalThreshold(goal::KeyedLayout subgoal, std::vector<double> eps0_per_key,
                                   const SrdConfig& cfg)
    : layout_(std::move(subgoal)), cfg_(cfg) {
  cfg_.validate();
  if (layout_.keys.empty()) throw std::invalid_argument("SubgoalThreshold: the subgoal layout has no keys");
  goal::check_thresholds(layout_, eps0_per_key, "subgoal thresholds");
  dim_ = static_cast<size_t>(layout_.dim());
  eps0_key_ = std::move(eps0_per_key);
  for (double& e : eps0_key_) e *= cfg_.multiplier;
  key_of_dim_.resize(dim_);
  for (size_t k = 0; k < layout_.keys.size(); ++k)
    for (int i = 0; i < layout_.keys[k].size; ++i)
      key_of_dim_[static_cast<size_t>(layout_.keys[k].offset + i)] = static_cast<int>(k);
  eps_key_ = eps0_key_;
  eps_dim_.resize(dim_);
  for (size_t j = 0; j < dim_; ++j) eps_dim_[j] = eps0_key_[static_cast<size_t>(key_of_dim_[j])];
  if (cfg_.mode == SrdMode::Asrd) {
    fifo_.assign(static_cast<size_t>(cfg_.window) * dim_, 0.0f);
    scratch_.assign(static_cast<size_t>(cfg_.window), 0.0);
  }
}

void SubgoalThreshold::check_size(std::span<const float> v, const char* what) const {
  if (v.size() != dim_)
    throw UsageError(std::string("SRD: ") + what + " has " + std::to_string(v.size()) + " values, expected " +
                     std::to_string(dim_) + " (the subgoal layout)");
}

bool SubgoalThreshold::achieved(std::span<const float> achieved, std::span<const float> goal) const {
  if (cfg_.factor == SrdFactor::PerKey) return goal::keys_within(layout_, achieved, goal, eps_key_);
  check_size(achieved, "achieved");
  check_size(goal, "goal");
  for (size_t j = 0; j < dim_; ++j)
    if (!(std::abs(static_cast<double>(achieved[j]) - goal[j]) < eps_dim_[j])) return false;
  return true;
}

void SubgoalThreshold::push(std::span<const float> goal, std::span<const float> achieved) {
  if (cfg_.mode == SrdMode::Fixed) return;
  check_size(goal, "goal");
  check_size(achieved, "achieved");
  for (size_t j = 0; j < dim_; ++j)
    if (!std::isfinite(goal[j] - achieved[j]))
      throw UsageError("SRD push: goal[" + std::to_string(j) + "] - achieved[" + std::to_string(j) +
                       "] = " + format_double(static_cast<double>(goal[j]) - achieved[j]) + " is not finite");
  float* row = fifo_.data() + static_cast<size_t>(head_) * dim_;
  for (size_t j = 0; j < dim_; ++j) row[j] = goal[j] - achieved[j];
  head_ = (head_ + 1) % cfg_.window;
  count_ = std::min(count_ + 1, cfg_.window);
  ++pushes_;
  if (count_ == cfg_.window) recompute();
}

// eq. (2) of the ASRD paper over the whole FIFO; the order of its rows does not matter.
void SubgoalThreshold::recompute() {
  const auto n = static_cast<size_t>(count_);
  const std::span<double> values(scratch_.data(), n);
  if (cfg_.factor == SrdFactor::PerKey) {
    for (size_t k = 0; k < layout_.keys.size(); ++k) {
      const auto off = static_cast<size_t>(layout_.keys[k].offset);
      const auto size = static_cast<size_t>(layout_.keys[k].size);
      for (size_t i = 0; i < n; ++i) {
        const float* d = fifo_.data() + i * dim_ + off;
        double sq = 0.0;
        for (size_t j = 0; j < size; ++j) sq += static_cast<double>(d[j]) * d[j];
        values[i] = std::sqrt(sq);
      }
      eps_key_[k] = quantile_linear(values, cfg_.q);
      for (size_t j = 0; j < size; ++j) eps_dim_[off + j] = eps_key_[k];
    }
  } else {
    for (size_t j = 0; j < dim_; ++j) {
      for (size_t i = 0; i < n; ++i) values[i] = std::abs(static_cast<double>(fifo_[i * dim_ + j]));
      eps_dim_[j] = quantile_linear(values, cfg_.q);
    }
    for (size_t k = 0; k < layout_.keys.size(); ++k) {
      const auto off = static_cast<size_t>(layout_.keys[k].offset);
      eps_key_[k] =
          *std::max_element(eps_dim_.begin() + static_cast<std::ptrdiff_t>(off),
                            eps_dim_.begin() + static_cast<std::ptrdiff_t>(off) + layout_.keys[k].size);
    }
  }
}

void SubgoalThreshold::save(Archive& ar, const std::string& prefix) const {
  ar.put_string(key(prefix, "mode"), to_string(cfg_.mode));
  ar.put_string(key(prefix, "factor"), to_string(cfg_.factor));
  ar.put(key(prefix, "window"), cfg_.window);
  ar.put(key(prefix, "dim"), static_cast<int64_t>(dim_));
  ar.put_vector(key(prefix, "fifo"), fifo_);
  ar.put(key(prefix, "head"), head_);
  ar.put(key(prefix, "count"), count_);
  ar.put(key(prefix, "pushes"), pushes_);
  ar.put_vector(key(prefix, "eps_key"), eps_key_);
  ar.put_vector(key(prefix, "eps_dim"), eps_dim_);
}

void SubgoalThreshold::load(const Archive& ar, const std::string& prefix) {
  auto mismatch = [&](const char* name, const std::string& got, const std::string& want) {
    throw CheckpointError("SRD checkpoint entry '" + key(prefix, name) + "' = " + got +
                          ", but this run has " + want + " (mismatched checkpoint)");
  };
  if (const std::string m = ar.get_string(key(prefix, "mode")); m != to_string(cfg_.mode))
    mismatch("mode", m, "srd.mode = " + std::string(to_string(cfg_.mode)));
  if (const std::string f = ar.get_string(key(prefix, "factor")); f != to_string(cfg_.factor))
    mismatch("factor", f, "srd.factor = " + std::string(to_string(cfg_.factor)));
  if (const auto w = ar.get<int64_t>(key(prefix, "window")); w != cfg_.window)
    mismatch("window", std::to_string(w), "srd.window = " + std::to_string(cfg_.window));
  if (const auto d = ar.get<int64_t>(key(prefix, "dim")); d != static_cast<int64_t>(dim_))
    mismatch("dim", std::to_string(d), "a subgoal layout of " + std::to_string(dim_) + " values");
  const auto head = ar.get<int64_t>(key(prefix, "head"));
  const auto count = ar.get<int64_t>(key(prefix, "count"));
  const auto pushes = ar.get<int64_t>(key(prefix, "pushes"));
  const int64_t cap = cfg_.mode == SrdMode::Asrd ? cfg_.window : 0;
  if (count < 0 || count > cap || pushes < count || head < 0 || (cap > 0 ? head >= cap : head != 0) ||
      (count < cap && head != count))
    throw CheckpointError("SRD checkpoint entries '" + key(prefix, "head") +
                          "', 'count', 'pushes' = " + std::to_string(head) + ", " + std::to_string(count) +
                          ", " + std::to_string(pushes) + " are inconsistent for a FIFO of " +
                          std::to_string(cap) + " (corrupt checkpoint)");
  // The fixed-size entries are checked before anything is copied, so a refused checkpoint changes nothing.
  const std::string& fifo = ar.get_bytes(key(prefix, "fifo"));
  const std::string& ek = ar.get_bytes(key(prefix, "eps_key"));
  const std::string& ed = ar.get_bytes(key(prefix, "eps_dim"));
  auto sized = [&](const char* name, size_t got, size_t want, const char* what) {
    if (got != want)
      throw CheckpointError("SRD checkpoint entry '" + key(prefix, name) + "' has " + std::to_string(got) +
                            " bytes, expected " + std::to_string(want) + " (" + what +
                            "; mismatched checkpoint)");
  };
  sized("fifo", fifo.size(), fifo_.size() * sizeof(float), "srd.window x subgoal dim floats");
  sized("eps_key", ek.size(), eps_key_.size() * sizeof(double), "one double per subgoal key");
  sized("eps_dim", ed.size(), eps_dim_.size() * sizeof(double), "one double per subgoal dimension");
  std::vector<double>* const targets[] = {&eps_key_, &eps_dim_};
  const std::string* const sources[] = {&ek, &ed};
  for (int t = 0; t < 2; ++t)
    for (size_t i = 0; i < targets[t]->size(); ++i) {
      double v;
      std::memcpy(&v, sources[t]->data() + i * sizeof(double), sizeof(double));
      if (!(std::isfinite(v) && v >= 0.0))
        throw CheckpointError("SRD checkpoint entry '" + key(prefix, t == 0 ? "eps_key" : "eps_dim") + "'[" +
                              std::to_string(i) + "] = " + format_double(v) +
                              " is not a threshold >= 0 (corrupt checkpoint)");
    }
  for (size_t i = 0; i < fifo_.size(); ++i) {
    float v;
    std::memcpy(&v, fifo.data() + i * sizeof(float), sizeof(float));
    if (!std::isfinite(v))  // push() never stores one; recompute() would hand it to the quantile
      throw CheckpointError("SRD checkpoint entry '" + key(prefix, "fifo") + "'[" + std::to_string(i) +
                            "] = " + format_double(v) +
                            " is not a finite subgoal error (corrupt checkpoint)");
  }
  ar.get_into(key(prefix, "fifo"), std::span<float>(fifo_));
  ar.get_into(key(prefix, "eps_key"), std::span<double>(eps_key_));
  ar.get_into(key(prefix, "eps_dim"), std::span<double>(eps_dim_));
  head_ = head;
  count_ = count;
  pushes_ = pushes;
}

}  // namespace finerl::hrl
