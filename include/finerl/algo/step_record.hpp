#pragma once
// The replay record of one agent Transition, built in one place for every off-policy agent: the step is
// stored once, and its true next observation only at an episode end (docs/replay.md, "Storage").
#include <span>

#include "finerl/algo/agent.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {

// Views into `t` and `behaviour`; nothing is copied until ReplayBuffer::push.
inline StepRecord to_step_record(const Transition& t, std::span<const float> behaviour = {},
                                 bool flagged = true) {
  StepRecord r;
  r.obs = t.obs;
  r.action = t.action;
  r.reward = static_cast<float>(t.reward);
  r.terminated = t.terminated;
  r.episode_end = t.terminated || t.truncated;
  if (r.episode_end) r.final_obs = t.next_obs;
  r.behaviour = behaviour;
  r.flagged = flagged;
  return r;
}

}  // namespace finerl
