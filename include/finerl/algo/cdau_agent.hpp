#pragma once
// CDAU agent class.
#include <torch/torch.h>

#include <memory>

#include "finerl/algo/baseline_common.hpp"
#include "finerl/algo/cdau.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/explore/ou_noise.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {

class CdauAgent final : public Agent {
 public:
  CdauAgent(const EnvSpec& spec, const CdauConfig& cfg, uint64_t seed);
  std::string name() const override { return "cdau"; }
  UpdateSchedule schedule() const override {
    return {cfg_.learning_starts, cfg_.update_every, cfg_.gradient_steps};
  }
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override;
  void on_episode_start() override { ou_.reset(state_.explore); }
  UpdateStats update() override;
  void save(Archive& ar) const override;
  void load(const Archive& ar) override;
  void save_policy(Archive& ar) const override;
  void load_policy(const Archive& ar) override;
  bool export_policy(const std::string& path) const override;
  std::optional<PolicyDescription> describe_policy() const override;
  const OuNoise& noise() const { return ou_; }

 private:
  using State = baseline::OffPolicyState;
  torch::Tensor policy(const torch::Tensor& obs) { return torch::tanh(actor_->forward(obs)); }
  torch::Tensor advantage(const torch::Tensor& obs, const torch::Tensor& act) {
    return adv_->forward(torch::cat({obs, act}, 1)).squeeze(-1);
  }

  CdauConfig cfg_;
  int64_t obs_dim_, act_dim_;
  at::Generator gen_;
  nn::Mlp actor_{nullptr}, value_{nullptr}, value_target_{nullptr}, adv_{nullptr};
  std::unique_ptr<torch::optim::RMSprop> actor_opt_, critic_opt_;
  OuNoise ou_;
  ReplayBuffer replay_;
  TransitionBatch batch_;
  baseline::Row obs_row_;
  State state_;
  nn::StateFields fields_;  // everything save/load hold
};

}  // namespace finerl
