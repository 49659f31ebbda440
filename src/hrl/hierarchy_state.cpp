// A hierarchy's checkpoint and policy file, and its registry entries. The checkpoint holds everything a resumed
// run needs to continue exactly: every level's learner (networks, optimisers, replay, random streams) under
// hrl/level<l>/, every SRD (FIFO and thresholds), the training controller mid-episode (current goals, actions,
// the transitions kept for hindsight), the hierarchy's random stream and learning counters.
#include <algorithm>

#include "controller.hpp"
#include "finerl/algo/sac_agent.hpp"
#include "finerl/core/error.hpp"
#include "finerl/env/goal/flat_goal_env.hpp"
#include "finerl/hrl/hierarchy.hpp"

namespace finerl::hrl {

namespace {

// A component's archive stored inside another under `prefix` (and taken out again).
void put_nested(Archive& ar, const std::string& prefix, const Archive& sub) {
  for (const auto& k : sub.keys()) ar.put_bytes(prefix + k, sub.get_bytes(k));
}
Archive get_nested(const Archive& ar, const std::string& prefix) {
  Archive sub;
  for (const auto& k : ar.keys())
    if (k.compare(0, prefix.size(), prefix) == 0) sub.put_bytes(k.substr(prefix.size()), ar.get_bytes(k));
  return sub;
}

void put_flag(Archive& ar, const std::string& key, bool v) {
  ar.put<uint8_t>(key, v ? 1 : 0);
}
bool get_flag(const Archive& ar, const std::string& key) {
  return ar.get<uint8_t>(key) != 0;
}

}  // namespace

void HierarchyAgent::save(Archive& ar) const {
  for (size_t l = 0; l < learners_.size(); ++l) {
    Archive sub;
    learners_[l]->save(sub);
    put_nested(ar, "hrl/level" + std::to_string(l) + "/", sub);
  }
  for (size_t l = 0; l < thresholds_.size(); ++l)
    thresholds_[l].save(ar, "hrl/srd" + std::to_string(l) + "/");
  ar.put_rng("hrl/rng/hierarchy", rng_);
  ar.put("hrl/total_steps", total_steps_);
  ar.put_vector("hrl/last_learn", last_learn_);
  put_flag(ar, "hrl/learn_pending", learn_pending_);
  ar.put("hrl/hl_actions", hl_actions_);
  ar.put("hrl/hl_ended", hl_ended_);
  ar.put("hrl/hl_achieved", hl_achieved_);
  ar.put("hrl/hl_steps", hl_steps_);
  ar.put("hrl/hl_dist_sum", hl_dist_sum_);
  ar.put_vector("hrl/hl_dist_hist", hl_dist_hist_);
  const Controller& c = *train_;
  ar.put("hrl/train/step", c.step);
  put_flag(ar, "hrl/train/over", c.over);
  for (size_t l = 0; l < c.level.size(); ++l) {
    const LevelRun& r = c.level[l];
    const std::string p = "hrl/train/level" + std::to_string(l) + "/";
    ar.put_vector(p + "goal", r.goal);
    ar.put_vector(p + "obs", r.obs);
    ar.put_vector(p + "part", r.part);
    ar.put_vector(p + "action", r.action);
    put_flag(ar, p + "active", r.active);
    put_flag(ar, p + "testing", r.testing);
    put_flag(ar, p + "deterministic", r.deterministic);
    ar.put(p + "n", r.n);
    ar.put(p + "start", r.start);
    ar.put(p + "delta_t", r.delta_t);
    const LevelEpisode& e = r.ep;
    ar.put(p + "ep/n", e.n);
    ar.put_vector(p + "ep/part", e.part);
    ar.put_vector(p + "ep/next_part", e.next_part);
    ar.put_vector(p + "ep/action", e.action);
    ar.put_vector(p + "ep/achieved_next", e.achieved_next);
    ar.put_vector(p + "ep/reward", e.reward);
    ar.put_vector(p + "ep/dt", e.dt);
    ar.put_vector(p + "ep/dt_next", e.dt_next);
    ar.put_vector(p + "ep/done", e.done);
    ar.put_vector(p + "ep/t_next", e.t_next);
  }
}

void HierarchyAgent::load(const Archive& ar) {
  if (!ar.has("hrl/total_steps"))
    throw CheckpointError("the checkpoint holds no hierarchy state (hrl/*): it was written by another agent");
  for (size_t l = 0; l < learners_.size(); ++l) {
    const std::string p = "hrl/level" + std::to_string(l) + "/";
    if (!ar.has(p + "agent/steps"))
      throw CheckpointError("the checkpoint has no learner for level " + std::to_string(l) + " (" + p +
                            "*): it was written by a hierarchy with fewer levels");
    learners_[l]->load(get_nested(ar, p));
  }
  for (size_t l = 0; l < thresholds_.size(); ++l)
    thresholds_[l].load(ar, "hrl/srd" + std::to_string(l) + "/");
  ar.get_rng("hrl/rng/hierarchy", rng_);
  total_steps_ = ar.get<int64_t>("hrl/total_steps");
  const auto last = ar.get_vector<int64_t>("hrl/last_learn");
  if (last.size() != last_learn_.size())
    throw CheckpointError("hrl/last_learn has " + std::to_string(last.size()) + " levels, this hierarchy " +
                          std::to_string(last_learn_.size()));
  last_learn_ = last;
  learn_pending_ = get_flag(ar, "hrl/learn_pending");
  hl_actions_ = ar.get<int64_t>("hrl/hl_actions");
  hl_ended_ = ar.get<int64_t>("hrl/hl_ended");
  hl_achieved_ = ar.get<int64_t>("hrl/hl_achieved");
  hl_steps_ = ar.get<int64_t>("hrl/hl_steps");
  hl_dist_sum_ = ar.get<double>("hrl/hl_dist_sum");
  ar.get_into<int64_t>("hrl/hl_dist_hist", hl_dist_hist_);
  Controller& c = *train_;
  c.step = ar.get<int64_t>("hrl/train/step");
  c.over = get_flag(ar, "hrl/train/over");
  for (size_t l = 0; l < c.level.size(); ++l) {
    LevelRun& r = c.level[l];
    const std::string p = "hrl/train/level" + std::to_string(l) + "/";
    ar.get_into<float>(p + "goal", r.goal);
    ar.get_into<float>(p + "obs", r.obs);
    ar.get_into<float>(p + "part", r.part);
    ar.get_into<float>(p + "action", r.action);
    r.active = get_flag(ar, p + "active");
    r.testing = get_flag(ar, p + "testing");
    r.deterministic = get_flag(ar, p + "deterministic");
    r.n = ar.get<int64_t>(p + "n");
    r.start = ar.get<int64_t>(p + "start");
    r.delta_t = ar.get<double>(p + "delta_t");
    LevelEpisode& e = r.ep;
    e.n = ar.get<int>(p + "ep/n");
    e.part = ar.get_vector<float>(p + "ep/part");
    e.next_part = ar.get_vector<float>(p + "ep/next_part");
    e.action = ar.get_vector<float>(p + "ep/action");
    e.achieved_next = ar.get_vector<float>(p + "ep/achieved_next");
    e.reward = ar.get_vector<float>(p + "ep/reward");
    e.dt = ar.get_vector<float>(p + "ep/dt");
    e.dt_next = ar.get_vector<float>(p + "ep/dt_next");
    e.done = ar.get_vector<uint8_t>(p + "ep/done");
    e.t_next = ar.get_vector<int64_t>(p + "ep/t_next");
    const auto n = static_cast<size_t>(std::max(0, e.n));
    if (e.n < 0 || e.reward.size() != n || e.done.size() != n || e.part.size() != n * r.part.size() ||
        e.action.size() != n * r.action.size())
      throw CheckpointError(p + "ep: the stored episode of " + std::to_string(e.n) +
                            " transitions has inconsistent sizes (corrupt checkpoint)");
  }
}

void HierarchyAgent::save_policy(Archive& ar) const {
  for (size_t l = 0; l < learners_.size(); ++l) {
    Archive sub;
    learners_[l]->save_policy(sub);
    put_nested(ar, "hrl/level" + std::to_string(l) + "/", sub);
  }
  // The SRD in force is part of the test-time behaviour (when a lower level counts a subgoal as reached).
  for (size_t l = 0; l < thresholds_.size(); ++l)
    thresholds_[l].save(ar, "hrl/srd" + std::to_string(l) + "/");
}

void HierarchyAgent::load_policy(const Archive& ar) {
  for (size_t l = 0; l < learners_.size(); ++l)
    learners_[l]->load_policy(get_nested(ar, "hrl/level" + std::to_string(l) + "/"));
  for (size_t l = 0; l < thresholds_.size(); ++l)
    thresholds_[l].load(ar, "hrl/srd" + std::to_string(l) + "/");
}

namespace {

std::unique_ptr<Agent> make_hierarchy(const AgentContext& ctx, HrlAlgo algo) {
  const goal::GoalTaskSpec task = goal::goal_task_spec(ctx.spec.id);
  const int64_t total = ctx.config.get_int("train.steps", 100'000, Range::at_least(1));
  auto cfg = HierarchyConfig::from(ctx.config, algo, task, ctx.spec.max_episode_steps, total);
  return std::make_unique<HierarchyAgent>(ctx.spec, task, std::move(cfg), ctx.seed);
}

}  // namespace

std::unique_ptr<Agent> make_hac_agent(const AgentContext& ctx) {
  return make_hierarchy(ctx, HrlAlgo::Hac);
}
std::unique_ptr<Agent> make_hits_agent(const AgentContext& ctx) {
  return make_hierarchy(ctx, HrlAlgo::Hits);
}

std::vector<AgentFactoryEntry> hrl_agents() {
  const std::vector<std::pair<std::string, std::string>> view = {{"env.goal_view", "hierarchy"}};
  return {{"hac", "HAC: goal-conditioned hierarchy of SAC levels with hindsight (goal tasks; docs/hrl.md)",
           make_hac_agent, view},
          {"hits", "HiTS: HAC with timed subgoals (goal tasks; docs/hrl.md)", make_hits_agent, view}};
}

}  // namespace finerl::hrl
