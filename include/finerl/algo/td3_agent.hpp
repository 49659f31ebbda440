#pragma once
// TD3 agent class.
#include <torch/torch.h>

#include <memory>

#include "finerl/algo/baseline_common.hpp"
#include "finerl/algo/td3.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/nn/dense_mlp.hpp"
#include "finerl/nn/flat_params.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {

class Td3Agent final : public Agent {
 public:
  Td3Agent(const EnvSpec& spec, const Td3Config& cfg, uint64_t seed);
  ~Td3Agent() override;
  std::string name() const override { return "td3"; }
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
  std::optional<PolicyDescription> describe_policy() const override;

 private:
  struct State : baseline::OffPolicyState {
    double last_actor_loss = 0.0;  // reported between the delayed actor updates
  };
  struct Workspace;  // the update's preallocated buffers and tapes (td3.cpp)

  Td3Config cfg_;
  int64_t obs_dim_, act_dim_;
  at::Generator gen_;
  // LibTorch modules (initialisation, checkpoint names, export) whose parameters live in one flat buffer each;
  // the flat-buffer engine (nn/dense_mlp.hpp) computes on that memory.
  nn::Mlp actor_{nullptr}, actor_target_{nullptr};  // mu(s) = tanh(actor(s))
  baseline::TwinQ critic_{nullptr}, critic_target_{nullptr};
  nn::DenseMlp actor_net_;
  nn::FlatParams actor_params_, actor_target_params_, critic_params_, critic_target_params_;
  std::vector<float> actor_grad_, critic_grad_;
  nn::DenseAdam actor_opt_, critic_opt_;
  ReplayBuffer replay_;
  TransitionBatch batch_;
  std::unique_ptr<Workspace> ws_;
  State state_;
  nn::StateFields fields_;  // everything save/load hold
};

}  // namespace finerl
