#pragma once
// Uniform-random reference agent: actions ~ U[-1, 1]^dim, no learning. Wires the whole machinery (trainer,
// logging, checkpoints, CLI) end to end without LibTorch; its "update" counts calls so schedules are
// testable.
#include <memory>

#include "finerl/algo/agent.hpp"
#include "finerl/core/config.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"

namespace finerl {

struct RandomAgentConfig {
  int64_t learning_starts = 0;
  int64_t update_every = 1;
  static RandomAgentConfig from(const Config& c);
};

class RandomAgent final : public Agent {
 public:
  RandomAgent(const EnvSpec& spec, const RandomAgentConfig& cfg, uint64_t seed);
  std::string name() const override { return "random"; }
  UpdateSchedule schedule() const override { return {cfg_.learning_starts, cfg_.update_every, 1}; }
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override;
  void on_episode_start() override { ++state_.episodes; }
  UpdateStats update() override;
  void save(Archive& ar) const override;
  void load(const Archive& ar) override;
  void save_policy(Archive& ar) const override;
  void load_policy(const Archive& ar) override;

 private:
  struct State {  // everything mutable, checkpointed whole
    Rng explore;
    int64_t observed = 0, updates = 0, episodes = 0;
    double reward_sum = 0.0;
  };
  size_t act_dim_;
  RandomAgentConfig cfg_;
  State state_;
};

}  // namespace finerl
