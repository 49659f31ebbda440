// Replay buffer tests: ring wraparound, window cuts and the previous-step rule against an independent
// reference model (the list of every pushed step), uniformity of the start distributions, checkpoint round
// trips and the no-allocation guarantee of repeated sampling.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {
namespace {

// A pushed step, with values derived from its logical index so every field can be recomputed from the index
// alone.
struct Rec {
  std::vector<float> obs, action, behaviour, final_obs;
  float reward;
  bool terminated, episode_end, flagged;
};

constexpr int kObs = 2, kAct = 1, kBeh = 1;

Rec make_rec(int64_t i, bool end, bool term, bool flagged) {
  const float v = static_cast<float>(i);
  Rec r{{v, v + 0.25f}, {10 * v}, {-v}, {}, 0.5f * v, term, end, flagged};
  if (end) r.final_obs = {1000 + v, 1000.25f + v};
  return r;
}

// Buffer plus reference model.
struct Fixture {
  explicit Fixture(int64_t capacity, int64_t final_cap = 0)
      : buf({capacity, kObs, kAct, kBeh, final_cap}), cap(capacity) {}
  void push(bool end = false, bool term = false, bool flagged = true) {
    Rec r = make_rec(static_cast<int64_t>(recs.size()), end, term, flagged);
    StepRecord s{r.obs, r.action, r.reward, r.terminated, r.episode_end, r.final_obs, r.behaviour, r.flagged};
    buf.push(s);
    recs.push_back(std::move(r));
  }
  int64_t total() const { return static_cast<int64_t>(recs.size()); }
  int64_t oldest() const { return std::max<int64_t>(0, total() - cap); }
  // One past the newest step with a known next obs.
  int64_t end() const { return total() == 0 ? 0 : (recs.back().episode_end ? total() : total() - 1); }
  const Rec& at(int64_t i) const { return recs[static_cast<size_t>(i)]; }
  std::vector<float> next_obs(int64_t i) const { return at(i).episode_end ? at(i).final_obs : at(i + 1).obs; }

