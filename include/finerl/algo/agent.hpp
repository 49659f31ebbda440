#pragma once
// The agent interface. Agents act in the normalised action box [-1, 1] (the env wrapper rescales), own their
// replay data and networks, and serialise their whole mutable state (weights, optimiser moments, replay
// buffer, exploration state, random streams) into an Archive so that a resumed run continues exactly.
//
// The Trainer drives an agent like this (see train/trainer.cpp):
//   on_episode_start(); loop { act(obs, explore=true, a); env.step(a); observe(transition);
//                             if (step >= learning_starts && step % update_every == 0) update(); }
// Evaluation calls on_test_episode_start(); loop { act(obs, explore=false, a); env.step(a);
// if (observe_test(next_obs, terminated, truncated)) end the episode; } on a separate env; it must not touch
// exploration state or random streams used for training.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "finerl/algo/policy.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"

namespace finerl {

struct Transition {
  std::span<const float> obs;       // s_t
  std::span<const float> action;    // a_t as sent to the env (in [-1, 1] space, possibly unclipped)
  double reward = 0.0;              // r_t
  bool terminated = false;          // true terminal at t+1 (do not bootstrap)
  bool truncated = false;           // episode cut after this step (time limit); bootstrap from next_obs
  std::span<const float> next_obs;  // s_{t+1}; at an episode end this is the TRUE final observation
};

// Scalars reported by one update (losses, rho statistics ...). The trainer averages them between evaluations
// and writes them to metrics.csv with the given names.
struct UpdateStats {
  std::vector<std::pair<std::string, double>> values;
  void add(std::string name, double v) { values.emplace_back(std::move(name), v); }
};

// When the trainer calls update(): after `learning_starts` env steps, every `update_every` env steps,
// `updates_per_call` times.
struct UpdateSchedule {
  int64_t learning_starts = 0;
  int64_t update_every = 1;
  int64_t updates_per_call = 1;
};

// act()'s input check: UsageError naming both sizes when obs does not have `dim` entries.
inline void check_observation_size(std::span<const float> obs, int64_t dim) {
  if (static_cast<int64_t>(obs.size()) != dim)
    throw UsageError("observation has " + std::to_string(obs.size()) + " entries, the agent expects " +
                     std::to_string(dim));
}

class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::string name() const = 0;  // registry name ("acerac", "sac" ...)
  // The schedule this agent's config asks for (the trainer reads it; config keys train.* override).
  virtual UpdateSchedule schedule() const = 0;

  // explore=true: behaviour policy (noise, sustain ...); explore=false: deterministic A(s), no state change.
  virtual void act(std::span<const float> obs, bool explore, std::span<float> action) = 0;
  // Stores the last transition, together with whatever behaviour data act() computed for it.
  virtual void observe(const Transition& t) = 0;
  // Called before the first act() of every training episode: resets noise / sustain state.
  virtual void on_episode_start() = 0;
  // One update call (e.g. one gradient step; for PPO one full iteration over its rollout).
  virtual UpdateStats update() = 0;

  // Whole mutable state, for exact resume.
  virtual void save(Archive& ar) const = 0;
  virtual void load(const Archive& ar) = 0;
  // Only what act(explore=false) needs (weights, observation normaliser): used for best/eval/render.
  virtual void save_policy(Archive& ar) const = 0;
  virtual void load_policy(const Archive& ar) = 0;
  // Deployment export (TorchScript-loadable weights file); default: not supported.
  virtual bool export_policy(const std::string& /*path*/) const { return false; }
  // The deterministic policy act(obs, explore=false) computes, as plain data (algo/policy.hpp), up to the
  // clip to [-1, 1] the env applies to an unbounded action (the description includes it), for `finerl export`; the env part (action bounds, control period) is left to the exporter. Default: none (this
  // agent's policy is not one feed-forward network, e.g. a hierarchy).
  virtual std::optional<PolicyDescription> describe_policy() const { return std::nullopt; }

  // ---- hooks for agents that end episodes themselves (goal-conditioned hierarchies); flat agents keep the
  // defaults ----

  // Hierarchies end an episode when the top level has spent its budget of subgoals (HAC: Levy et al.,
  // "Learning Multi-Level Hierarchies with Hindsight", ICLR 2019, H attempts per level; "graph done" in the
  // reference code of HiTS: Guertler et al., "Hierarchical Reinforcement Learning with Timed Subgoals",
  // NeurIPS 2021). Asked after every observe() in training: true makes the trainer end the episode there, as
  // a truncation (counted as a finished training episode with its return; the env is reset before the next
  // step). The agent has already treated that transition as its episode's last.
  virtual bool ended_episode() const { return false; }
  // Test episodes (evaluation, render, any deterministic rollout): called before the first act(explore=false)
  // of each; it must not touch training state or random streams used for training.
  virtual void on_test_episode_start() {}
  // Called after each env step of a test episode with the step's result (the agent may update its test-time
  // controller, e.g. a hierarchy's current subgoal); returns true when the agent ends the episode itself.
  virtual bool observe_test(std::span<const float> /*next_obs*/, bool /*terminated*/, bool /*truncated*/) {
    return false;
  }
  // The live subgoals of the test-time controller, top level first, each in the env's subgoal layout (native
  // units), for pictures. Empty for flat agents.
  virtual std::vector<std::vector<float>> test_subgoals() const { return {}; }
};

}  // namespace finerl
