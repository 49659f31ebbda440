// Every exportable agent's policy description (Agent::describe_policy) computes the agent's deterministic
// action, as the env applies it (clipped to [-1, 1], then rescaled to the env's box), to 1e-5 on observations
// recorded from the agent's own rollouts: through the reference policy_forward, through a generated C++ header
// compiled with the system compiler, and through a TorchScript module loaded back with torch::jit::load.
// Agents whose policy is not one network (the hierarchies, the random agent) describe none.
#include <gtest/gtest.h>
#include <torch/script.h>

#include <algorithm>
#include <string>
#include <vector>

#include "finerl/algo/policy.hpp"
#include "finerl/algo/policy_export.hpp"
#include "finerl/algo/policy_torchscript.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/sac_agent.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/wrappers.hpp"
#include "policy/header_check.hpp"

using namespace finerl;

namespace {

struct Case {
  std::string algo, env;
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string s = info.param.algo + "_" + info.param.env;
  std::replace(s.begin(), s.end(), '-', '_');
  return s;
}

// Small networks with unequal widths (a transposed weight matrix cannot pass), the observation normaliser on
// where the agent has one, and a schedule under which 300 steps include updates.
Config export_config(const std::string& algo) {
  Config c;
  const bool acer = algo.rfind("acer", 0) == 0 || algo == "susacer";
  if (acer) {
    c.set(algo + ".memory_size", "1000");
    c.set(algo + ".batch_size", "16");
    c.set(algo + ".learning_starts", "100");
    c.set_list(algo + ".actor_hidden", {"16", "8"});
    c.set_list(algo + ".critic_hidden", {"16", "8"});
    c.set(algo + ".normalize_obs", "true");
  } else if (algo == "ppo") {
    c.set("ppo.horizon", "64");
    c.set("ppo.minibatch", "32");
    c.set("ppo.epochs", "1");
    c.set_list("ppo.hidden", {"16", "8"});
    c.set("ppo.normalize_obs", "true");
  } else {
    c.set(algo + ".buffer_size", "1000");
    c.set(algo + ".batch_size", "16");
    c.set(algo + ".learning_starts", "100");
    c.set_list(algo + ".hidden", {"16", "8"});
  }
  return c;
}

void train_with_resets(Agent& agent, Env& env, int steps) {
  const auto sched = agent.schedule();
  std::vector<float> obs, action(env.spec().action.dim());
  auto o = env.reset(5);
  obs.assign(o.begin(), o.end());
  agent.on_episode_start();
  for (int t = 1; t <= steps; ++t) {
    agent.act(obs, true, action);
    const auto r = env.step(action);
    agent.observe(Transition{obs, action, r.reward, r.terminated, r.truncated, r.obs});
    if (r.terminated || r.truncated) {
      o = env.reset(static_cast<uint64_t>(t));
      obs.assign(o.begin(), o.end());
      agent.on_episode_start();
    } else {
      obs.assign(r.obs.begin(), r.obs.end());
    }
    if (t >= sched.learning_starts && t % sched.update_every == 0)
      for (int64_t k = 0; k < sched.updates_per_call; ++k) agent.update();
  }
}

// Observations of a deterministic rollout, plus scaled copies that reach the normaliser's clip and the
// actions' bounds; and the agent's actions on them as the env applies them.
struct Recorded {
  std::vector<float> obs, action;
};

Recorded record(Agent& agent, Env& env, int steps) {
  Recorded r;
  const size_t ad = env.spec().action.dim();
  std::vector<float> a(ad), applied(ad), obs;
  auto o = env.reset(11);
  obs.assign(o.begin(), o.end());
  auto* rescale = dynamic_cast<RescaleAction*>(&env);
  for (int t = 0; t < steps; ++t) {
    for (float scale : {1.0f, 4.0f}) {
      std::vector<float> s(obs);
      for (float& x : s) x *= scale;
      agent.act(s, false, a);
      for (size_t i = 0; i < ad; ++i) a[i] = std::clamp(a[i], -1.0f, 1.0f);
      if (rescale != nullptr)
        rescale->to_env(a, applied);
      else
        applied = a;
      r.obs.insert(r.obs.end(), s.begin(), s.end());
      r.action.insert(r.action.end(), applied.begin(), applied.end());
    }
    agent.act(obs, false, a);
    const auto res = env.step(a);
    if (res.terminated || res.truncated) o = env.reset(static_cast<uint64_t>(100 + t));
    const auto next = res.terminated || res.truncated ? o : res.obs;
    obs.assign(next.begin(), next.end());
  }
  return r;
}

PolicyDescription with_env(PolicyDescription p, const Env& env) {
  if (const auto* rescale = dynamic_cast<const RescaleAction*>(&env)) {
    p.rescale = true;
    p.low = rescale->inner().spec().action.low;
    p.high = rescale->inner().spec().action.high;
  }
  p.env = env.spec().id;
  p.control_period = env.spec().dt;
  return p;
}

// Agent-space tolerance 1e-5, in env units.
void expect_actions(const std::vector<float>& got, const Recorded& want, const PolicyDescription& p,
                    const std::string& what) {
  ASSERT_EQ(got.size(), want.action.size()) << what;
  const auto ad = static_cast<size_t>(p.act_dim);
  for (size_t k = 0; k < got.size(); ++k) {
    const double half = p.rescale ? 0.5 * (p.high[k % ad] - p.low[k % ad]) : 1.0;
    ASSERT_NEAR(got[k], want.action[k], 1e-5 * half) << what << ": entry " << k;
  }
}

void check_exports(const PolicyDescription& p, const Recorded& rec, const std::string& tag) {
  const auto od = static_cast<size_t>(p.obs_dim), ad = static_cast<size_t>(p.act_dim);
  const size_t n = rec.obs.size() / od;
  // Most actions lie inside the box (a policy saturated everywhere would make the comparison weak).
  size_t interior = 0;
  for (size_t k = 0; k < rec.action.size(); ++k)
    interior += !p.rescale || (rec.action[k] > p.low[k % ad] && rec.action[k] < p.high[k % ad]);
  EXPECT_GT(interior, rec.action.size() / 2);
  std::vector<float> ref(n * ad);
  for (size_t k = 0; k < n; ++k) policy_forward(p, &rec.obs[k * od], &ref[k * ad]);
  expect_actions(ref, rec, p, "policy_forward");

  const auto dir = test::scratch_dir("export_" + tag);
  test::write_text(dir / "p.hpp", policy_header(p, {}));
  ASSERT_TRUE(test::compile_driver(dir / "p.hpp", "finerl_policy", dir / "driver"));
  expect_actions(test::run_driver(dir / "driver", rec.obs, dir), rec, p, "header");

  save_policy_torchscript(p, (dir / "p.pt").string());
  auto m = torch::jit::load((dir / "p.pt").string());
  const auto x =
      torch::from_blob(const_cast<float*>(rec.obs.data()), {static_cast<int64_t>(n), p.obs_dim}).clone();
  const auto y = m.forward({x}).toTensor().contiguous();
  ASSERT_EQ(y.dtype(), torch::kFloat32);
  ASSERT_EQ(y.numel(), static_cast<int64_t>(n * ad));
  expect_actions(std::vector<float>(y.data_ptr<float>(), y.data_ptr<float>() + y.numel()), rec, p,
                 "torchscript");
  // One observation without a batch dimension gives one action.
  const auto y1 = m.forward({x[0]}).toTensor();
  EXPECT_EQ(y1.dim(), 1);
  std::filesystem::remove_all(dir);
}

class PolicyExport : public ::testing::TestWithParam<Case> {};

TEST_P(PolicyExport, DescriptionHeaderAndTorchScriptEqualTheAgentsDeterministicActions) {
  const auto [algo, env_name] = GetParam();
  auto env = make_env(env_name);
  const Config cfg = export_config(algo);
  auto agent = make_agent(algo, AgentContext{env->spec(), cfg, 3});
  train_with_resets(*agent, *env, 300);
  const auto desc = agent->describe_policy();
  ASSERT_TRUE(desc.has_value());
  EXPECT_EQ(desc->algo, algo);
  const PolicyDescription p = with_env(*desc, *env);
  const bool normalises = algo != "sac" && algo != "td3" && algo != "cdau";
  EXPECT_EQ(p.normalizer.has_value(), normalises);
  if (algo == "cdau") {
    EXPECT_FALSE(p.layers[0].norm_gain.empty());  // cdau.layer_norm is on by default
  }
  check_exports(p, record(*agent, *env, 40), algo + "_" + env_name);
}

INSTANTIATE_TEST_SUITE_P(Agents, PolicyExport,
                         ::testing::Values(Case{"acer", "Pendulum"}, Case{"acer-n", "Pendulum"},
                                           Case{"acerac", "Pendulum"}, Case{"acerac2020", "Pendulum"},
                                           Case{"susacer", "Pendulum"}, Case{"sac", "Pendulum"},
                                           Case{"td3", "Pendulum"}, Case{"ppo", "Pendulum"},
                                           Case{"cdau", "Pendulum"}, Case{"acerac", "HalfCheetah"},
                                           Case{"sac", "HalfCheetah"}),
                         case_name);

TEST(PolicyExport, SacMeanClampIsPartOfTheDescription) {
  auto env = make_env("Pendulum");
  SacConfig cfg = SacConfig::from(export_config("sac"), env->spec());
  cfg.mean_max = 0.05;  // small enough that the clamp binds on most observations
  SacAgent agent(env->spec(), cfg, 4);
  train_with_resets(agent, *env, 200);
  const auto p = with_env(*agent.describe_policy(), *env);
  EXPECT_EQ(p.mean_clamp, 0.05);
  check_exports(p, record(agent, *env, 20), "sac_clamp");
}

// env.velocity_scale: the agent saw the env's scaled observation; the exported policy takes the raw one and
// applies the env's scale (EnvSpec::obs_scale) itself. A scaled and a raw Hopper run in lockstep from the same
// seed with the same actions: the exports on the raw observations give the agent's actions on the scaled ones.
TEST(PolicyExport, TheEnvsObservationScalingIsFoldedIn) {
  EnvOptions scaled_options;
  scaled_options.velocity_scale = 0.1;
  auto env = make_env("Hopper", scaled_options);
  auto raw = make_env("Hopper");
  auto agent = make_agent("acerac", AgentContext{env->spec(), export_config("acerac"), 3});
  train_with_resets(*agent, *env, 300);
  PolicyDescription p = with_env(*agent->describe_policy(), *env);
  p.obs_scale = env->spec().obs_scale;  // what finerl export does
  ASSERT_EQ(p.obs_scale.size(), 11u);   // Hopper: qpos[1:] (5), then qvel (6)
  EXPECT_EQ(p.obs_scale[4], 1.0);
  EXPECT_EQ(p.obs_scale[5], 0.1);
  EXPECT_TRUE(raw->spec().obs_scale.empty());
  Recorded rec;
  const size_t ad = env->spec().action.dim();
  std::vector<float> a(ad), applied(ad), obs, raw_obs;
  auto* rescale = dynamic_cast<RescaleAction*>(env.get());
  ASSERT_NE(rescale, nullptr);
  for (uint64_t episode = 0; rec.action.size() < 40 * ad; ++episode) {
    auto o = env->reset(20 + episode);
    auto r = raw->reset(20 + episode);
    obs.assign(o.begin(), o.end());
    raw_obs.assign(r.begin(), r.end());
    for (bool done = false; !done && rec.action.size() < 40 * ad;) {
      agent->act(obs, false, a);
      for (size_t i = 0; i < ad; ++i) a[i] = std::clamp(a[i], -1.0f, 1.0f);
      rescale->to_env(a, applied);
      rec.obs.insert(rec.obs.end(), raw_obs.begin(), raw_obs.end());
      rec.action.insert(rec.action.end(), applied.begin(), applied.end());
      const auto s = env->step(a);
      const auto t = raw->step(a);
      obs.assign(s.obs.begin(), s.obs.end());
      raw_obs.assign(t.obs.begin(), t.obs.end());
      done = s.terminated || s.truncated;
      ASSERT_EQ(done, t.terminated || t.truncated);
    }
  }
  check_exports(p, rec, "acerac_hopper_velocity_scale");
  // Without the scale the same exports would be fed the wrong inputs.
  auto unscaled = p;
  unscaled.obs_scale.clear();
  std::vector<float> wrong(rec.action.size());
  for (size_t k = 0; k < rec.obs.size() / 11; ++k) policy_forward(unscaled, &rec.obs[k * 11], &wrong[k * ad]);
  EXPECT_NE(wrong, rec.action);
}

TEST(PolicyExport, AgentsThatAreNotOneNetworkDescribeNoPolicy) {
  auto env = make_env("Pendulum");
  EXPECT_FALSE(make_agent("random", AgentContext{env->spec(), Config{}, 1})->describe_policy().has_value());
  EnvOptions eo;
  eo.goal_view = GoalView::Hierarchy;
  auto goal = make_env("PendulumHAC", eo);
  for (const std::string algo : {"hac", "hits"}) {
    Config c;
    for (const char* l : {".level0.", ".level1."}) c.set(algo + l + "buffer_size", "1000");
    EXPECT_FALSE(make_agent(algo, AgentContext{goal->spec(), c, 1})->describe_policy().has_value()) << algo;
  }
}

}  // namespace
