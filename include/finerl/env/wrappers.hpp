#pragma once
// Env wrappers (Gymnasium semantics) and the action checks every env shares.
//  * TimeLimit: truncates the episode after `max_episode_steps` steps (0: never), keeping the true final
//  observation; its
//    step counter is part of get_state/set_state, so a restored env truncates at the same step.
//  * RescaleAction: the agent acts in [-1, 1]^n, mapped affinely onto the env's action box. It does not clip:
//  the
//    env clips before applying (as Gymnasium's Pendulum does), so algorithms may store unclipped actions.
// make_env() (registry.hpp) builds bare env -> TimeLimit -> RescaleAction.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "finerl/env/env.hpp"

namespace finerl {

// Throws EnvError unless `action` has spec.action.dim() elements, all finite:
//   "Pendulum: action has 2 elements, expected 1", "Pendulum: action[0] = nan is not finite".
// Every env calls this first in step(), so bare envs and wrapped envs reject bad actions the same way.
void check_action(const EnvSpec& spec, std::span<const float> action);
// Throws EnvError unless `state` has `expected` elements, all finite ("Pendulum: set_state got 3 values,
// ...").
void check_state(const EnvSpec& spec, std::span<const double> state, size_t expected);

// Forwards everything to the wrapped env; subclasses adjust spec_ and override what they change.
class EnvWrapper : public Env {
 public:
  explicit EnvWrapper(std::unique_ptr<Env> inner);
  const EnvSpec& spec() const override { return spec_; }
  std::span<const float> reset(uint64_t seed) override { return inner_->reset(seed); }
  StepResult step(std::span<const float> action) override { return inner_->step(action); }
  std::span<const InfoTerm> info() const override { return inner_->info(); }
  std::vector<double> get_state() const override { return inner_->get_state(); }
  void set_state(std::span<const double> state) override { inner_->set_state(state); }
  bool render(int width, int height, Frame& out) override { return inner_->render(width, height, out); }
  bool render_with_subgoals(int width, int height, std::span<const std::vector<float>> subgoals,
                            Frame& out) override {
    return inner_->render_with_subgoals(width, height, subgoals, out);
  }
  Env& inner() { return *inner_; }
  const Env& inner() const { return *inner_; }

 protected:
  std::unique_ptr<Env> inner_;
  EnvSpec spec_;  // the inner spec, as changed by this wrapper
};

class TimeLimit final : public EnvWrapper {
 public:
  // max_episode_steps >= 0; 0 = no limit (the wrapper still counts steps and enforces reset order).
  TimeLimit(std::unique_ptr<Env> inner, int max_episode_steps);
  std::span<const float> reset(uint64_t seed) override;
  // Truncates at the limit; a step after the episode ended (or before the first reset) throws EnvError.
  StepResult step(std::span<const float> action) override;
  // The inner state followed by [elapsed steps, episode-over flag].
  std::vector<double> get_state() const override;
  void set_state(std::span<const double> state) override;
  int64_t elapsed_steps() const { return elapsed_; }

 private:
  int64_t elapsed_ = 0;
  bool needs_reset_ = true;
};

class RescaleAction final : public EnvWrapper {
 public:
  // The inner action box must be bounded (UsageError otherwise). spec().action becomes Box [-1, 1]^n.
  explicit RescaleAction(std::unique_ptr<Env> inner);
  // a_env = low + (a + 1) / 2 * (high - low), no clipping; checks the agent's action first (check_action).
  StepResult step(std::span<const float> action) override;
  // The same map, for callers that log env-space actions.
  void to_env(std::span<const float> agent_action, std::span<float> env_action) const;

 private:
  std::vector<double> low_, half_range_;
  std::vector<float> buffer_;  // preallocated env-space action
};

}  // namespace finerl
