// The four baseline agents end to end on Pendulum: config validation, exact save/load resume (identical
// actions and update statistics afterwards), policy save/load, and a short smoke run per agent that must give
// finite losses and a measurable improvement for a fixed seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "finerl/algo/registry.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/nn/allocator.hpp"
#include "loop.hpp"

namespace finerl {
namespace {
// The smoke runs train as the CLI does, with its allocator settings (nn/allocator.hpp).
[[maybe_unused]] const bool kAllocatorConfigured = finerl::nn::configure_allocator().applied;

Config small_config(const std::string& algo) {
  Config c;
  if (algo == "ppo") {
    c.set("ppo.horizon", "128");
    c.set("ppo.minibatch", "32");
    c.set("ppo.epochs", "2");
    c.set_list("ppo.hidden", {"16", "16"});
    c.set("ppo.normalize_obs", "true");
    return c;
  }
  c.set(algo + ".buffer_size", "1000");
  c.set(algo + ".learning_starts", "100");
  c.set(algo + ".batch_size", "32");
  c.set_list(algo + ".hidden", {"16", "16"});
  return c;
}

std::unique_ptr<Agent> make(const std::string& algo, const EnvSpec& spec, const Config& c, uint64_t seed) {
  return make_agent(algo, AgentContext{spec, c, seed});
}

class Baseline : public ::testing::TestWithParam<std::string> {};

TEST_P(Baseline, SaveLoadResumesExactly) {
  const std::string algo = GetParam();
  auto env = make_env("Pendulum");
  const Config cfg = small_config(algo);
  auto agent = make(algo, env->spec(), cfg, 5);
  test::Loop loop(*env, *agent, 99);
  loop.run(300);  // past learning start and (PPO) one iteration; mid-episode and (PPO) mid-rollout
  Archive ar;
  agent->save(ar);
  const Archive restored = Archive::deserialize(ar.serialize());
  const auto env_state = env->get_state();
  const auto obs = loop.obs;
  const bool in_ep = loop.in_episode;
  const Rng seeds = loop.seeds;

  std::vector<float> acts_a, acts_b;
  std::vector<UpdateStats> stats_a, stats_b;
  loop.run(300, &acts_a, &stats_a);

  auto env2 = make_env("Pendulum");
  env2->reset(0);
  env2->set_state(env_state);
  auto agent2 =
      make(algo, env2->spec(), cfg, 12345);  // another seed: everything must come from the checkpoint
  agent2->load(restored);
  test::Loop loop2(*env2, *agent2, 0);
  loop2.obs = obs;
  loop2.in_episode = in_ep;
  loop2.seeds = seeds;
  loop2.step = 300;
  loop2.run(300, &acts_b, &stats_b);

  ASSERT_EQ(acts_a.size(), acts_b.size());
  for (size_t i = 0; i < acts_a.size(); ++i) ASSERT_EQ(acts_a[i], acts_b[i]) << algo << " action " << i;
  ASSERT_FALSE(stats_a.empty());
  ASSERT_EQ(stats_a.size(), stats_b.size());
  for (size_t k = 0; k < stats_a.size(); ++k) {
    ASSERT_EQ(stats_a[k].values.size(), stats_b[k].values.size());
    for (size_t j = 0; j < stats_a[k].values.size(); ++j)
      ASSERT_EQ(stats_a[k].values[j].second, stats_b[k].values[j].second)
          << algo << " " << stats_a[k].values[j].first;
  }
}

// Same seed, same thread count: the same actions and update statistics to the bit (two agents in one process,
// each with its own env), on whichever network engine the agent runs.
TEST_P(Baseline, SameSeedGivesTheSameNumbers) {
  const std::string algo = GetParam();
  const Config cfg = small_config(algo);
  std::vector<float> acts[2];
  std::vector<UpdateStats> stats[2];
  for (int r = 0; r < 2; ++r) {
    auto env = make_env("Pendulum");
    auto agent = make(algo, env->spec(), cfg, 7);
    test::Loop loop(*env, *agent, 11);
    loop.run(400, &acts[r], &stats[r]);
  }
  ASSERT_EQ(acts[0], acts[1]) << algo;
  ASSERT_FALSE(stats[0].empty());
  ASSERT_EQ(stats[0].size(), stats[1].size());
  for (size_t k = 0; k < stats[0].size(); ++k)
    for (size_t j = 0; j < stats[0][k].values.size(); ++j)
      ASSERT_EQ(stats[0][k].values[j].second, stats[1][k].values[j].second) << algo << " update " << k;
}

TEST_P(Baseline, PolicySaveLoadAndExport) {
  const std::string algo = GetParam();
  auto env = make_env("Pendulum");
  const Config cfg = small_config(algo);
  auto a = make(algo, env->spec(), cfg, 1);
  test::Loop loop(*env, *a, 3);
  loop.run(300);
  Archive pol;
  a->save_policy(pol);
  auto b = make(algo, env->spec(), cfg, 2);
  b->load_policy(pol);
  const float obs[3] = {0.3f, -0.9f, 1.5f};
  float xa[1], xb[1];
  a->act(obs, false, xa);
  b->act(obs, false, xb);
  EXPECT_EQ(xa[0], xb[0]);
  const auto path = std::filesystem::temp_directory_path() / ("finerl_export_" + algo + ".pt");
  EXPECT_TRUE(a->export_policy(path.string()));
  EXPECT_GT(std::filesystem::file_size(path), 100u);
  std::filesystem::remove(path);
}

TEST_P(Baseline, ConfigErrorsNameTheKey) {
  const std::string algo = GetParam();
  auto env = make_env("Pendulum");
  Config c;
  c.set(algo + ".gamma", "1.5");
  try {
    make(algo, env->spec(), c, 0);
    FAIL() << "no error for gamma 1.5";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(algo + ".gamma"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(All, Baseline, ::testing::Values("sac", "td3", "ppo", "cdau"));

TEST(SacOptions, FixedAlphaRandomActionsNegativeCritic) {
  auto env = make_env("Pendulum");
  Config c = small_config("sac");
  c.set("sac.auto_alpha", "false");
  c.set("sac.alpha", "0.2");
  c.set("sac.negative_critic", "true");
  c.set("sac.random_action_prob", "1");
  c.set_list("sac.actor_hidden", {"8"});
  c.set_list("sac.critic_hidden", {"24", "24"});
  auto agent = make("sac", env->spec(), c, 4);
  test::Loop loop(*env, *agent, 1);
  std::vector<float> acts;
  std::vector<UpdateStats> stats;
  loop.run(400, &acts, &stats);
  ASSERT_FALSE(stats.empty());
  for (const auto& st : stats) {
    EXPECT_NEAR(test::stat(st, "alpha"), 0.2, 1e-6);  // fixed: never learned
    EXPECT_TRUE(std::isnan(test::stat(st, "alpha_loss")));
    EXPECT_LE(test::stat(st, "q_mean"), 0.0);  // LogSigmoid head
  }
  // random_action_prob = 1: every behaviour action is uniform in [-1, 1] (mean ~0, variance ~1/3).
  double m = 0, v = 0;
  for (float a : acts) m += a;
  m /= static_cast<double>(acts.size());
  for (float a : acts) v += (a - m) * (a - m);
  v /= static_cast<double>(acts.size());
  EXPECT_NEAR(m, 0.0, 0.1);
  EXPECT_NEAR(v, 1.0 / 3.0, 0.05);
}

// The uniform warm-up lasts until the first update, whoever calls it (the trainer on the agent's schedule, or a
// library user's own loop); acting must follow the policy from then on, not stay uniform until the agent's own
// learning start.
TEST(OffPolicyWarmup, EndsAtTheFirstUpdateNotAtTheAgentsLearningStart) {
  for (const std::string algo : {"sac", "td3"}) {
    SCOPED_TRACE(algo);
    auto env = make_env("Pendulum");
    Config c = small_config(algo);
    c.set(algo + ".learning_starts", "100000");  // far beyond this test: only the explicit update() ends it
    auto agent = make(algo, env->spec(), c, 3);
    test::Loop loop(*env, *agent, 3);
    std::vector<float> acts;
    loop.run(64, &acts);  // no update on the agent's own schedule
    Rng uniform = Rng::derive(3, algo + "/explore");
    for (float a : acts) ASSERT_EQ(a, static_cast<float>(uniform.uniform(-1.0, 1.0)));
    agent->update();
    acts.clear();
    loop.run(1, &acts);
    EXPECT_NE(acts[0], static_cast<float>(uniform.uniform(-1.0, 1.0)));  // the policy acted
  }
}

// ---- smoke runs: finite losses and improvement for a fixed seed ----

struct Smoke {
  double before = 0, after = 0;
  bool finite = true;
  std::vector<double> losses;  // per update, of `loss_key`
};

Smoke smoke(const std::string& algo, const Config& cfg, int64_t steps, const std::string& loss_key) {
  auto env = make_env("Pendulum");
  auto eval_env = make_env("Pendulum");
  auto agent = make(algo, env->spec(), cfg, 0);
  Smoke s;
  s.before = test::evaluate(*eval_env, *agent, 5);
  test::Loop loop(*env, *agent, 0);
  std::vector<UpdateStats> stats;
  loop.run(steps, nullptr, &stats);
  for (const auto& st : stats) {
    for (const auto& kv : st.values) s.finite = s.finite && std::isfinite(kv.second);
    s.losses.push_back(test::stat(st, loss_key));
  }
  s.after = test::evaluate(*eval_env, *agent, 5);
  std::printf("[smoke %s] eval return %.1f -> %.1f over %lld steps, %zu updates\n", algo.c_str(), s.before,
              s.after, static_cast<long long>(steps), stats.size());
  return s;
}

TEST(Smoke, SacGainsOver300PendulumReturnIn3000StepsWithFiniteStats) {
  Config c;
  c.set_list("sac.hidden", {"64", "64"});
  c.set("sac.learning_starts", "500");
  c.set("sac.buffer_size", "10000");
  c.set("sac.lr", "1e-3");
  const auto s = smoke("sac", c, 3000, "critic_loss");
  EXPECT_TRUE(s.finite);
  EXPECT_GT(s.after, s.before + 300);
}

TEST(Smoke, Td3GainsOver200PendulumReturnIn6000StepsWithFiniteStats) {
  Config c;
  c.set_list("td3.hidden", {"64", "64"});
  c.set("td3.learning_starts", "500");
  c.set("td3.buffer_size", "10000");
  c.set("td3.lr", "1e-3");
  c.set("td3.gamma", "0.98");
  const auto s = smoke("td3", c, 6000, "critic_loss");
  EXPECT_TRUE(s.finite);
  EXPECT_GT(s.after, s.before + 200);
}

TEST(Smoke, CdauGainsOver100PendulumReturnIn3000StepsWithFiniteStats) {
  Config c;
  c.set_list("cdau.hidden", {"64", "64"});
  c.set("cdau.learning_starts", "500");
  c.set("cdau.buffer_size", "10000");
  c.set("cdau.batch_size", "128");
  const auto s = smoke("cdau", c, 3000, "critic_loss");
  EXPECT_TRUE(s.finite);
  EXPECT_GT(s.after, s.before + 100);
}

TEST(Smoke, PpoHalvesItsCriticLossOver8IterationsWithFiniteStats) {
  Config c;
  c.set("ppo.horizon", "1024");
  c.set("ppo.gamma", "0.9");
  c.set("ppo.lr", "1e-3");
  c.set("ppo.vf_clip", "0");
  c.set("ppo.target_kl", "0.01");
  c.set("ppo.normalize_obs", "true");
  const auto s = smoke("ppo", c, 8 * 1024, "critic_loss");
  EXPECT_TRUE(s.finite);
  ASSERT_EQ(s.losses.size(), 8u);
  // PPO needs ~1e5 steps on Pendulum; within this budget the critic must at least learn the return scale.
  EXPECT_LT(s.losses.back(), 0.5 * s.losses.front());
}

}  // namespace
}  // namespace finerl
