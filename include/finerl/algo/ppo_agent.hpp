#pragma once
// PPO agent class and its loss (exposed for tests).
#include <torch/torch.h>

#include <memory>

#include "finerl/algo/baseline_common.hpp"
#include "finerl/algo/ppo.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/nn/dense_mlp.hpp"
#include "finerl/nn/flat_params.hpp"

namespace finerl {

struct PpoLoss {
  torch::Tensor policy;  // -E min(rho A, clip(rho, 1-eps, 1+eps) A)              (PPO paper, eq. 7)
  torch::Tensor value;   // 1/2 E max((V - R)^2, (V_old + clip(V - V_old, -c, c) - R)^2), or 1/2 E (V - R)^2
  torch::Tensor approx_kl;  // E[(rho - 1) - ln rho]  (no gradient)
  torch::Tensor clip_frac;  // share of |rho - 1| > eps  (no gradient)
};
PpoLoss ppo_loss(const torch::Tensor& log_prob, const torch::Tensor& old_log_prob,
                 const torch::Tensor& advantage, const torch::Tensor& value, const torch::Tensor& old_value,
                 const torch::Tensor& returns, double clip, double vf_clip);

class PpoAgent final : public Agent {
 public:
  PpoAgent(const EnvSpec& spec, const PpoConfig& cfg, uint64_t seed);
  std::string name() const override { return "ppo"; }
  UpdateSchedule schedule() const override { return {cfg_.horizon, cfg_.horizon, 1}; }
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

  int64_t rollout_size() const { return static_cast<int64_t>(roll_.reward.size()); }

 private:
  struct Rollout {  // the current iteration's data; obs already normalised as the policy saw them
    std::vector<float> obs, next_obs, action, reward;
    std::vector<uint8_t> terminated, episode_end;
    void clear();
  };
  struct State {
    Rng explore;
    int64_t steps = 0, iterations = 0;
    std::vector<float> pending_action;  // raw (unclipped) sample of the last act(explore=true)
    bool has_pending = false;
  };
  void normalized(std::span<const float> obs, std::span<float> out) const;

  PpoConfig cfg_;
  int64_t obs_dim_, act_dim_;
  at::Generator gen_;
  nn::Mlp actor_{nullptr}, critic_{nullptr};
  torch::Tensor log_std_;
  // Actor, critic and log-std in one flat buffer (actor first), their gradients in another (autograd
  // accumulates into views), one DenseAdam pass per minibatch step; the actor acts on the flat-buffer engine.
  std::vector<torch::Tensor> params_;
  nn::FlatParams flat_;
  torch::Tensor grad_;
  nn::DenseAdam opt_;
  nn::DenseMlp actor_net_;
  nn::DenseTape act_tape_;
  RunningMeanStd obs_rms_;
  Rollout roll_;
  State state_;
  std::vector<float> norm_;                 // scratch for one normalised observation
  nn::StateFields fields_, policy_fields_;  // everything save/load and save_policy/load_policy hold
};

}  // namespace finerl
