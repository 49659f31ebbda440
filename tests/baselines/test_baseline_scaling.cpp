// Time-divisor scaling of the baselines (docs/baselines.md, docs/algorithms.md "Time divisor d"): every scaled
// value of SacConfig / Td3Config / PpoConfig / CdauConfig::from at d = 1, 3, 10 against the base value, the
// agents' schedule(), and the trainer's default evaluation interval (TrainerOptions::from) for all nine agents.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "finerl/algo/cdau.hpp"
#include "finerl/algo/ppo.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/sac.hpp"
#include "finerl/algo/td3.hpp"
#include "finerl/env/env.hpp"
#include "finerl/train/trainer.hpp"

using namespace finerl;

namespace {

EnvSpec spec_at(int d) {
  return make_env("Pendulum", {.time_divisor = d})->spec();
}

// Base values different from every default, so a value that skipped its rule, or took a default, shows.
Config base_config(const std::string& algo) {
  Config c;
  c.set(algo + ".gamma", "0.97");
  c.set(algo + ".buffer_size", "5000");
  c.set(algo + ".learning_starts", "700");
  c.set(algo + ".update_every", "2");
  c.set(algo + ".batch_size", "16");
  c.set_assignment(algo + ".hidden=[8]");
  return c;
}

std::unique_ptr<Agent> make_seed1(const std::string& algo, const EnvSpec& spec, const Config& c) {
  return make_agent(algo, AgentContext{spec, c, 1});
}

constexpr int kDivisors[] = {1, 3, 10};

TEST(TimeDivisorScaling, SacConfigAndScheduleScaleGammaBufferStartAndUpdateInterval) {
  for (int d : kDivisors) {
    const EnvSpec spec = spec_at(d);
    ASSERT_EQ(spec.time_divisor, d);
    Config c = base_config("sac");
    c.set("sac.gradient_steps", "3");
    const auto cfg = SacConfig::from(c, spec);
    EXPECT_NEAR(cfg.gamma, std::pow(0.97, 1.0 / d), 1e-15) << "d " << d;
    EXPECT_EQ(cfg.buffer_size, 5000 * d) << "d " << d;
    EXPECT_EQ(cfg.learning_starts, 700 * d) << "d " << d;
    EXPECT_EQ(cfg.update_every, 2 * d) << "d " << d;
    EXPECT_EQ(cfg.gradient_steps, 3) << "d " << d;  // per update call: not scaled
    EXPECT_EQ(cfg.batch_size, 16) << "d " << d;
    const auto s = make_seed1("sac", spec, c)->schedule();
    EXPECT_EQ(s.learning_starts, 700 * d) << "d " << d;
    EXPECT_EQ(s.update_every, 2 * d) << "d " << d;
    EXPECT_EQ(s.updates_per_call, 3) << "d " << d;
    // Defaults (docs/baselines.md): gamma 0.99, buffer 1e6, start 100 (SB3), update every 1, all base values.
    const auto def = SacConfig::from(Config{}, spec);
    EXPECT_NEAR(def.gamma, std::pow(0.99, 1.0 / d), 1e-15);
    EXPECT_EQ(def.buffer_size, 1'000'000 * d);
    EXPECT_EQ(def.learning_starts, 100 * d);
    EXPECT_EQ(def.update_every, 1 * d);
  }
}

TEST(TimeDivisorScaling, Td3ConfigAndScheduleScaleGammaBufferStartAndUpdateInterval) {
  for (int d : kDivisors) {
    const EnvSpec spec = spec_at(d);
    const Config c = base_config("td3");
    const auto cfg = Td3Config::from(c, spec);
    EXPECT_NEAR(cfg.gamma, std::pow(0.97, 1.0 / d), 1e-15) << "d " << d;
    EXPECT_EQ(cfg.buffer_size, 5000 * d) << "d " << d;
    EXPECT_EQ(cfg.learning_starts, 700 * d) << "d " << d;
    EXPECT_EQ(cfg.update_every, 2 * d) << "d " << d;
    EXPECT_EQ(cfg.gradient_steps, 1) << "d " << d;
    const auto s = make_seed1("td3", spec, c)->schedule();
    EXPECT_EQ(s.learning_starts, 700 * d) << "d " << d;
    EXPECT_EQ(s.update_every, 2 * d) << "d " << d;
    EXPECT_EQ(s.updates_per_call, 1) << "d " << d;
    const auto def = Td3Config::from(Config{}, spec);  // CleanRL: start 25000
    EXPECT_NEAR(def.gamma, std::pow(0.99, 1.0 / d), 1e-15);
    EXPECT_EQ(def.buffer_size, 1'000'000 * d);
    EXPECT_EQ(def.learning_starts, 25'000 * d);
    EXPECT_EQ(def.update_every, 1 * d);
  }
}

TEST(TimeDivisorScaling, PpoConfigAndScheduleScaleGammaAndHorizonNotGaeLambda) {
  for (int d : kDivisors) {
    const EnvSpec spec = spec_at(d);
    Config c;
    c.set("ppo.gamma", "0.97");
    c.set("ppo.gae_lambda", "0.9");
    c.set("ppo.horizon", "64");
    c.set("ppo.minibatch", "16");
    c.set_assignment("ppo.hidden=[8]");
    const auto cfg = PpoConfig::from(c, spec);
    EXPECT_NEAR(cfg.gamma, std::pow(0.97, 1.0 / d), 1e-15) << "d " << d;
    EXPECT_EQ(cfg.horizon, 64 * d) << "d " << d;           // the rollout (PPO's memory) x d
    EXPECT_NEAR(cfg.gae_lambda, 0.9, 1e-15) << "d " << d;  // TNNLS Table IV: the same lambda for every d
    EXPECT_EQ(cfg.minibatch, 16) << "d " << d;
    // One PPO iteration per horizon: learning start = update interval = horizon x d.
    const auto s = make_seed1("ppo", spec, c)->schedule();
    EXPECT_EQ(s.learning_starts, 64 * d) << "d " << d;
    EXPECT_EQ(s.update_every, 64 * d) << "d " << d;
    EXPECT_EQ(s.updates_per_call, 1) << "d " << d;
    const auto def = PpoConfig::from(Config{}, spec);
    EXPECT_NEAR(def.gamma, std::pow(0.99, 1.0 / d), 1e-15);
    EXPECT_EQ(def.horizon, 2048 * d);
  }
}

TEST(TimeDivisorScaling, CdauConfigScalesGammaDtBufferAndStartButNotTheUpdateInterval) {
  const double base_dt = spec_at(1).dt;
  ASSERT_GT(base_dt, 0.0);
  for (int d : kDivisors) {
    const EnvSpec spec = spec_at(d);
    EXPECT_NEAR(spec.dt, base_dt / d, 1e-15) << "d " << d;
    Config c = base_config("cdau");
    const auto cfg = CdauConfig::from(c, spec);
    EXPECT_NEAR(cfg.gamma, std::pow(0.97, 1.0 / d), 1e-15) << "d " << d;
    EXPECT_NEAR(cfg.dt, base_dt / d, 1e-15) << "d " << d;  // the env's control period
    EXPECT_EQ(cfg.buffer_size, 5000 * d) << "d " << d;
    EXPECT_EQ(cfg.learning_starts, 700 * d) << "d " << d;
    // docs/baselines.md: cdau.update_every is NOT x d (the step sizes scale with dt instead, Tallec et al.).
    EXPECT_EQ(cfg.update_every, 2) << "d " << d;
    const auto s = make_seed1("cdau", spec, c)->schedule();
    EXPECT_EQ(s.learning_starts, 700 * d) << "d " << d;
    EXPECT_EQ(s.update_every, 2) << "d " << d;
    // An explicit cdau.dt is a base (d = 1) period: dt / d.
    c.set("cdau.dt", "0.02");
    EXPECT_NEAR(CdauConfig::from(c, spec).dt, 0.02 / d, 1e-15) << "d " << d;
    const auto def = CdauConfig::from(Config{}, spec);
    EXPECT_NEAR(def.gamma, std::pow(0.99, 1.0 / d), 1e-15);
    EXPECT_EQ(def.buffer_size, 1'000'000 * d);
    EXPECT_EQ(def.learning_starts, 10'000 * d);
    EXPECT_EQ(def.update_every, 1);
  }
}

// Small nets and memory for every agent, so nine agents at d = 10 are cheap to build.
Config small_agent_config(const std::string& algo) {
  Config c;
  if (algo == "ppo") {
    c.set("ppo.horizon", "64");
    c.set("ppo.minibatch", "16");
    c.set_assignment("ppo.hidden=[8]");
  } else if (algo == "sac" || algo == "td3" || algo == "cdau") {
    c.set(algo + ".buffer_size", "100");
    c.set_assignment(algo + ".hidden=[8]");
  } else {
    c.set(algo + ".memory_size", "100");
    c.set_assignment(algo + ".actor_hidden=[8]");
    c.set_assignment(algo + ".critic_hidden=[8]");
  }
  return c;
}

TEST(TimeDivisorScaling, TrainerDefaultEvaluationIntervalTimesDAndTheAgentsScheduleForEveryAgent) {
  for (const char* algo : {"acer", "acer-n", "acerac", "acerac2020", "susacer", "sac", "td3", "ppo", "cdau"})
    for (int d : kDivisors) {
      const EnvSpec spec = spec_at(d);
      const Config c = small_agent_config(algo);
      const auto agent = make_seed1(algo, spec, c);
      ASSERT_TRUE(agent) << algo;
      const UpdateSchedule s = agent->schedule();
      // Pendulum (200 d steps per episode): every 2000 d env steps.
      const auto o = TrainerOptions::from(c, spec, s);
      EXPECT_EQ(o.eval_every, 2000 * d) << algo << " d " << d;
      EXPECT_EQ(o.checkpoint_every, o.eval_every) << algo << " d " << d;
      EXPECT_EQ(o.schedule.learning_starts, s.learning_starts) << algo << " d " << d;
      EXPECT_EQ(o.schedule.update_every, s.update_every) << algo << " d " << d;
      EXPECT_EQ(o.schedule.updates_per_call, s.updates_per_call) << algo << " d " << d;
      // A robot task (1000 d steps per episode): the papers' 30000 d env steps (TNNLS Sec. VI-A).
      // A fresh Config: a read records its default into the Config, so `c` now holds Pendulum's interval.
      EnvSpec robot = spec;
      robot.max_episode_steps = 1000 * d;
      EXPECT_EQ(TrainerOptions::from(Config{}, robot, s).eval_every, 30'000 * d) << algo << " d " << d;
    }
}

}  // namespace
