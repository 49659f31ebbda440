// Registry: names, aliases, the unknown-name message, option validation and the wrapped spec.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "finerl/core/error.hpp"
#include "finerl/env/registry.hpp"

namespace finerl {
namespace {

TEST(Registry, ListsSortedCanonicalNames) {
  const auto names = list_envs();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_NE(std::find(names.begin(), names.end(), "Pendulum"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "Pendulum-v1"), names.end());  // aliases are not listed
}

// `finerl list envs` prints each description on one line; the spec it ends with matches the env at d = 1.
TEST(Registry, EveryEnvHasAOneLineDescriptionWithItsSpec) {
  const std::regex spec_re(
      R"(; obs (\d+), act (\d+), dt ([0-9.]+) s, (\d+) steps \((Gymnasium|ASRD) ([A-Za-z0-9]+-v\d)\)$)");
  ASSERT_EQ(env_registry().size(), list_envs().size());
  for (const auto& e : env_registry()) {
    SCOPED_TRACE(e.name);
    EXPECT_FALSE(e.description.empty());
    EXPECT_EQ(e.description.find('\n'), std::string::npos);
    EXPECT_LE(e.name.size() + 1 + e.description.size(), 110u);  // one terminal line
    std::smatch m;
    ASSERT_TRUE(std::regex_search(e.description, m, spec_re)) << e.description;
    const auto env = make_env(e.name);
    const EnvSpec& s = env->spec();
    EXPECT_EQ(std::stoul(m[1]), s.observation.dim());
    EXPECT_EQ(std::stoul(m[2]), s.action.dim());
    EXPECT_DOUBLE_EQ(std::stod(m[3]), s.dt);
    EXPECT_EQ(std::stoi(m[4]), s.max_episode_steps);
    EXPECT_NE(std::find(e.aliases.begin(), e.aliases.end(), m[6].str()), e.aliases.end()) << m[6];
  }
}

TEST(Registry, AliasesAndCaseInsensitiveNames) {
  for (const char* n : {"Pendulum", "Pendulum-v1", "pendulum", "PENDULUM-V1"}) {
    auto env = make_env(n);
    EXPECT_EQ(env->spec().id, "Pendulum") << n;
  }
  EXPECT_EQ(&find_env("Pendulum-v1"), &find_env("Pendulum"));
}

TEST(Registry, UnknownNameListsKnownNames) {
  try {
    make_env("Pendulm");
    FAIL() << "unknown env accepted";
  } catch (const UsageError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("unknown env 'Pendulm' (did you mean 'Pendulum'?); known envs: ", 0), 0u) << m;
    for (const auto& n : list_envs()) EXPECT_NE(m.find(n), std::string::npos) << n;
  }
  try {
    make_env("CartPole-v1");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
}

TEST(Registry, InvalidOptionsNameTheKeyAndRange) {
  for (int d : {0, -3, 2'000'000}) {
    try {
      make_env("Pendulum", {.time_divisor = d});
      FAIL() << d;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()),
                "env.time_divisor = " + std::to_string(d) + " is out of range: must be in [1, 1000000]");
    }
  }
  try {
    make_env("Pendulum", {.max_episode_steps = -2});
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "env.max_episode_steps = -2 is out of range: must be >= -1 (-1: the env's default limit, 0: no "
        "limit)");
  }
}

TEST(Registry, ResetKeepsControlIsAnOptionOfThePendulumHacAndUr5ReacherOnly) {
  Config c;
  c.set_assignment("env.reset_keeps_control=false");
  const EnvOptions o = env_options_from_config(c);
  EXPECT_FALSE(o.reset_keeps_control);
  EXPECT_NO_THROW(make_env("PendulumHAC", o));
  EXPECT_NO_THROW(make_env("UR5Reacher", o));
  try {
    make_env("Hopper", o);
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_STREQ(
        e.what(),
        "env.reset_keeps_control applies to PendulumHAC and UR5Reacher (their reset takes one physics "
        "step with a control), not to Hopper");
  }
  // Through the registry, false makes the first state a function of the seed alone.
  for (const char* name : {"PendulumHAC", "UR5Reacher"}) {
    auto a = make_env(name, o), b = make_env(name, o);
    std::vector<float> push(a->spec().action.dim(), 1.0f);
    a->reset(1);
    a->step(push);  // a strong control left over in a, none in b
    const auto first_a = a->reset(9);
    const std::vector<float> oa(first_a.begin(), first_a.end());
    const auto first_b = b->reset(9);
    EXPECT_EQ(oa, std::vector<float>(first_b.begin(), first_b.end())) << name;
  }
}

TEST(Registry, WrappedSpecAndTimeDivisor) {
  auto env = make_env("Pendulum", {.time_divisor = 10});
  const EnvSpec& s = env->spec();
  EXPECT_EQ(s.action.low, std::vector<float>{-1.0f});  // RescaleAction
  EXPECT_EQ(s.action.high, std::vector<float>{1.0f});
  EXPECT_EQ(s.max_episode_steps, 2000);
  EXPECT_EQ(s.time_divisor, 10);
  EXPECT_DOUBLE_EQ(s.dt, 0.005);
  env->reset(0);
  const float a[1] = {0.0f};
  for (int t = 1; t <= 2000; ++t) ASSERT_EQ(env->step(a).truncated, t == 2000) << t;

  auto raw = make_env("Pendulum", {.rescale_actions = false});
  EXPECT_EQ(raw->spec().action.high, std::vector<float>{2.0f});
}

TEST(Registry, OptionsFromConfig) {
  Config c;
  c.set_assignment("env.time_divisor=3");
  const EnvOptions o = env_options_from_config(c);
  EXPECT_EQ(o.time_divisor, 3);
  EXPECT_EQ(o.max_episode_steps, -1);
  EXPECT_TRUE(o.rescale_actions);
  c.set_assignment("env.time_divisor=2.5");
  try {
    env_options_from_config(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "env.time_divisor = 2.5 is not an integer");
  }
  c.set_assignment("env.time_divisor=0");
  try {
    env_options_from_config(c);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "env.time_divisor = 0 is out of range: must be in [1, 1000000]");
  }
}

}  // namespace
}  // namespace finerl
