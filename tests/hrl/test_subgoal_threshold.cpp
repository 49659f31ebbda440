// SubgoalThreshold (fixed SRD and ASRD, "Subgoal Reachability in Goal Conditioned Hierarchical Reinforcement
// Learning", Algorithm 1, eq. (2)) and SrdConfig: the criterion and its strictness, multiplier scaling of eps0, the
// FIFO (eps0 until the N-th push, then the quantile of the last N errors, oldest dropped), per-key vs
// per-dimension on 2-D keys, checkpoints that continue identically, no allocation after construction, and every
// refused configuration value naming its key and range.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/config.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/hrl/subgoal_threshold.hpp"

// Allocation counter for the no-allocation test (counts only while enabled; every other test is unaffected).
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t n) {
  if (g_count_allocations.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// Not inlined: GCC's -Wmismatched-new-delete would otherwise pair the inlined free() with operator new.
[[gnu::noinline]] void operator delete(void* p) noexcept {
  std::free(p);
}
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace finerl::hrl {
namespace {

using goal::KeyedLayout;

template <class E, class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception of the given type";
  return "";
}

KeyedLayout platforms_layout() {  // as Platforms' subgoal space: position[2], velocity[2]
  return KeyedLayout::sorted({{"velocity", 2}, {"position", 2}});
}
KeyedLayout scalar_layout() {
  return KeyedLayout::sorted({{"x", 1}});
}
SrdConfig asrd(int64_t window, double q, SrdFactor factor = SrdFactor::PerKey) {
  SrdConfig c;
  c.mode = SrdMode::Asrd;
  c.window = window;
  c.q = q;
  c.factor = factor;
  return c;
}
std::vector<double> vec(std::span<const double> s) {
  return {s.begin(), s.end()};
}
// Pushes error d (goal = d, achieved = 0).
void push_error(SubgoalThreshold& t, std::vector<float> d) {
  const std::vector<float> zero(d.size(), 0.0f);
  t.push(d, zero);
}
bool reached(const SubgoalThreshold& t, std::vector<float> d) {  // achieved = 0, goal = d
  const std::vector<float> zero(d.size(), 0.0f);
  return t.achieved(zero, d);
}

TEST(SubgoalThreshold, FixedIsThePerKeyNormStrictly) {
  // eps0 = {0.625, 4} x 0.5: position 0.3125 = 5/16, the length of (3/16, 4/16); all exact in float and double.
  SrdConfig cfg;
  cfg.multiplier = 0.5;
  SubgoalThreshold t(platforms_layout(), {0.625, 4.0}, cfg);
  EXPECT_EQ(vec(t.initial_per_key()), (std::vector<double>{0.3125, 2.0}));
  EXPECT_EQ(vec(t.per_key()), (std::vector<double>{0.3125, 2.0}));
  EXPECT_EQ(vec(t.per_dimension()), (std::vector<double>{0.3125, 0.3125, 2.0, 2.0}));
  EXPECT_FALSE(reached(t, {0.1875f, 0.25f, 0.0f, 0.0f}));  // distance == eps: not achieved (strict <)
  EXPECT_TRUE(reached(t, {0.1875f, 0.2499f, 0.0f, 0.0f}));
  EXPECT_TRUE(reached(t, {-0.3f, 0.0f, 0.0f, 1.99f}));  // signs do not matter
  EXPECT_FALSE(reached(t, {0.0f, 0.0f, 0.0f, 2.0f}));   // the multiplier scales velocity too
  EXPECT_FALSE(reached(t, {0.0f, 0.0f, 1.5f, 1.5f}));   // a circle: the corner of the 2 x 2 box is outside
  // The same achieved/goal pair the other way round, and non-zero achieved values.
  const std::vector<float> a = {1.0f, 2.0f, 3.0f, 4.0f}, g = {1.1f, 2.1f, 3.5f, 4.5f};
  EXPECT_TRUE(t.achieved(a, g));
  EXPECT_TRUE(t.achieved(g, a));
  // Fixed: push is a no-op.
  for (int i = 0; i < 5; ++i) push_error(t, {9.0f, 9.0f, 9.0f, 9.0f});
  EXPECT_EQ(t.pushes(), 0);
  EXPECT_EQ(t.fifo_size(), 0);
  EXPECT_FALSE(t.adapted());
  EXPECT_EQ(vec(t.per_key()), (std::vector<double>{0.3125, 2.0}));
}

TEST(SubgoalThreshold, PlatformsDefaults) {
  const SubgoalThreshold t(platforms_layout(), {0.05, 0.2}, SrdConfig{});
  EXPECT_TRUE(reached(t, {0.03f, 0.039f, 0.1f, -0.1f}));
  EXPECT_FALSE(reached(t, {0.03f, 0.041f, 0.0f, 0.0f}));  // ||(0.03, 0.041)|| = 0.0508
  EXPECT_FALSE(reached(t, {0.0f, 0.0f, 0.15f, 0.15f}));   // ||(0.15, 0.15)|| = 0.212
  EXPECT_THROW(t.achieved(std::vector<float>(3), std::vector<float>(4)), UsageError);
}

TEST(SubgoalThreshold, FifoSwitchesExactlyAtTheNthPushAndDropsTheOldest) {
  SubgoalThreshold t(scalar_layout(), {0.25}, asrd(4, 0.5));
  const std::vector<float> d = {1.0f, -2.0f, 3.0f};
  for (size_t i = 0; i < d.size(); ++i) {  // pushes 1..N-1: still eps0
    push_error(t, {d[i]});
    EXPECT_EQ(t.pushes(), static_cast<int64_t>(i + 1));
    EXPECT_EQ(t.fifo_size(), static_cast<int64_t>(i + 1));
    EXPECT_FALSE(t.adapted());
    EXPECT_EQ(t.per_key()[0], 0.25);
    EXPECT_TRUE(reached(t, {0.2f}));
    EXPECT_FALSE(reached(t, {0.3f}));
  }
  push_error(t, {4.0f});  // the N-th push: median of |d| = {1, 2, 3, 4} = 2.5
  EXPECT_TRUE(t.adapted());
  EXPECT_EQ(t.fifo_size(), 4);
  EXPECT_EQ(t.per_key()[0], 2.5);
  EXPECT_EQ(t.per_dimension()[0], 2.5);
  EXPECT_TRUE(reached(t, {2.4f}));
  EXPECT_FALSE(reached(t, {2.5f}));  // strict
  EXPECT_FALSE(reached(t, {-2.5f}));
  push_error(t, {10.0f});  // drops 1: {2, 3, 4, 10} -> 3.5
  EXPECT_EQ(t.per_key()[0], 3.5);
  push_error(t, {0.5f});  // drops 2: {3, 4, 10, 0.5} -> 3.5
  EXPECT_EQ(t.per_key()[0], 3.5);
  push_error(t, {-7.0f});  // drops 3: {4, 10, 0.5, 7} -> 5.5 (|d|: the sign is irrelevant)
  EXPECT_EQ(t.per_key()[0], 5.5);
  push_error(t, {0.0f});  // drops 4: {10, 0.5, 7, 0} -> 3.75
  EXPECT_EQ(t.per_key()[0], 3.75);
  EXPECT_EQ(t.fifo_size(), 4);
  EXPECT_EQ(t.pushes(), 8);
  // d = goal - achieved, with achieved not zero.
  t.push(std::vector<float>{1.0f}, std::vector<float>{3.0f});  // |d| = 2: {0.5, 7, 0, 2} -> 1.25
  EXPECT_EQ(t.per_key()[0], 1.25);
}

TEST(SubgoalThreshold, QuantileLevel) {
  // q = 0.1 of |d| = 1..10 (N = 10): h = 0.9, 1 + 0.9 = 1.9; q = 0.25: h = 2.25 -> 3.25.
  SubgoalThreshold lo(scalar_layout(), {1.0}, asrd(10, 0.1));
  SubgoalThreshold mid(scalar_layout(), {1.0}, asrd(10, 0.25));
  for (int i = 10; i >= 1; --i) {
    push_error(lo, {static_cast<float>(i)});
    push_error(mid, {static_cast<float>(-i)});
  }
  EXPECT_DOUBLE_EQ(lo.per_key()[0], 1.9);
  EXPECT_DOUBLE_EQ(mid.per_key()[0], 3.25);
}

TEST(SubgoalThreshold, WindowOne) {
  SubgoalThreshold t(scalar_layout(), {0.5}, asrd(1, 0.1));
  EXPECT_TRUE(reached(t, {0.4f}));
  push_error(t, {2.0f});  // full at once: eps = |d| of the last push only
  EXPECT_TRUE(t.adapted());
  EXPECT_EQ(t.per_key()[0], 2.0);
  EXPECT_FALSE(reached(t, {2.0f}));  // the pushed pair itself is not achieved (strict)
  EXPECT_TRUE(reached(t, {1.9f}));
  push_error(t, {-0.75f});
  EXPECT_EQ(t.per_key()[0], 0.75);
  EXPECT_EQ(t.fifo_size(), 1);
  EXPECT_EQ(t.pushes(), 2);
}

TEST(SubgoalThreshold, PerKeyAndPerDimensionOnTwoDimensionalKeys) {
  // Errors (position | velocity): (3, 4 | 1, 0.5), (0, 1 | 0.25, 2), (6, 8 | 0.5, 1); medians (N = 3, q = 0.5).
  const std::vector<std::vector<float>> ds = {
      {3.0f, 4.0f, 1.0f, 0.5f}, {0.0f, 1.0f, 0.25f, 2.0f}, {6.0f, 8.0f, 0.5f, 1.0f}};
  SubgoalThreshold key(platforms_layout(), {0.05, 0.2}, asrd(3, 0.5, SrdFactor::PerKey));
  SubgoalThreshold dim(platforms_layout(), {0.05, 0.2}, asrd(3, 0.5, SrdFactor::PerDimension));
  // Before the FIFO is full both carry eps0; per_dimension applies it as a box.
  EXPECT_EQ(vec(dim.per_dimension()), (std::vector<double>{0.05, 0.05, 0.2, 0.2}));
  EXPECT_TRUE(reached(dim, {0.04f, 0.04f, 0.0f, 0.0f}));  // ||.|| = 0.057: a box, not a circle
  EXPECT_FALSE(reached(key, {0.04f, 0.04f, 0.0f, 0.0f}));
  for (const auto& d : ds) {
    push_error(key, d);
    push_error(dim, d);
  }
  // Per key: position norms {5, 1, 10} -> 5; velocity norms {sqrt 1.25, sqrt 4.0625, sqrt 1.25} -> sqrt 1.25.
  EXPECT_EQ(key.per_key()[0], 5.0);
  EXPECT_DOUBLE_EQ(key.per_key()[1], std::sqrt(1.25));
  EXPECT_EQ(key.per_dimension()[0], 5.0);
  EXPECT_EQ(key.per_dimension()[1], 5.0);
  EXPECT_DOUBLE_EQ(key.per_dimension()[3], std::sqrt(1.25));
  // Per dimension: {3, 0, 6} -> 3, {4, 1, 8} -> 4, {1, 0.25, 0.5} -> 0.5, {0.5, 2, 1} -> 1; per_key = max per key.
  EXPECT_EQ(vec(dim.per_dimension()), (std::vector<double>{3.0, 4.0, 0.5, 1.0}));
  EXPECT_EQ(vec(dim.per_key()), (std::vector<double>{4.0, 1.0}));
  // Where they disagree.
  EXPECT_TRUE(reached(key, {0.0f, 4.5f, 0.0f, 0.0f}));    // 4.5 < 5
  EXPECT_FALSE(reached(dim, {0.0f, 4.5f, 0.0f, 0.0f}));   // 4.5 >= 4
  EXPECT_TRUE(reached(key, {0.0f, 0.0f, 1.05f, 0.0f}));   // 1.05 < 1.118
  EXPECT_FALSE(reached(dim, {0.0f, 0.0f, 1.05f, 0.0f}));  // 1.05 >= 0.5
  EXPECT_TRUE(reached(key, {3.5f, 3.5f, 0.0f, 0.0f}));    // ||(3.5, 3.5)|| = 4.95 < 5
  EXPECT_FALSE(reached(dim, {3.5f, 3.5f, 0.0f, 0.0f}));   // 3.5 >= 3
  EXPECT_FALSE(reached(key, {3.5f, 3.5f, 1.2f, 0.0f}));   // every key must pass
  EXPECT_TRUE(reached(dim, {2.9f, 3.9f, 0.4f, 0.9f}));
  EXPECT_FALSE(reached(dim, {2.9f, 3.9f, 0.4f, 1.0f}));  // strict in every dimension
}

TEST(SubgoalThreshold, CheckpointContinuesIdentically) {
  for (SrdFactor factor : {SrdFactor::PerKey, SrdFactor::PerDimension})
    for (int before : {3, 12}) {  // saved before and after the FIFO filled (N = 5)
      const SrdConfig cfg = asrd(5, 0.25, factor);
      SubgoalThreshold a(platforms_layout(), {0.05, 0.2}, cfg);
      Rng rng(7);
      auto random_error = [&] {
        std::vector<float> d(4);
        for (auto& x : d) x = static_cast<float>(rng.normal(0.0, 0.3));
        return d;
      };
      for (int i = 0; i < before; ++i) push_error(a, random_error());
      Archive ar;
      a.save(ar, "agent/srd");
      const Archive back = Archive::deserialize(ar.serialize());
      SubgoalThreshold b(platforms_layout(), {0.05, 0.2}, cfg);
      b.load(back, "agent/srd");
      EXPECT_EQ(b.pushes(), a.pushes());
      EXPECT_EQ(b.fifo_size(), a.fifo_size());
      EXPECT_EQ(vec(b.per_dimension()), vec(a.per_dimension()));
      for (int i = 0; i < 12; ++i) {
        const auto d = random_error();
        push_error(a, d);
        push_error(b, d);
        ASSERT_EQ(vec(b.per_key()), vec(a.per_key())) << "push " << i;
        ASSERT_EQ(vec(b.per_dimension()), vec(a.per_dimension())) << "push " << i;
        const auto probe = random_error();
        EXPECT_EQ(reached(a, probe), reached(b, probe));
      }
      EXPECT_TRUE(b.adapted());
    }
  // Fixed mode round trip too.
  SubgoalThreshold f(platforms_layout(), {0.05, 0.2}, SrdConfig{});
  Archive ar;
  f.save(ar, "srd");
  SubgoalThreshold g(platforms_layout(), {0.05, 0.2}, SrdConfig{});
  g.load(ar, "srd");
  EXPECT_EQ(vec(g.per_key()), (std::vector<double>{0.05, 0.2}));
}

TEST(SubgoalThreshold, CheckpointOfAnotherConfigurationIsRefusedNamingTheEntry) {
  SubgoalThreshold a(platforms_layout(), {0.05, 0.2}, asrd(5, 0.25));
  for (int i = 0; i < 6; ++i) push_error(a, {0.1f * i, 0.0f, 0.0f, 0.0f});
  Archive ar;
  a.save(ar, "srd");
  auto refused = [&](SubgoalThreshold t, const Archive& from) {
    const std::vector<double> before = vec(t.per_dimension());
    const std::string m = error_of<CheckpointError>([&] { t.load(from, "srd"); });
    EXPECT_EQ(vec(t.per_dimension()), before) << "a refused load must change nothing";
    EXPECT_EQ(t.pushes(), 0);
    return m;
  };
  std::string m = refused(SubgoalThreshold(platforms_layout(), {0.05, 0.2}, asrd(6, 0.25)), ar);
  EXPECT_NE(m.find("'srd/window' = 5, but this run has srd.window = 6"), std::string::npos) << m;
  m = refused(SubgoalThreshold(platforms_layout(), {0.05, 0.2}, asrd(5, 0.25, SrdFactor::PerDimension)), ar);
  EXPECT_NE(m.find("'srd/factor' = per_key, but this run has srd.factor = per_dimension"), std::string::npos)
      << m;
  m = refused(SubgoalThreshold(platforms_layout(), {0.05, 0.2}, SrdConfig{}), ar);
  EXPECT_NE(m.find("'srd/mode' = asrd"), std::string::npos) << m;
  m = refused(
      SubgoalThreshold(KeyedLayout::sorted({{"position", 2}, {"velocity", 1}}), {0.05, 0.2}, asrd(5, 0.25)),
      ar);
  EXPECT_NE(m.find("'srd/dim' = 4"), std::string::npos) << m;

  Archive bad = ar;
  bad.put<int64_t>("srd/count", 9);
  m = refused(SubgoalThreshold(platforms_layout(), {0.05, 0.2}, asrd(5, 0.25)), bad);
  EXPECT_NE(m.find("inconsistent"), std::string::npos) << m;
  bad = ar;
  bad.put_vector<float>("srd/fifo", std::vector<float>(19));
  m = refused(SubgoalThreshold(platforms_layout(), {0.05, 0.2}, asrd(5, 0.25)), bad);
  EXPECT_NE(m.find("'srd/fifo' has 76 bytes, expected 80"), std::string::npos) << m;
  bad = ar;
  bad.put_vector<double>("srd/eps_key", {0.1, std::nan("")});
  m = refused(SubgoalThreshold(platforms_layout(), {0.05, 0.2}, asrd(5, 0.25)), bad);
  EXPECT_NE(m.find("'srd/eps_key'[1] = .nan"), std::string::npos) << m;
  bad = ar;
  std::vector<float> fifo(20, 0.1f);
  fifo[13] = std::numeric_limits<float>::infinity();  // recompute() would hand it to the quantile
  bad.put_vector<float>("srd/fifo", fifo);
  m = refused(SubgoalThreshold(platforms_layout(), {0.05, 0.2}, asrd(5, 0.25)), bad);
  EXPECT_NE(m.find("'srd/fifo'[13] = .inf is not a finite subgoal error"), std::string::npos) << m;
}

TEST(SubgoalThreshold, NoAllocationAfterConstruction) {
  for (SrdFactor factor : {SrdFactor::PerKey, SrdFactor::PerDimension}) {
    SubgoalThreshold t(platforms_layout(), {0.05, 0.2}, asrd(1000, 0.1, factor));
    std::vector<float> g(4), a(4, 0.0f);
    Rng rng(3);
    Archive ar;
    t.save(ar, "srd");
    g_allocations = 0;
    g_count_allocations = true;
    int hits = 0;
    for (int i = 0; i < 2500; ++i) {
      for (auto& x : g) x = static_cast<float>(rng.normal(0.0, 0.1));
      hits += t.achieved(a, g) ? 1 : 0;
      t.push(g, a);
    }
    g_count_allocations = false;
    t.load(ar, "srd");
    EXPECT_EQ(t.pushes(), 0);
    EXPECT_EQ(g_allocations.load(), 0);
    EXPECT_GT(hits, 0);
  }
}

TEST(SubgoalThreshold, RefusesBadPushes) {
  SubgoalThreshold t(platforms_layout(), {0.05, 0.2}, asrd(2, 0.5));
  push_error(t, {0.0f, 0.0f, 0.0f, 0.0f});
  std::string m = error_of<UsageError>([&] { t.push(std::vector<float>(3), std::vector<float>(4)); });
  EXPECT_NE(m.find("goal has 3 values, expected 4"), std::string::npos) << m;
  m = error_of<UsageError>([&] { push_error(t, {0.0f, NAN, 0.0f, 0.0f}); });
  EXPECT_NE(m.find("goal[1] - achieved[1] = .nan is not finite"), std::string::npos) << m;
  EXPECT_THROW(push_error(t, {0.0f, 0.0f, INFINITY, 0.0f}), UsageError);
  EXPECT_EQ(t.pushes(), 1);  // the refused pushes changed nothing
  EXPECT_EQ(t.fifo_size(), 1);
}

TEST(SubgoalThreshold, RefusesBadThresholds) {
  std::string m = error_of<ConfigError>([] { SubgoalThreshold(platforms_layout(), {0.05}, SrdConfig{}); });
  EXPECT_NE(m.find("subgoal thresholds has 1 values: must have one per key"), std::string::npos) << m;
  m = error_of<ConfigError>([] { SubgoalThreshold(platforms_layout(), {0.05, 0.0}, SrdConfig{}); });
  EXPECT_NE(m.find("subgoal thresholds[1] (velocity) = 0 is out of range: must be > 0"), std::string::npos)
      << m;
  SrdConfig bad;
  bad.q = 1.0;
  m = error_of<ConfigError>([&] { SubgoalThreshold(platforms_layout(), {0.05, 0.2}, bad); });
  EXPECT_EQ(m, "srd.q = 1 is out of range: must be in (0, 1)");
  bad = SrdConfig{};
  bad.window = 0;
  m = error_of<ConfigError>([&] { SubgoalThreshold(platforms_layout(), {0.05, 0.2}, bad); });
  EXPECT_EQ(m, "srd.window = 0 is out of range: must be >= 1");
  bad = SrdConfig{};
  bad.multiplier = -2.0;
  m = error_of<ConfigError>([&] { SubgoalThreshold(platforms_layout(), {0.05, 0.2}, bad); });
  EXPECT_EQ(m, "srd.multiplier = -2 is out of range: must be > 0");
}

TEST(SrdConfig, DefaultsAndValues) {
  const Config empty;
  const SrdConfig d = SrdConfig::from(empty);
  EXPECT_EQ(d.mode, SrdMode::Fixed);
  EXPECT_EQ(d.q, 0.1);
  EXPECT_EQ(d.window, 1000);
  EXPECT_EQ(d.multiplier, 1.0);
  EXPECT_EQ(d.factor, SrdFactor::PerKey);
  EXPECT_TRUE(d.push_truncated);
  EXPECT_EQ(empty.raw("srd.mode"), "fixed");  // defaults are recorded into the resolved config
  EXPECT_EQ(empty.raw("srd.factor"), "per_key");

  Config c;
  c.set("srd.mode", "asrd");
  c.set("srd.q", "0.25");
  c.set("srd.window", "50");
  c.set("srd.multiplier", "4");
  c.set("srd.factor", "per_dimension");
  c.set("srd.push_truncated", "false");
  const SrdConfig s = SrdConfig::from(c);
  EXPECT_EQ(s.mode, SrdMode::Asrd);
  EXPECT_EQ(s.q, 0.25);
  EXPECT_EQ(s.window, 50);
  EXPECT_EQ(s.multiplier, 4.0);
  EXPECT_EQ(s.factor, SrdFactor::PerDimension);
  EXPECT_FALSE(s.push_truncated);
  EXPECT_TRUE(c.unused_keys().empty());
  EXPECT_EQ(to_string(s.mode), "asrd");
  EXPECT_EQ(to_string(s.factor), "per_dimension");
}

TEST(SrdConfig, BadValuesNameTheKeyAndRange) {
  const std::vector<std::pair<std::pair<std::string, std::string>, std::string>> cases = {
      {{"srd.q", "0"}, "srd.q = 0 is out of range: must be in (0, 1)"},
      {{"srd.q", "1"}, "srd.q = 1 is out of range: must be in (0, 1)"},
      {{"srd.q", "-0.5"}, "srd.q = -0.5 is out of range: must be in (0, 1)"},
      {{"srd.window", "0"}, "srd.window = 0 is out of range: must be >= 1"},
      {{"srd.window", "2.5"}, "srd.window = 2.5 is not an integer"},
      {{"srd.multiplier", "-1"}, "srd.multiplier = -1 is out of range: must be > 0"},
      {{"srd.multiplier", "0"}, "srd.multiplier = 0 is out of range: must be > 0"},
      {{"srd.mode", "adaptive"}, "srd.mode = adaptive is not allowed: must be one of fixed, asrd"},
      {{"srd.factor", "box"}, "srd.factor = box is not allowed: must be one of per_key, per_dimension"},
      {{"srd.push_truncated", "sometimes"}, "srd.push_truncated = sometimes is not a boolean"},
  };
  for (const auto& [kv, want] : cases) {
    Config c;
    c.set(kv.first, kv.second);
    const std::string m = error_of<ConfigError>([&] { SrdConfig::from(c); });
    EXPECT_EQ(m.substr(0, want.size()), want) << kv.first << " = " << kv.second;
  }
}

}  // namespace
}  // namespace finerl::hrl
