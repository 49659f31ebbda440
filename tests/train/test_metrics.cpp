#include <gtest/gtest.h>

#include <cmath>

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
