// VecEnv against single envs stepped by hand: both autoreset modes, seeding, threads, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/vec_env.hpp"

namespace finerl {
namespace {

std::vector<std::unique_ptr<Env>> copies(const std::string& name, int n, int limit) {
  std::vector<std::unique_ptr<Env>> envs;
  EnvOptions o;
  o.max_episode_steps = limit;
  for (int i = 0; i < n; ++i) envs.push_back(make_env(name, o));
  return envs;
}

// One copy replayed by hand with the vector env's autoreset seeds: the reference for every row.
struct Reference {
  std::unique_ptr<Env> env;
  Rng seeds;
  bool ended = false;
  Reference(const std::string& name, int limit, uint64_t seed)
      : env(std::move(copies(name, 1, limit).front())), seeds(reset_seed_stream(seed)) {
    env->reset(seed);
  }
};

struct Outputs {
  std::vector<float> obs, final_obs;
  std::vector<double> rewards;
  std::vector<uint8_t> terminated, truncated, ended;
  Outputs(int n, int od)
      : obs(n * od), final_obs(n * od), rewards(n), terminated(n), truncated(n), ended(n) {}
  VecStepOutput view() { return {obs, rewards, terminated, truncated, final_obs, ended}; }
};

void check_against_reference(AutoresetMode mode, int threads) {
  const int n = 5, limit = 7, od = 3, ad = 1;  // Pendulum: 3 observations, 1 action; episodes of 7 steps
  VecEnv vec(copies("Pendulum", n, limit), threads, mode);
  std::vector<uint64_t> seeds{11, 12, 13, 14, 15};
  std::vector<float> obs0(n * od);
  vec.reset(seeds, obs0);
  std::vector<Reference> refs;
  for (int i = 0; i < n; ++i) refs.emplace_back("Pendulum", limit, seeds[static_cast<size_t>(i)]);
  Outputs out(n, od);
  Rng actions_rng(5);
  std::vector<float> actions(n * ad);
  int resets_seen = 0;
  for (int t = 0; t < 30; ++t) {
    for (auto& a : actions) a = static_cast<float>(actions_rng.uniform(-1, 1));
    vec.step(actions, out.view());
    for (int i = 0; i < n; ++i) {
      Reference& r = refs[static_cast<size_t>(i)];
      std::span<const float> want;
      double reward = 0.0;
      bool term = false, trunc = false;
      if (mode == AutoresetMode::NextStep && r.ended) {
        want = r.env->reset(r.seeds.derive_seed());
        r.ended = false;
        ++resets_seen;
      } else {
        const StepResult s = r.env->step(std::span<const float>(actions).subspan(i * ad, ad));
        want = s.obs;
        reward = s.reward;
        term = s.terminated;
        trunc = s.truncated;
        r.ended = term || trunc;
        if (mode == AutoresetMode::SameStep) {
          ASSERT_EQ(out.ended[static_cast<size_t>(i)], r.ended ? 1 : 0);
          if (r.ended) {
            for (int k = 0; k < od; ++k) EXPECT_EQ(out.final_obs[static_cast<size_t>(i * od + k)], want[k]);
            want = r.env->reset(r.seeds.derive_seed());
            r.ended = false;
            ++resets_seen;
          }
        }
      }
      EXPECT_EQ(out.rewards[static_cast<size_t>(i)], reward) << "t=" << t << " env " << i;
      EXPECT_EQ(out.terminated[static_cast<size_t>(i)], term ? 1 : 0);
      EXPECT_EQ(out.truncated[static_cast<size_t>(i)], trunc ? 1 : 0);
      for (int k = 0; k < od; ++k) EXPECT_EQ(out.obs[static_cast<size_t>(i * od + k)], want[k]);
    }
  }
  EXPECT_GE(resets_seen, 3 * n);
}

TEST(VecEnv, NextStepAutoresetMatchesSingleEnvs) {
  check_against_reference(AutoresetMode::NextStep, 1);
  check_against_reference(AutoresetMode::NextStep, 3);
}

TEST(VecEnv, SameStepAutoresetMatchesSingleEnvs) {
  check_against_reference(AutoresetMode::SameStep, 1);
  check_against_reference(AutoresetMode::SameStep, 2);
}

TEST(VecEnv, ThreadsGiveTheSameNumbersOnAMujocoTask) {
  std::vector<std::vector<float>> results;
  for (int threads : {1, 2, 4}) {
    VecEnv vec(copies("HalfCheetah", 4, 50), threads);
    const int od = static_cast<int>(vec.spec().observation.dim()),
              ad = static_cast<int>(vec.spec().action.dim());
    std::vector<uint64_t> seeds{1, 2, 3, 4};
    Outputs out(4, od);
    vec.reset(seeds, out.obs);
    std::vector<float> actions(static_cast<size_t>(4 * ad), 0.3f);
    for (int t = 0; t < 120; ++t) vec.step(actions, out.view());
    results.push_back(out.obs);
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(results[0], results[2]);
}

TEST(VecEnv, BadInputIsAClearError) {
  EXPECT_THROW(VecEnv({}, 1), UsageError);
  EXPECT_THROW(VecEnv(copies("Pendulum", 2, 0), 0), UsageError);
  std::vector<std::unique_ptr<Env>> mixed = copies("Pendulum", 1, 0);
  mixed.push_back(make_env("HalfCheetah"));
  EXPECT_THROW(VecEnv(std::move(mixed), 1), UsageError);
  VecEnv vec(copies("Pendulum", 2, 0), 2);
  Outputs out(2, 3);
  std::vector<float> actions(2, 0.0f);
  EXPECT_THROW(vec.step(actions, out.view()), UsageError);  // before reset
  std::vector<uint64_t> seeds{1, 2};
  vec.reset(seeds, out.obs);
  std::vector<float> short_actions(1, 0.0f);
  EXPECT_THROW(vec.step(short_actions, out.view()), UsageError);
  std::vector<float> nan_actions{0.0f, std::nanf("")};
  try {
    vec.step(nan_actions, out.view());
    FAIL() << "a NaN action was accepted";
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("Pendulum"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace finerl