  ReplayBuffer buf;
  int64_t cap;
  std::vector<Rec> recs;
};

std::vector<float> row(const std::vector<float>& v, size_t r, size_t width) {
  return {v.begin() + static_cast<std::ptrdiff_t>(r * width),
          v.begin() + static_cast<std::ptrdiff_t>((r + 1) * width)};
}

// Checks one sampled window against the reference model, all fields including zero padding.
void check_window(const Fixture& f, const WindowBatch& w, int b, int want_len) {
  const size_t B = static_cast<size_t>(b), N = static_cast<size_t>(w.max_len);
  const int64_t j = w.start[B];
  ASSERT_GE(j, f.oldest());
  ASSERT_LT(j, f.end());
  // Expected length: cut at the first episode end, at the newest step without a known next obs, at want_len.
  int64_t L = 1;
  while (L < want_len && !f.at(j + L - 1).episode_end && j + L < f.end()) ++L;
  ASSERT_EQ(w.length[B], L) << "start " << j;
  for (size_t k = 0; k < N; ++k) {
    const bool in = static_cast<int64_t>(k) < L;
    const int64_t i = j + static_cast<int64_t>(k);
    EXPECT_EQ(w.mask[B * N + k], in ? 1.f : 0.f);
    EXPECT_EQ(row(w.action, B * N + k, kAct), in ? f.at(i).action : std::vector<float>(kAct));
    EXPECT_EQ(row(w.behaviour, B * N + k, kBeh), in ? f.at(i).behaviour : std::vector<float>(kBeh));
    EXPECT_EQ(w.reward[B * N + k], in ? f.at(i).reward : 0.f);
    EXPECT_EQ(w.flagged[B * N + k], in && f.at(i).flagged ? 1.f : 0.f);
  }
  for (size_t k = 0; k <= N; ++k) {  // obs has max_len + 1 rows: s_j .. s_{j+L-1}, the next obs, then zeros
    const int64_t kk = static_cast<int64_t>(k);
    const std::vector<float> want = kk < L    ? f.at(j + kk).obs
                                    : kk == L ? f.next_obs(j + L - 1)
                                              : std::vector<float>(kObs);
    EXPECT_EQ(row(w.obs, B * (N + 1) + k, kObs), want) << "start " << j << " row " << k;
  }
  const Rec& last = f.at(j + L - 1);
  EXPECT_EQ(w.terminal[B], last.terminated ? 1.f : 0.f);
  EXPECT_EQ(w.episode_end[B], last.episode_end ? 1.f : 0.f);
  const bool prev = j - 1 >= f.oldest() && !f.at(j - 1).episode_end;
  ASSERT_EQ(w.has_prev[B], prev ? 1.f : 0.f) << "start " << j;
  EXPECT_EQ(row(w.prev_obs, B, kObs), prev ? f.at(j - 1).obs : std::vector<float>(kObs));
  EXPECT_EQ(row(w.prev_action, B, kAct), prev ? f.at(j - 1).action : std::vector<float>(kAct));
  EXPECT_EQ(row(w.prev_behaviour, B, kBeh), prev ? f.at(j - 1).behaviour : std::vector<float>(kBeh));
}

void check_transitions(const Fixture& f, const TransitionBatch& t) {
  for (size_t b = 0; b < static_cast<size_t>(t.batch); ++b) {
    const int64_t i = t.index[b];
    ASSERT_GE(i, f.oldest());
    ASSERT_LT(i, f.end());
    EXPECT_EQ(row(t.obs, b, kObs), f.at(i).obs);
    EXPECT_EQ(row(t.action, b, kAct), f.at(i).action);
    EXPECT_EQ(row(t.behaviour, b, kBeh), f.at(i).behaviour);
    EXPECT_EQ(row(t.next_obs, b, kObs), f.next_obs(i));
    EXPECT_EQ(t.reward[b], f.at(i).reward);
    EXPECT_EQ(t.terminal[b], f.at(i).terminated ? 1.f : 0.f);
  }
}

std::set<int64_t> sampled_starts(const ReplayBuffer& buf, bool flagged, int draws, uint64_t seed = 1) {
  Rng rng(seed);
  WindowBatch w;
  buf.sample_windows({draws, 1, {}, flagged}, rng, w);
  return {w.start.begin(), w.start.end()};
}

TEST(Replay, WraparoundKeepsNewestAndExcludesNewestWithoutNextObs) {
  Fixture f(5);
  for (int i = 0; i < 12; ++i) f.push();
  EXPECT_EQ(f.buf.size(), 5);
  EXPECT_EQ(f.buf.capacity(), 5);
  // Steps 7..11 are stored; 11 is the newest and its next obs is unknown, so 7..10 are sampleable.
  EXPECT_EQ(sampled_starts(f.buf, false, 400), (std::set<int64_t>{7, 8, 9, 10}));
  Rng rng(3);
  TransitionBatch t;
  f.buf.sample_transitions(400, rng, t);
  check_transitions(f, t);
  EXPECT_EQ(std::set<int64_t>(t.index.begin(), t.index.end()), (std::set<int64_t>{7, 8, 9, 10}));
  // Once the newest step ends its episode its stored final obs makes it sampleable.
  f.push(true, false);
  EXPECT_EQ(sampled_starts(f.buf, false, 400), (std::set<int64_t>{8, 9, 10, 11, 12}));
  f.buf.sample_transitions(400, rng, t);
  check_transitions(f, t);
}

TEST(Replay, CanSampleNeedsAKnownNextObs) {
  Fixture f(4);
  EXPECT_FALSE(f.buf.can_sample());
  f.push();
  EXPECT_FALSE(f.buf.can_sample());
  Rng rng(1);
  TransitionBatch t;
  EXPECT_THROW(f.buf.sample_transitions(1, rng, t), UsageError);
  f.push();
  EXPECT_TRUE(f.buf.can_sample());
  Fixture g(4);
  g.push(true, true);  // a one-step episode: its final obs is known at once
  EXPECT_TRUE(g.buf.can_sample());
}

TEST(Replay, WindowsCutAtEpisodeEndAndNewestStep) {
  Fixture f(100);
  f.push();
  f.push();
  f.push(true, true);  // episode 0..2, terminal
  for (int i = 0; i < 4; ++i) f.push();
  f.push(true, false);  // episode 3..7, truncated
  f.push();
  f.push();  // 8, 9: 9 is the newest, next obs unknown
  Rng rng(5);
  WindowBatch w;
  f.buf.sample_windows({2000, 4}, rng, w);
  std::map<int64_t, int> len;
  for (int b = 0; b < w.batch; ++b) {
    check_window(f, w, b, 4);
    len[w.start[static_cast<size_t>(b)]] = w.length[static_cast<size_t>(b)];
  }
  const std::map<int64_t, int> want{{0, 3}, {1, 2}, {2, 1}, {3, 4}, {4, 4}, {5, 3}, {6, 2}, {7, 1}, {8, 1}};
  EXPECT_EQ(len, want);
  // Terminal vs truncated: the window starting at 2 ends in a terminal, the one starting at 7 in a
  // truncation.
  for (int b = 0; b < w.batch; ++b) {
    const size_t B = static_cast<size_t>(b);
    if (w.start[B] == 2) {
      EXPECT_EQ(w.terminal[B], 1.f);
    }
    if (w.start[B] == 7) {
      EXPECT_EQ(w.terminal[B], 0.f);
      EXPECT_EQ(w.episode_end[B], 1.f);
      EXPECT_EQ(row(w.obs, B * 5 + 1, kObs),
                f.at(7).final_obs);  // stored final obs, not the next episode's s_0
    }
    if (w.start[B] == 8) {
      EXPECT_EQ(row(w.obs, B * 5 + 1, kObs), f.at(9).obs);
    }
  }
}

TEST(Replay, PreviousStepRule) {
  Fixture f(6);
  f.push();
  f.push(true, true);  // 0, 1
  f.push();
  f.push();
  f.push();  // 2, 3, 4 (4 newest)
  Rng rng(2);
  WindowBatch w;
  f.buf.sample_windows({500, 2}, rng, w);
  std::map<int64_t, float> prev;
  for (int b = 0; b < w.batch; ++b) {
    check_window(f, w, b, 2);
    prev[w.start[static_cast<size_t>(b)]] = w.has_prev[static_cast<size_t>(b)];
  }
  // 0: nothing before it; 2: the step before ended an episode.
  EXPECT_EQ(prev, (std::map<int64_t, float>{{0, 0.f}, {1, 1.f}, {2, 0.f}, {3, 1.f}}));
  for (int i = 0; i < 5; ++i) f.push();  // 5..9 in one episode; 4..9 stored, 3 overwritten
  f.buf.sample_windows({500, 2}, rng, w);
  prev.clear();
  for (int b = 0; b < w.batch; ++b) {
    check_window(f, w, b, 2);
    prev[w.start[static_cast<size_t>(b)]] = w.has_prev[static_cast<size_t>(b)];
  }
  // 4 is the oldest stored step: its predecessor 3 (same episode) was overwritten, so no prev.
  EXPECT_EQ(prev, (std::map<int64_t, float>{{4, 0.f}, {5, 1.f}, {6, 1.f}, {7, 1.f}, {8, 1.f}}));
}

TEST(Replay, RandomScenarioMatchesReferenceModel) {
  // Random episode ends, terminals, flags and per-sample lengths, across many wraparounds; every field is
  // checked.
  Fixture f(37, 3);  // tiny final-obs ring: forces growth
  Rng gen(11), rng(12);
  WindowBatch w;
  TransitionBatch t;
  std::vector<int32_t> lengths(64);
  for (int step = 0; step < 400; ++step) {
    const bool end = gen.bernoulli(0.15);
    f.push(end, end && gen.bernoulli(0.5), gen.bernoulli(0.4));
    if (!f.buf.can_sample() || step % 7 != 0) continue;
    for (auto& l : lengths) l = static_cast<int32_t>(1 + gen.below(6));
    f.buf.sample_windows({64, 6, lengths}, rng, w);
    for (int b = 0; b < 64; ++b) check_window(f, w, b, lengths[static_cast<size_t>(b)]);
    f.buf.sample_transitions(64, rng, t);
    check_transitions(f, t);
  }
}

TEST(Replay, FinalObsRingGrowsWhenAllSlotsAreLive) {
  Fixture f(10, 2);
  for (int i = 0; i < 25; ++i) f.push(true, i % 2 == 0);  // every step ends an episode: 10 live final obs
  EXPECT_GT(f.buf.memory_bytes(), 0u);
  Rng rng(4);
  TransitionBatch t;
  f.buf.sample_transitions(300, rng, t);
  check_transitions(f, t);
  EXPECT_EQ(std::set<int64_t>(t.index.begin(), t.index.end()).size(), 10u);
  // With enough slots the ring is reused and never grows.
  Fixture g(10, 10);
  const size_t before = g.buf.memory_bytes();
  for (int i = 0; i < 100; ++i) g.push(true, false);
  EXPECT_EQ(g.buf.memory_bytes(), before);
  g.buf.sample_transitions(300, rng, t);
  check_transitions(g, t);
}

// Chi-square statistic of observed counts against a uniform distribution over `support`.
double chi_square(const std::map<int64_t, int>& counts, const std::set<int64_t>& support, int draws) {
  const double e = static_cast<double>(draws) / static_cast<double>(support.size());
  double chi = 0;
  for (int64_t s : support) {
    const auto it = counts.find(s);
    const double o = it == counts.end() ? 0.0 : it->second;
    chi += (o - e) * (o - e) / e;
  }
  return chi;
}
// Chi-square with k-1 degrees of freedom has mean k-1 and sd sqrt(2(k-1)); 6 sd above the mean is a
// false-alarm rate below 1e-6, while a 10 % bias on one cell at these sample sizes already adds far more than
// that.
double chi_bound(size_t k) {
  return static_cast<double>(k - 1) + 6.0 * std::sqrt(2.0 * static_cast<double>(k - 1));
}

TEST(Replay, FlaggedStartsAreUniformOverFlaggedSteps) {
  Fixture f(50);
  Rng gen(9);
  std::set<int64_t> flagged;
  for (int i = 0; i < 80; ++i) {  // wraps: steps 30..79 stored
    const bool fl = gen.bernoulli(0.3);
    f.push(gen.bernoulli(0.1), false, fl);
  }
  for (int64_t i = f.oldest(); i < f.end(); ++i)
    if (f.at(i).flagged) flagged.insert(i);
  ASSERT_GT(flagged.size(), 5u);
  const int draws = 40000;
  Rng rng(21);
  WindowBatch w;
  f.buf.sample_windows({draws, 3, {}, true}, rng, w);
  std::map<int64_t, int> counts;
  for (int b = 0; b < draws; ++b) {
    const int64_t j = w.start[static_cast<size_t>(b)];
    ASSERT_TRUE(flagged.count(j)) << "start " << j << " is not a flagged sampleable step";
    ++counts[j];
  }
  EXPECT_EQ(counts.size(), flagged.size());
  EXPECT_LT(chi_square(counts, flagged, draws), chi_bound(flagged.size()));
}

TEST(Replay, TransitionsAreUniform) {
  Fixture f(30);
  for (int i = 0; i < 47; ++i) f.push(i % 9 == 8);
  std::set<int64_t> support;
  for (int64_t i = f.oldest(); i < f.end(); ++i) support.insert(i);
  const int draws = 30000;
  Rng rng(8);
  TransitionBatch t;
  f.buf.sample_transitions(draws, rng, t);
  std::map<int64_t, int> counts;
  for (int64_t i : t.index) ++counts[i];
  EXPECT_EQ(counts.size(), support.size());
  EXPECT_LT(chi_square(counts, support, draws), chi_bound(support.size()));
}

TEST(Replay, FlaggedStartsErrorWithoutFlaggedSampleableStep) {
  Fixture f(10);
  for (int i = 0; i < 5; ++i) f.push(false, false, false);
  Rng rng(1);
  WindowBatch w;
  EXPECT_THROW(f.buf.sample_windows({4, 2, {}, true}, rng, w), UsageError);
  f.push(false, false, true);  // flagged, but the newest step: next obs unknown
  EXPECT_THROW(f.buf.sample_windows({4, 2, {}, true}, rng, w), UsageError);
  f.push(false, false, false);
  EXPECT_EQ(sampled_starts(f.buf, true, 50), (std::set<int64_t>{5}));
  for (int i = 0; i < 10; ++i) f.push(false, false, false);  // the flagged step is overwritten
  EXPECT_THROW(f.buf.sample_windows({4, 2, {}, true}, rng, w), UsageError);
}

TEST(Replay, RejectsBadInput) {
  EXPECT_THROW(ReplayBuffer({0, 2, 1}), ConfigError);
  EXPECT_THROW(ReplayBuffer({10, 0, 1}), ConfigError);
  EXPECT_THROW(ReplayBuffer({10, 2, 1, -1}), ConfigError);
  Fixture f(10);
  std::vector<float> o(kObs), a(kAct), b(kBeh), bad(3);
  EXPECT_THROW(f.buf.push({bad, a, 0, false, false, {}, b}), UsageError);
  EXPECT_THROW(f.buf.push({o, bad, 0, false, false, {}, b}), UsageError);
  EXPECT_THROW(f.buf.push({o, a, 0, false, false, {}, {}}), UsageError);  // behaviour missing
  EXPECT_THROW(f.buf.push({o, a, 0, true, true, {}, b}), UsageError);   // final obs missing at an episode end
  EXPECT_THROW(f.buf.push({o, a, 0, true, false, {}, b}), UsageError);  // terminated without episode_end
  EXPECT_THROW(f.buf.push({o, a, 0, false, false, o, b}), UsageError);  // final obs without episode end
  EXPECT_EQ(f.buf.size(), 0);
  f.push();
  f.push();
  Rng rng(1);
  WindowBatch w;
  const std::vector<int32_t> lengths{1, 5};
  EXPECT_THROW(f.buf.sample_windows({2, 4, lengths}, rng, w), UsageError);
  EXPECT_THROW(f.buf.sample_windows({3, 5, lengths}, rng, w), UsageError);
  EXPECT_THROW(f.buf.sample_windows({0, 5}, rng, w), UsageError);
}

TEST(Replay, SaveLoadRoundTripGivesIdenticalSamples) {
  Fixture f(20, 2);
  Rng gen(3);
  for (int i = 0; i < 53; ++i) {
    const bool end = gen.bernoulli(0.2);
    f.push(end, end && gen.bernoulli(0.5), gen.bernoulli(0.5));
  }
  Archive ar;
  f.buf.save(ar, "replay");
  const Archive back = Archive::deserialize(ar.serialize());
  ReplayBuffer g({20, kObs, kAct, kBeh});
  for (int i = 0; i < 7; ++i) {  // different prior content that load must replace entirely
    const Rec r = make_rec(500 + i, i == 3, false, true);
    g.push({r.obs, r.action, r.reward, r.terminated, r.episode_end, r.final_obs, r.behaviour, r.flagged});
  }
  g.load(back, "replay");
  EXPECT_EQ(g.size(), f.buf.size());
  auto same = [&](const ReplayBuffer& x, const ReplayBuffer& y) {
    Rng r1(77), r2(77);
    WindowBatch a, b;
    x.sample_windows({128, 5, {}, true}, r1, a);
    y.sample_windows({128, 5, {}, true}, r2, b);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.obs, b.obs);
    EXPECT_EQ(a.action, b.action);
    EXPECT_EQ(a.behaviour, b.behaviour);
    EXPECT_EQ(a.mask, b.mask);
    EXPECT_EQ(a.has_prev, b.has_prev);
    EXPECT_EQ(a.prev_obs, b.prev_obs);
    EXPECT_EQ(a.terminal, b.terminal);
    TransitionBatch c, d;
    x.sample_transitions(128, r1, c);
    y.sample_transitions(128, r2, d);
    EXPECT_EQ(c.index, d.index);
    EXPECT_EQ(c.next_obs, d.next_obs);
    EXPECT_EQ(r1.state().s, r2.state().s);
  };
  same(f.buf, g);
  // Both continue identically (write pointer, final-obs ring and flagged FIFO restored).
  for (int i = 0; i < 30; ++i) {
    const Rec r = make_rec(f.total(), i % 4 == 3, i % 8 == 7, i % 3 == 0);
    const StepRecord s{r.obs,         r.action,    r.reward,    r.terminated,
                       r.episode_end, r.final_obs, r.behaviour, r.flagged};
    g.push(s);
    f.buf.push(s);
    f.recs.push_back(r);
  }
  same(f.buf, g);
  Rng rng(5);
  WindowBatch w;
  g.sample_windows({200, 5}, rng, w);
  for (int b = 0; b < 200; ++b) check_window(f, w, b, 5);
}

