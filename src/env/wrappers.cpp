#include "finerl/env/wrappers.hpp"

#include <cmath>
#include <string>

#include "finerl/core/config.hpp"  // format_double
#include "finerl/core/error.hpp"

namespace finerl {

void check_action(const EnvSpec& spec, std::span<const float> action) {
  if (action.size() != spec.action.dim())
    throw EnvError(spec.id + ": action has " + std::to_string(action.size()) + " elements, expected " +
                   std::to_string(spec.action.dim()));
  for (size_t i = 0; i < action.size(); ++i)
    if (!std::isfinite(action[i]))
      throw EnvError(spec.id + ": action[" + std::to_string(i) + "] = " +
                     (std::isnan(action[i]) ? std::string("nan")
                      : action[i] > 0       ? "inf"
                                            : "-inf") +
                     " is not finite");
}

void check_state(const EnvSpec& spec, std::span<const double> state, size_t expected) {
  if (state.size() != expected)
    throw EnvError(spec.id + ": set_state got " + std::to_string(state.size()) + " values, expected " +
                   std::to_string(expected) + " (state of another env?)");
  for (size_t i = 0; i < state.size(); ++i)
    if (!std::isfinite(state[i]))
      throw EnvError(spec.id + ": set_state value [" + std::to_string(i) + "] = " + format_double(state[i]) +
                     " is not finite");
}

EnvWrapper::EnvWrapper(std::unique_ptr<Env> inner) : inner_(std::move(inner)) {
  if (!inner_) throw UsageError("env wrapper: no env to wrap");
  spec_ = inner_->spec();
}

// ---- TimeLimit ----

TimeLimit::TimeLimit(std::unique_ptr<Env> inner, int max_episode_steps) : EnvWrapper(std::move(inner)) {
  if (max_episode_steps < 0)
    throw UsageError(spec_.id + ": TimeLimit needs max_episode_steps >= 0, got " +
                     std::to_string(max_episode_steps));
  spec_.max_episode_steps = max_episode_steps;
}

std::span<const float> TimeLimit::reset(uint64_t seed) {
  elapsed_ = 0;
  needs_reset_ = false;
  return inner_->reset(seed);
}

StepResult TimeLimit::step(std::span<const float> action) {
  if (needs_reset_)
    throw EnvError(spec_.id + (elapsed_ == 0 ? ": step() before reset()"
                                             : ": step() after the episode ended (terminated or truncated); "
                                               "call reset() first"));
  StepResult r = inner_->step(action);
  ++elapsed_;
  // As Gymnasium's TimeLimit: truncated at the limit even when the last step also terminated.
  if (spec_.max_episode_steps > 0 && elapsed_ >= spec_.max_episode_steps) r.truncated = true;
  needs_reset_ = r.terminated || r.truncated;
  return r;
}

std::vector<double> TimeLimit::get_state() const {
  std::vector<double> s = inner_->get_state();
  s.push_back(static_cast<double>(elapsed_));
  s.push_back(needs_reset_ ? 1.0 : 0.0);
  return s;
}

void TimeLimit::set_state(std::span<const double> state) {
  if (state.size() < 2)
    throw EnvError(spec_.id + ": set_state got " + std::to_string(state.size()) +
                   " values, expected the env state plus the time-limit counter");
  const double elapsed = state[state.size() - 2], flag = state.back();
  const bool in_limit = spec_.max_episode_steps == 0 || elapsed <= spec_.max_episode_steps;
  if (!(elapsed >= 0 && in_limit && elapsed < 9.0e15 && std::floor(elapsed) == elapsed) ||
      !(flag == 0.0 || flag == 1.0))
    throw EnvError(spec_.id + ": set_state has an invalid time-limit counter (" + format_double(elapsed) +
                   " steps of " + std::to_string(spec_.max_episode_steps) + ")");
  inner_->set_state(state.first(state.size() - 2));
  elapsed_ = static_cast<int64_t>(elapsed);
  needs_reset_ = flag != 0.0;
}

// ---- RescaleAction ----

RescaleAction::RescaleAction(std::unique_ptr<Env> inner) : EnvWrapper(std::move(inner)) {
  const Box& box = inner_->spec().action;
  for (size_t i = 0; i < box.dim(); ++i) {
    if (!std::isfinite(box.low[i]) || !std::isfinite(box.high[i]))
      throw UsageError(spec_.id + ": cannot rescale actions to the unbounded action box " + box.describe());
    low_.push_back(box.low[i]);
    half_range_.push_back(0.5 * (static_cast<double>(box.high[i]) - box.low[i]));
  }
  buffer_.resize(box.dim());
  spec_.action = Box::uniform(box.dim(), -1.0f, 1.0f);
}

void RescaleAction::to_env(std::span<const float> agent_action, std::span<float> env_action) const {
  for (size_t i = 0; i < low_.size(); ++i)
    env_action[i] =
        static_cast<float>(low_[i] + (static_cast<double>(agent_action[i]) + 1.0) * half_range_[i]);
}

StepResult RescaleAction::step(std::span<const float> action) {
  check_action(spec_, action);  // before mapping: the message shows the agent's value and index
  to_env(action, buffer_);
  return inner_->step(buffer_);
}

}  // namespace finerl
