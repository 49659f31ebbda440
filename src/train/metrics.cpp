#include "finerl/train/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace finerl {
namespace {
using K = ColumnKind;
constexpr MetricColumn count_col(const char* name, int64_t MetricRow::*f) {
  return {name, K::Count, f, nullptr, false};
}
constexpr MetricColumn real_col(const char* name, double MetricRow::*f, bool wall_clock = false) {
  return {name, K::Real, nullptr, f, wall_clock};
}
// Order of the CSV columns. The reals, in this order, are also the checkpoint's flat value vector (so the
// layout of checkpoints written before this table existed is unchanged).
constexpr MetricColumn kColumns[] = {
    count_col("env_step", &MetricRow::env_step),
    real_col("physical_time", &MetricRow::physical_time),
    count_col("episodes", &MetricRow::episodes),
    count_col("updates", &MetricRow::updates),
    real_col("eval_return_mean", &MetricRow::eval_return_mean),
    real_col("eval_return_std", &MetricRow::eval_return_std),
    real_col("eval_length_mean", &MetricRow::eval_length_mean),
    real_col("eval_success_rate", &MetricRow::eval_success_rate),
    real_col("action_smoothness", &MetricRow::action_smoothness),
    real_col("action_hf_share", &MetricRow::action_hf_share),
    real_col("train_return_mean", &MetricRow::train_return_mean),
    real_col("steps_per_s", &MetricRow::steps_per_s, /*wall_clock=*/true),
    real_col("wall_time_s", &MetricRow::wall_time_s, /*wall_clock=*/true),
};

// Fixed 10 significant digits: identical runs give byte-identical text (exact values live in checkpoints).
std::string num(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::vector<std::string> stat_columns(const std::vector<MetricRow>& rows) {
  std::vector<std::string> cols;
  for (const auto& r : rows)
    for (const auto& [name, _] : r.stats)
      if (std::find(cols.begin(), cols.end(), name) == cols.end()) cols.push_back(name);
  return cols;
}

double stat_value(const MetricRow& r, const std::string& name) {
  for (const auto& [n, v] : r.stats)
    if (n == name) return v;
  return std::nan("");
}

// Visits one row's cells in column order: fixed(col) for a fixed column, stat(name, value) for a statistic.
template <class Fixed, class Stat>
void for_each_cell(const MetricRow& r, const std::vector<std::string>& stat_cols, Fixed fixed, Stat stat) {
  for (const auto& c : kColumns)
    if (!c.wall_clock) fixed(c);
  for (const auto& s : stat_cols) stat(s, stat_value(r, s));
  for (const auto& c : kColumns)
    if (c.wall_clock) fixed(c);
}
}  // namespace

std::span<const MetricColumn> metric_columns() {
  return kColumns;
}

const std::vector<std::string>& wall_clock_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& c : kColumns)
      if (c.wall_clock) n.emplace_back(c.name);
    return n;
  }();
  return names;
}

std::vector<std::string> MetricsTable::columns() const {
  std::vector<std::string> cols;
  MetricRow none;
  for_each_cell(
      none, stat_columns(rows_), [&](const MetricColumn& c) { cols.emplace_back(c.name); },
      [&](const std::string& s, double) { cols.push_back(s); });
  return cols;
}

std::string MetricsTable::to_csv() const {
  const auto cols = columns();
  const auto stat_cols = stat_columns(rows_);
  std::ostringstream s;
  for (size_t i = 0; i < cols.size(); ++i) s << (i ? "," : "") << cols[i];
  s << "\n";
  for (const auto& r : rows_) {
    bool first = true;
    auto cell = [&](const std::string& text) {
      s << (first ? "" : ",") << text;
      first = false;
    };
    for_each_cell(
        r, stat_cols,
        [&](const MetricColumn& c) {
          cell(c.kind == K::Count ? std::to_string(r.*c.count) : num(r.*c.real));
        },
        [&](const std::string&, double v) { cell(num(v)); });
    s << "\n";
  }
  return s.str();
}

std::string MetricsTable::to_jsonl() const {
  const auto stat_cols = stat_columns(rows_);
  std::ostringstream s;
  auto real = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; };  // no NaN
  for (const auto& r : rows_) {
    nlohmann::ordered_json j;
    for_each_cell(
        r, stat_cols,
        [&](const MetricColumn& c) {
          j[c.name] = c.kind == K::Count ? nlohmann::ordered_json(r.*c.count) : real(r.*c.real);
        },
        [&](const std::string& name, double v) { j[name] = real(v); });
    s << j.dump() << "\n";
  }
  return s.str();
}

void MetricsTable::write(const std::string& dir) const {
  write_file_atomic(dir + "/metrics.csv", to_csv());
  write_file_atomic(dir + "/metrics.jsonl", to_jsonl());
}

// Structure (counts, stat names) as JSON; every double in a flat binary vector so values stay exact and
// NaN-safe: per row the Real columns in table order, then the row's statistics.
void MetricsTable::save(Archive& ar, const std::string& key) const {
  nlohmann::json j = nlohmann::json::array();
  std::vector<double> flat;
  for (const auto& r : rows_) {
    nlohmann::json row;
    for (const auto& c : kColumns) {
      if (c.kind == K::Count)
        row[c.name] = r.*c.count;
      else
        flat.push_back(r.*c.real);
    }
    nlohmann::json names = nlohmann::json::array();
    for (const auto& [n, v] : r.stats) names.push_back(n), flat.push_back(v);
    row["stats"] = names;
    j.push_back(row);
  }
  ar.put_string(key + "/rows", j.dump());
  ar.put_vector(key + "/values", flat);
}

void MetricsTable::load(const Archive& ar, const std::string& key) {
  const auto flat = ar.get_vector<double>(key + "/values");
  std::vector<MetricRow> rows;
  size_t k = 0;
  auto next = [&] {
    if (k >= flat.size()) throw CheckpointError("metrics in checkpoint are inconsistent (too few values)");
    return flat[k++];
  };
  try {
    const auto j = nlohmann::json::parse(ar.get_string(key + "/rows"));
    for (const auto& row : j) {
      MetricRow r;
      for (const auto& c : kColumns) {
        if (c.kind == K::Count)
          r.*c.count = row.at(c.name).get<int64_t>();
        else
          r.*c.real = next();
      }
      for (const auto& n : row.at("stats")) r.stats.emplace_back(n.get<std::string>(), next());
      rows.push_back(std::move(r));
    }
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointError(std::string("metrics in checkpoint are malformed: ") + e.what());
  }
  if (k != flat.size()) throw CheckpointError("metrics in checkpoint are inconsistent (too many values)");
  rows_ = std::move(rows);
}

}  // namespace finerl