TEST(Replay, LoadIntoDifferentSpecNamesTheMismatch) {
  Fixture f(20);
  for (int i = 0; i < 5; ++i) f.push();
  Archive ar;
  f.buf.save(ar, "replay");
  ReplayBuffer other({20, kObs + 1, kAct, kBeh});
  try {
    other.load(ar, "replay");
    FAIL() << "expected CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("obs_dim"), std::string::npos) << e.what();
  }
  ReplayBuffer small({10, kObs, kAct, kBeh});
  EXPECT_THROW(small.load(ar, "replay"), CheckpointError);
  ReplayBuffer nobeh({20, kObs, kAct, 0});
  EXPECT_THROW(nobeh.load(ar, "replay"), CheckpointError);
  EXPECT_THROW(f.buf.load(ar, "other"), CheckpointError);  // missing keys
}

// Inputs the `checkpoint` fuzz target found (docs/testing.md, "Fuzzing"): a refused load used to leave the
// buffer without its arrays (the next push wrote through a null pointer), and a final-obs ring whose owners are
// not the steps that point at it, or a step count near INT64_MAX, were accepted.
TEST(Replay, RefusedLoadLeavesTheBufferUnchangedAndUsable) {
  Fixture f(8);
  for (int i = 0; i < 11; ++i) f.push(i % 4 == 3, false, i % 3 != 0);
  Archive good;
  f.buf.save(good, "replay");
  auto refused = [&](const std::string& entry, std::string bytes, const std::string& want) {
    Archive bad = good;
    bad.put_bytes("replay/" + entry, std::move(bytes));
    Fixture g(8);
    for (int i = 0; i < 5; ++i) g.push(i == 2);
    Archive before, after;
    g.buf.save(before, "replay");
    try {
      g.buf.load(bad, "replay");
      ADD_FAILURE() << entry << ": accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
    g.buf.save(after, "replay");
    EXPECT_EQ(after.serialize(), before.serialize()) << entry;
    for (int i = 0; i < 6; ++i) g.push(i % 2 == 1);  // still a working buffer
    Rng rng(3);
    WindowBatch w;
    g.buf.sample_windows({16, 3}, rng, w);
    for (int b = 0; b < 16; ++b) check_window(g, w, b, 3);
  };
  auto i64 = [](int64_t v) { return std::string(reinterpret_cast<const char*>(&v), sizeof v); };
  refused("obs", good.get_bytes("replay/obs").substr(4), "'replay/obs' has 60 bytes, expected 64");
  refused("final_slot", std::string(32, '\x7f'), "has an invalid final-obs slot");
  auto owners = good.get_vector<int64_t>("replay/final_owner");
  owners[0] = 1'000'000'000'000;  // a step never pushed
  refused("final_owner", std::string(reinterpret_cast<const char*>(owners.data()), owners.size() * 8),
          "not a step pushed so far (11)");
  owners = good.get_vector<int64_t>("replay/final_owner");
  std::swap(owners[0], owners[1]);  // each episode end points at the other's final obs
  refused("final_owner", std::string(reinterpret_cast<const char*>(owners.data()), owners.size() * 8),
          "has an invalid final-obs slot");
  refused("total", i64(std::numeric_limits<int64_t>::max()), "inconsistent total");
}

TEST(Replay, RepeatedSamplingDoesNotReallocate) {
  Fixture f(64);
  for (int i = 0; i < 100; ++i) f.push(i % 13 == 12);
  Rng rng(1);
  WindowBatch w;
  TransitionBatch t;
  const WindowRequest req{32, 8};
  f.buf.sample_windows(req, rng, w);
  f.buf.sample_transitions(32, rng, t);
  const std::vector<const void*> wp{w.obs.data(),       w.action.data(),   w.reward.data(),
                                    w.behaviour.data(), w.mask.data(),     w.flagged.data(),
                                    w.length.data(),    w.terminal.data(), w.has_prev.data(),
                                    w.prev_obs.data(),  w.start.data(),    w.episode_end.data()};
  const std::vector<size_t> wc{w.obs.capacity(), w.action.capacity(), w.mask.capacity(), w.start.capacity()};
  const std::vector<const void*> tp{t.obs.data(), t.next_obs.data(), t.action.data(), t.index.data()};
  for (int k = 0; k < 20; ++k) {
    f.buf.sample_windows(req, rng, w);
    f.buf.sample_transitions(32, rng, t);
    const std::vector<const void*> wp2{w.obs.data(),       w.action.data(),   w.reward.data(),
                                       w.behaviour.data(), w.mask.data(),     w.flagged.data(),
                                       w.length.data(),    w.terminal.data(), w.has_prev.data(),
                                       w.prev_obs.data(),  w.start.data(),    w.episode_end.data()};
    EXPECT_EQ(wp2, wp);
    EXPECT_EQ(
        (std::vector<size_t>{w.obs.capacity(), w.action.capacity(), w.mask.capacity(), w.start.capacity()}),
        wc);
    EXPECT_EQ((std::vector<const void*>{t.obs.data(), t.next_obs.data(), t.action.data(), t.index.data()}),
              tp);
    for (int b = 0; b < 32; ++b) check_window(f, w, b, 8);
  }
  EXPECT_EQ(w.obs.size(), 32u * 9u * kObs);
  EXPECT_EQ(w.batch, 32);
  EXPECT_EQ(w.max_len, 8);
}

TEST(Replay, MemoryAccounting) {
  const ReplayBuffer b({1000, 17, 6, 6});
  EXPECT_EQ(b.bytes_per_step(), 4u * (17 + 6 + 1 + 6) + 3 + 8);
  // Step arrays plus the auto final-obs ring of max(1024, 1000 / 16) slots (17 floats + an int64 owner each).
  EXPECT_EQ(b.memory_bytes(), 1000 * b.bytes_per_step() + 1024 * (17 * 4 + 8));
}

// Resident set size of this process in bytes (Linux /proc/self/statm, second field, in pages).
size_t resident_bytes() {
  std::ifstream f("/proc/self/statm");
  size_t total = 0, resident = 0;
  f >> total >> resident;
  return resident * static_cast<size_t>(::sysconf(_SC_PAGESIZE));
}

// A large buffer costs address space, not memory, until steps are written: its arrays are calloc'ed and never
// swept at construction (the largest preset, 10^7 steps at d = 10, would otherwise zero-fill ~1 GB per agent
// built, e.g. when finerl grid validates a plan). Untouched slots still read as zeros.
TEST(Replay, ConstructionTouchesNoStepMemory) {
  const size_t before = resident_bytes();
  ReplayBuffer big(ReplaySpec{5'000'000, 17, 6, 6});  // ~600 MB of step arrays
  const size_t after = resident_bytes();
  EXPECT_GT(big.memory_bytes(), size_t{500} << 20);
  EXPECT_LT(after - std::min(after, before), size_t{64} << 20) << "construction touched the step arrays";
  std::vector<float> obs(17, 1.f), act(6, 0.5f), beh(6, 0.25f), fin(17, 2.f);
  big.push(StepRecord{.obs = obs,
                      .action = act,
                      .reward = 1.f,
                      .terminated = true,
                      .episode_end = true,
                      .final_obs = fin,
                      .behaviour = beh});
  Rng rng(1);
  TransitionBatch b;
  big.sample_transitions(4, rng, b);
  for (float x : b.next_obs) EXPECT_EQ(x, 2.f);
  EXPECT_LT(resident_bytes() - std::min(resident_bytes(), before), size_t{64} << 20);
}

}  // namespace
}  // namespace finerl
