#pragma once
// SAC agent class (exposed for the HRL agents, which build their levels on it). Its update and acting run on the
// flat-buffer MLP engine (nn/dense_mlp.hpp): no LibTorch op in the update but the two noise draws.
#include <torch/torch.h>

#include <memory>

#include "finerl/algo/baseline_common.hpp"
#include "finerl/algo/sac.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/nn/dense_mlp.hpp"
#include "finerl/nn/flat_params.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {

class SacAgent final : public Agent {
 public:
  SacAgent(const EnvSpec& spec, const SacConfig& cfg, uint64_t seed);
  ~SacAgent() override;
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
  std::optional<PolicyDescription> describe_policy() const override;
  const SacConfig& config() const { return cfg_; }
  int64_t replay_size() const { return replay_.size(); }

 private:
  using State = baseline::OffPolicyState;  // everything mutable besides networks, optimisers and replay
  struct Workspace;                        // the update's preallocated buffers and tapes (sac.cpp)

  SacConfig cfg_;
  int64_t obs_dim_, act_dim_;
  at::Generator gen_;
  // The networks are LibTorch modules (initialisation, checkpoint names, TorchScript export) whose parameters
  // live in one flat buffer each; the flat-buffer engine (nn/dense_mlp.hpp) computes on that memory.
  nn::Mlp actor_{nullptr};  // obs -> [mean, log_std]
  baseline::TwinQ critic_{nullptr}, critic_target_{nullptr};
  torch::Tensor log_alpha_;         // [1]
  nn::DenseMlp actor_net_, q_net_;  // shapes; the twin critic is two q_net_ blocks, one after the other
  nn::FlatParams actor_params_, critic_params_, target_params_;
  std::vector<float> actor_grad_, critic_grad_;
  nn::DenseAdam actor_opt_, critic_opt_, alpha_opt_;
  ReplayBuffer replay_;
  TransitionBatch batch_;
  std::unique_ptr<Workspace> ws_;
  State state_;
  nn::StateFields fields_;  // everything save/load hold
};

}  // namespace finerl
