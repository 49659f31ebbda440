// Every registered agent's checkpoint: after load, saving again gives the same blobs (so everything saved was
// loaded; optimiser states are compared by the agents' own round-trip tests, which continue training), and
// every blob is required on load (a field saved but never read would be caught here).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "finerl/algo/registry.hpp"
#include "finerl/core/error.hpp"
#include "finerl/env/env.hpp"

using namespace finerl;

namespace {

Config small_config(const std::string& algo) {
  Config c;
  const bool acer = algo.rfind("acer", 0) == 0 || algo == "susacer";
  if (algo == "hac" || algo == "hits") {  // episodes of at most 2 x 100 steps, so learning happens in 250
    c.set(algo + ".budget", "2");
    if (algo == "hac")
      c.set_list("hac.horizon", {"100"});
    else
      c.set("hits.delta_t_max", "100");
    c.set("train.steps", "2000");
    for (const char* l : {".level0.", ".level1."}) {
      c.set(algo + l + "batch_size", "16");
      c.set(algo + l + "buffer_size", "5000");
      c.set_list(algo + l + "hidden", {"8", "8"});
    }
  } else if (algo == "ppo") {
    c.set("ppo.horizon", "64");
    c.set("ppo.minibatch", "32");
    c.set("ppo.epochs", "1");
  } else if (algo != "random") {
    c.set(algo + (acer ? ".memory_size" : ".buffer_size"), "500");
    c.set(algo + ".batch_size", "16");
    c.set(algo + ".learning_starts", "40");
  }
  return c;
}

// Trains `agent` for `steps` env steps on Pendulum (updates per its schedule), crossing no episode end.
void train(Agent& agent, Env& env, int steps) {
  const auto sched = agent.schedule();
  std::vector<float> obs, action(env.spec().action.dim());
  auto o = env.reset(5);
  obs.assign(o.begin(), o.end());
  agent.on_episode_start();
  for (int t = 1; t <= steps; ++t) {
    if (agent.ended_episode()) agent.on_episode_start();  // a hierarchy that spent its budget (no env reset)
    agent.act(obs, true, action);
    const auto r = env.step(action);
    agent.observe(Transition{obs, action, r.reward, r.terminated, r.truncated, r.obs});
    obs.assign(r.obs.begin(), r.obs.end());
    if (t >= sched.learning_starts && t % sched.update_every == 0)
      for (int64_t k = 0; k < sched.updates_per_call; ++k) agent.update();
  }
}

bool is_optimizer(const std::string& key) {
  return key.find("/opt/") != std::string::npos || key.ends_with("/opt");
}

class AgentState : public ::testing::TestWithParam<std::string> {};

TEST_P(AgentState, LoadThenSaveGivesTheSameBlobsAndEveryBlobIsRequired) {
  const std::string algo = GetParam();
  // The hierarchies run on a goal task's hierarchy view; every other agent on Pendulum.
  const bool hierarchy = algo == "hac" || algo == "hits";
  EnvOptions eo;
  if (hierarchy) eo.goal_view = GoalView::Hierarchy;
  auto env = make_env(hierarchy ? "PendulumHAC" : "Pendulum", eo);
  const Config cfg = small_config(algo);
  auto a = make_agent(algo, AgentContext{env->spec(), cfg, 3});
  train(*a, *env, hierarchy ? 250 : 150);
  Archive saved;
  a->save(saved);
  auto b = make_agent(algo, AgentContext{env->spec(), cfg, 77});  // another seed: all state from the archive
  b->load(saved);
  Archive resaved;
  b->save(resaved);
  ASSERT_EQ(resaved.keys(), saved.keys());
  for (const auto& k : saved.keys()) {
    if (is_optimizer(k)) continue;  // LibTorch writes optimiser state keyed by parameter addresses
    if (k.find("/rng/") != std::string::npos) {  // RngState has padding bytes: compare the fields
      const auto x = saved.get<RngState>(k), y = resaved.get<RngState>(k);
      EXPECT_TRUE(x.s == y.s && x.spare_normal == y.spare_normal && x.has_spare == y.has_spare)
          << algo << ": " << k;
      continue;
    }
    EXPECT_TRUE(resaved.get_bytes(k) == saved.get_bytes(k)) << algo << ": '" << k << "' differs after load";
  }
  for (const auto& missing : saved.keys()) {
    if (missing == "agent/algo") continue;  // identity check, optional (older checkpoints lack it)
    Archive partial;
    for (const auto& k : saved.keys())
      if (k != missing) partial.put_bytes(k, saved.get_bytes(k));
    auto c = make_agent(algo, AgentContext{env->spec(), cfg, 78});
    EXPECT_THROW(c->load(partial), CheckpointError)
        << algo << ": '" << missing << "' is saved but not needed";
  }
}

std::vector<std::string> agent_names() {
  std::vector<std::string> names;
  for (const auto& e : list_agents()) names.push_back(e.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllAgents, AgentState, ::testing::ValuesIn(agent_names()),
                         [](const auto& param_info) {
                           std::string s = param_info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

}  // namespace
