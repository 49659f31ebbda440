#pragma once
// A minimal train/eval loop for the baseline tests, with the Trainer's call order (act -> env.step -> observe
// -> update when step >= learning_starts and step % update_every == 0). Kept here so the tests depend on env
// + algo only.
#include <cmath>
#include <vector>

#include "finerl/algo/agent.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"

namespace finerl::test {

struct Loop {
  Env& env;
  Agent& agent;
  UpdateSchedule sch;
  Rng seeds;
  std::vector<float> obs, next, act;
  bool in_episode = false;
  int64_t step = 0;

  Loop(Env& e, Agent& a, uint64_t seed)
      : env(e),
        agent(a),
        sch(a.schedule()),
        seeds(seed),
        obs(e.spec().observation.dim()),
        next(e.spec().observation.dim()),
        act(e.spec().action.dim()) {}

  // Runs n env steps; appends every action and every update's stats when the logs are given.
  void run(int64_t n, std::vector<float>* actions = nullptr, std::vector<UpdateStats>* stats = nullptr) {
    for (int64_t k = 0; k < n; ++k) {
      if (!in_episode) {
        const auto o = env.reset(seeds.next_u64());
        obs.assign(o.begin(), o.end());
        agent.on_episode_start();
        in_episode = true;
      }
      agent.act(obs, true, act);
      if (actions) actions->insert(actions->end(), act.begin(), act.end());
      const auto r = env.step(act);
      next.assign(r.obs.begin(), r.obs.end());
      agent.observe(Transition{obs, act, r.reward, r.terminated, r.truncated, next});
      ++step;
      if (r.terminated || r.truncated)
        in_episode = false;
      else
        std::swap(obs, next);
      if (step >= sch.learning_starts && step % sch.update_every == 0)
        for (int64_t u = 0; u < sch.updates_per_call; ++u) {
          auto s = agent.update();
          if (stats) stats->push_back(std::move(s));
        }
    }
  }
};

// Mean return of `episodes` deterministic episodes from seeds 1000, 1001, ...
inline double evaluate(Env& env, Agent& agent, int episodes) {
  std::vector<float> obs(env.spec().observation.dim()), act(env.spec().action.dim());
  double total = 0.0;
  for (int e = 0; e < episodes; ++e) {
    const auto o = env.reset(1000 + static_cast<uint64_t>(e));
    obs.assign(o.begin(), o.end());
    for (;;) {
      agent.act(obs, false, act);
      const auto r = env.step(act);
      total += r.reward;
      if (r.terminated || r.truncated) break;
      obs.assign(r.obs.begin(), r.obs.end());
    }
  }
  return total / episodes;
}

inline double stat(const UpdateStats& s, const std::string& name) {
  for (const auto& [k, v] : s.values)
    if (k == name) return v;
  return std::nan("");
}

}  // namespace finerl::test
