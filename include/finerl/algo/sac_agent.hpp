#pragma once
// SAC agent class (exposed for the HRL agents, which build their levels on it).
#include <torch/torch.h>

#include <memory>

#include "finerl/algo/baseline_common.hpp"
#include "finerl/algo/sac.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {

class SacAgent final : public Agent {
 public:
  SacAgent(const EnvSpec& spec, const SacConfig& cfg, uint64_t seed);
  std::string name() const override { return "sac"; }
  UpdateSchedule schedule() const override {
    return {cfg_.learning_starts, cfg_.update_every, cfg_.gradient_steps};
  }
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override;
  void on_episode_start() override {}
  UpdateStats update() override;
  void save(Archive& ar) const override;
  void load(const Archive& ar) override;
  void save_policy(Archive& ar) const override;
  void load_policy(const Archive& ar) override;
  bool export_policy(const std::string& path) const override;

 private:
  using State = baseline::OffPolicyState;  // everything mutable besides networks, optimisers and replay
  std::pair<torch::Tensor, torch::Tensor> mean_log_std(const torch::Tensor& obs);

  SacConfig cfg_;
  int64_t obs_dim_, act_dim_;
  at::Generator gen_;
  nn::Mlp actor_{nullptr};  // obs -> [mean, log_std]
  baseline::TwinQ critic_{nullptr}, critic_target_{nullptr};
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_opt_, critic_opt_, alpha_opt_;
  ReplayBuffer replay_;
  TransitionBatch batch_;
  baseline::Row obs_row_;
  State state_;
  nn::StateFields fields_;  // everything save/load hold
};

}  // namespace finerl
