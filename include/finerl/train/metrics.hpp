#pragma once
// One row per evaluation (docs/usage.md, "The run folder"). The table is kept in memory (it is small: one row
// per evaluation) and rewritten whole and atomically after every evaluation, so metrics.csv / metrics.jsonl
// always match the last checkpoint after a resume (rows past the checkpoint are dropped and recomputed
// identically). Columns: the fixed ones of metric_columns() that are not wall-clock first, then the agent's
// update statistics in first-seen order, then the wall-clock columns (steps_per_s, wall_time_s), which are the
// only ones that differ between two runs with the same seed.
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "finerl/core/archive.hpp"

namespace finerl {

struct MetricRow {
  int64_t env_step = 0;
  double physical_time = 0.0;  // env_step * control period (s)
  int64_t episodes = 0;        // training episodes finished
  int64_t updates = 0;         // agent update() calls
  double eval_return_mean = 0.0, eval_return_std = 0.0, eval_length_mean = 0.0;
  double eval_success_rate = 0.0;  // NaN for tasks without a success notion
  double action_smoothness = 0.0;  // mean ||a_t - a_{t-1}||^2 over evaluation episodes
  double action_hf_share = 0.0;    // share of action spectral energy above train.hf_cutoff_hz
  double train_return_mean = 0.0;  // training episodes finished since the previous row (NaN if none)
  std::vector<std::pair<std::string, double>> stats;  // agent statistics averaged since the previous row
  double steps_per_s = 0.0, wall_time_s = 0.0;
};

// A fixed column: its name, its type and where its value lives in a MetricRow. This one table drives the
// CSV header and values, the JSON types and the checkpoint layout, so a column cannot be typed by position.
enum class ColumnKind {
  Count,  // an integer: written without a fraction, a JSON integer
  Real,   // a double: 10 significant digits in text, a JSON number or null (NaN / inf)
};
struct MetricColumn {
  const char* name;
  ColumnKind kind;
  int64_t MetricRow::*count;  // kind == Count
  double MetricRow::*real;    // kind == Real
  bool wall_clock;            // written after the agent's statistics; differs between identical runs
  double value(const MetricRow& r) const {
    return kind == ColumnKind::Count ? static_cast<double>(r.*count) : r.*real;
  }
};
std::span<const MetricColumn> metric_columns();

class MetricsTable {
 public:
  void add(MetricRow row) { rows_.push_back(std::move(row)); }
  const std::vector<MetricRow>& rows() const { return rows_; }
  std::vector<std::string> columns() const;
  std::string to_csv() const;
  std::string to_jsonl() const;
  // Writes <dir>/metrics.csv and <dir>/metrics.jsonl atomically.
  void write(const std::string& dir) const;
  void save(Archive& ar, const std::string& key) const;
  void load(const Archive& ar, const std::string& key);

 private:
  std::vector<MetricRow> rows_;
};

// Names of the wall-clock columns (excluded when comparing runs for determinism).
const std::vector<std::string>& wall_clock_columns();

}  // namespace finerl
