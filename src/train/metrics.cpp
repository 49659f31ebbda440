#include "finerl/train/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace finerl {
namespace {
const std::vector<std::string> kFixed = {"env_step",         "physical_time",     "episodes",
                                         "updates",          "eval_return_mean",  "eval_return_std",
                                         "eval_length_mean", "eval_success_rate", "action_smoothness",
                                         "action_hf_share",  "train_return_mean"};

// Fixed 10 significant digits: identical runs give byte-identical text (exact values live in checkpoints).
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::vector<double> values(const MetricRow& r, const std::vector<std::string>& stat_cols) {
  std::vector<double> v = {static_cast<double>(r.env_step),
                           r.physical_time,
                           static_cast<double>(r.episodes),
                           static_cast<double>(r.updates),
                           r.eval_return_mean,
                           r.eval_return_std,
                           r.eval_length_mean,
                           r.eval_success_rate,
                           r.action_smoothness,
                           r.action_hf_share,
                           r.train_return_mean};
  for (const auto& c : stat_cols) {
    double x = std::nan("");
    for (const auto& [name, val] : r.stats)
      if (name == c) x = val;
    v.push_back(x);
  }
  v.push_back(r.steps_per_s);
  v.push_back(r.wall_time_s);
  return v;
}

std::vector<std::string> stat_columns(const std::vector<MetricRow>& rows) {
  std::vector<std::string> cols;
  for (const auto& r : rows)
    for (const auto& [name, _] : r.stats)
      if (std::find(cols.begin(), cols.end(), name) == cols.end()) cols.push_back(name);
  return cols;
}
}  // namespace

std::vector<std::string> MetricsTable::columns() const {
  auto cols = kFixed;
  for (auto& c : stat_columns(rows_)) cols.push_back(c);
  for (const auto& c : wall_clock_columns()) cols.push_back(c);
  return cols;
}

std::string MetricsTable::to_csv() const {
  const auto cols = columns();
  const auto stat_cols = stat_columns(rows_);
  std::ostringstream s;
  for (size_t i = 0; i < cols.size(); ++i) s << (i ? "," : "") << cols[i];
  s << "\n";
  for (const auto& r : rows_) {
    const auto v = values(r, stat_cols);
    for (size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << (i < 4 ? num(std::round(v[i])) : num(v[i]));
    s << "\n";
  }
  return s.str();
}

std::string MetricsTable::to_jsonl() const {
  const auto cols = columns();
  const auto stat_cols = stat_columns(rows_);
  std::ostringstream s;
  for (const auto& r : rows_) {
    const auto v = values(r, stat_cols);
    nlohmann::ordered_json j;
    for (size_t i = 0; i < v.size(); ++i) {
      if (i < 4)
        j[cols[i]] = static_cast<int64_t>(v[i]);
      else if (std::isfinite(v[i]))
        j[cols[i]] = v[i];
      else
        j[cols[i]] = nullptr;  // JSON has no NaN
    }
    s << j.dump() << "\n";
  }
  return s.str();
}

void MetricsTable::write(const std::string& dir) const {
  write_file_atomic(dir + "/metrics.csv", to_csv());
  write_file_atomic(dir + "/metrics.jsonl", to_jsonl());
}

// Structure (counters, stat names) as JSON; every double in a flat binary vector so values stay exact and
// NaN-safe.
void MetricsTable::save(Archive& ar, const std::string& key) const {
  nlohmann::json j = nlohmann::json::array();
  std::vector<double> flat;
  for (const auto& r : rows_) {
    nlohmann::json names = nlohmann::json::array();
    for (const auto& [n, v] : r.stats) names.push_back(n);
    j.push_back(
        {{"env_step", r.env_step}, {"episodes", r.episodes}, {"updates", r.updates}, {"stats", names}});
    for (double x :
         {r.physical_time, r.eval_return_mean, r.eval_return_std, r.eval_length_mean, r.eval_success_rate,
          r.action_smoothness, r.action_hf_share, r.train_return_mean, r.steps_per_s, r.wall_time_s})
      flat.push_back(x);
    for (const auto& [n, v] : r.stats) flat.push_back(v);
  }
  ar.put_string(key + "/rows", j.dump());
  ar.put_vector(key + "/values", flat);
}

void MetricsTable::load(const Archive& ar, const std::string& key) {
  const auto j = nlohmann::json::parse(ar.get_string(key + "/rows"));
  const auto flat = ar.get_vector<double>(key + "/values");
  rows_.clear();
  size_t k = 0;
  auto next = [&] {
    if (k >= flat.size()) throw CheckpointError("metrics in checkpoint are inconsistent");
    return flat[k++];
  };
  for (const auto& row : j) {
    MetricRow r;
    r.env_step = row["env_step"].get<int64_t>();
    r.episodes = row["episodes"].get<int64_t>();
    r.updates = row["updates"].get<int64_t>();
    r.physical_time = next();
    r.eval_return_mean = next();
    r.eval_return_std = next();
    r.eval_length_mean = next();
    r.eval_success_rate = next();
    r.action_smoothness = next();
    r.action_hf_share = next();
    r.train_return_mean = next();
    r.steps_per_s = next();
    r.wall_time_s = next();
    for (const auto& n : row["stats"]) r.stats.emplace_back(n.get<std::string>(), next());
    rows_.push_back(std::move(r));
  }
}

}  // namespace finerl
