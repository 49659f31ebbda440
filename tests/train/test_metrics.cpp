#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "finerl/train/metrics.hpp"

using namespace finerl;

TEST(Metrics, ColumnsAreFixedThenStatsThenWallClock) {
  MetricsTable t;
  MetricRow a;
  a.env_step = 0;
  t.add(a);
  MetricRow b;
  b.env_step = 100;
  b.stats = {{"critic_loss", 1.5}, {"actor_loss", -2.0}};
  t.add(b);
  const auto cols = t.columns();
  ASSERT_GE(cols.size(), 15u);
  EXPECT_EQ(cols[0], "env_step");
  EXPECT_EQ(cols[10], "train_return_mean");
  EXPECT_EQ(cols[11], "critic_loss");
  EXPECT_EQ(cols[12], "actor_loss");
  EXPECT_EQ(cols[cols.size() - 2], "steps_per_s");
  EXPECT_EQ(cols.back(), "wall_time_s");
  const std::string csv = t.to_csv();
  // The first row has no stats: NaN in those columns.
  EXPECT_NE(csv.find("\n0,"), std::string::npos);
  EXPECT_NE(csv.find(",nan,nan,"), std::string::npos);
  EXPECT_NE(t.to_jsonl().find("\"critic_loss\":1.5"), std::string::npos);
  EXPECT_NE(t.to_jsonl().find("\"critic_loss\":null"), std::string::npos);
}

TEST(Metrics, ArchiveRoundTripIsExact) {
  MetricsTable t;
  for (int i = 0; i < 3; ++i) {
    MetricRow r;
    r.env_step = i * 10;
    r.eval_return_mean = -1234.56789012345 + i;
    r.eval_success_rate = std::nan("");
    r.stats = {{"x", 0.1 * i}};
    t.add(r);
  }
  Archive ar;
  t.save(ar, "m");
  MetricsTable u;
  u.load(Archive::deserialize(ar.serialize()), "m");
  EXPECT_EQ(t.to_csv(), u.to_csv());
  EXPECT_EQ(u.rows()[2].eval_return_mean, t.rows()[2].eval_return_mean);
  EXPECT_TRUE(std::isnan(u.rows()[1].eval_success_rate));
}

namespace {
// A row whose every field holds a distinct value; reals are non-integers so any rounding shows.
MetricRow distinct_row(int i) {
  MetricRow r;
  int64_t n = 1000 * (i + 1);
  double x = 0.5 + i;
  for (const auto& c : metric_columns()) {
    if (c.kind == ColumnKind::Count)
      r.*c.count = ++n;
    else
      r.*c.real = (x += 0.125);
  }
  r.stats = {{"critic_loss", x + 0.25}, {"actor_loss", -x - 0.375}};
  return r;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(cur);
  return out;
}
}  // namespace

TEST(Metrics, EveryColumnRoundTripsThroughCsvJsonAndArchive) {
  MetricsTable t;
  for (int i = 0; i < 3; ++i) t.add(distinct_row(i));
  const auto cols = t.columns();
  ASSERT_EQ(cols.size(), metric_columns().size() + 2);

  // CSV: every cell parses back to the field's exact value (all chosen values are short binary fractions).
  std::istringstream csv(t.to_csv());
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(split(line), cols);
  for (const auto& r : t.rows()) {
    ASSERT_TRUE(std::getline(csv, line));
    const auto cells = split(line);
    ASSERT_EQ(cells.size(), cols.size());
    for (size_t i = 0; i < cols.size(); ++i) {
      double want = std::nan("");
      for (const auto& c : metric_columns())
        if (cols[i] == c.name) want = c.value(r);
      for (const auto& [n, v] : r.stats)
        if (cols[i] == n) want = v;
      EXPECT_EQ(std::stod(cells[i]), want) << cols[i];
      if (std::fmod(want, 1.0) != 0.0) {
        EXPECT_NE(cells[i].find('.'), std::string::npos) << cols[i];
      }
    }
  }

  // JSONL: counts are JSON integers, reals JSON floats with their exact value.
  std::istringstream jl(t.to_jsonl());
  for (const auto& r : t.rows()) {
    ASSERT_TRUE(std::getline(jl, line));
    const auto j = nlohmann::json::parse(line);
    ASSERT_EQ(j.size(), cols.size());
    for (const auto& c : metric_columns()) {
      if (c.kind == ColumnKind::Count) {
        ASSERT_TRUE(j.at(c.name).is_number_integer()) << c.name;
        EXPECT_EQ(j.at(c.name).get<int64_t>(), r.*c.count) << c.name;
      } else {
        ASSERT_TRUE(j.at(c.name).is_number_float()) << c.name;
        EXPECT_EQ(j.at(c.name).get<double>(), r.*c.real) << c.name;
      }
    }
    EXPECT_EQ(j.at("actor_loss").get<double>(), r.stats[1].second);
  }

  // Archive: every field exact.
  Archive ar;
  t.save(ar, "m");
  MetricsTable u;
  u.load(Archive::deserialize(ar.serialize()), "m");
  ASSERT_EQ(u.rows().size(), t.rows().size());
  for (size_t i = 0; i < t.rows().size(); ++i) {
    for (const auto& c : metric_columns()) EXPECT_EQ(c.value(u.rows()[i]), c.value(t.rows()[i])) << c.name;
    EXPECT_EQ(u.rows()[i].stats, t.rows()[i].stats);
  }
}

TEST(Metrics, PhysicalTimeIsNotRounded) {
  MetricsTable t;
  MetricRow r;
  r.env_step = 10;
  r.physical_time = 0.5;  // Pendulum, eval every 10 steps of 0.05 s
  t.add(r);
  EXPECT_NE(t.to_csv().find("\n10,0.5,"), std::string::npos) << t.to_csv();
  EXPECT_NE(t.to_jsonl().find("\"physical_time\":0.5"), std::string::npos) << t.to_jsonl();
}

TEST(Metrics, WallClockColumnsComeFromTheTable) {
  EXPECT_EQ(wall_clock_columns(), (std::vector<std::string>{"steps_per_s", "wall_time_s"}));
}

TEST(Metrics, CorruptArchiveIsACheckpointError) {
  MetricsTable t;
  t.add(distinct_row(0));
  Archive ar;
  t.save(ar, "m");
  auto values = ar.get_vector<double>("m/values");
  values.push_back(1.0);
  ar.put_vector("m/values", values);
  MetricsTable u;
  EXPECT_THROW(u.load(ar, "m"), CheckpointError);
  ar.put_string("m/rows", "[{\"env_step\": 1}]");
  EXPECT_THROW(u.load(ar, "m"), CheckpointError);
}
