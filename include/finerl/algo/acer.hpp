#pragma once
// ACER (Wawrzynski 2009) as the TNNLS/ICONIP baseline, as the authors' code (lychanl/acerac) runs it
// (docs/algorithms.md): Gaussian policy with fixed std, trajectories of 1 + Geometric(1 - lambda) steps cut
// at episode ends, hard-truncated cumulative density ratios min(prod pi/pi_old, b), gradients at the first
// state of each trajectory.
#include "finerl/algo/common.hpp"

namespace finerl::acer {

// Values for the env's time divisor d (docs/algorithms.md, "Time divisor d"), as the baselines' from().
struct AcerConfig {
  CommonConfig common;
  double lambda = 0.9;  // per step: lambda_d = 1 - (1 - lambda) / d of the base value
  int64_t max_len =
      0;  // cap on the trajectory length, base steps x d (0 = auto: 1 + ceil(10 / (1 - lambda_d)))
  static AcerConfig from(const Config& c, const EnvSpec& spec);
};

// The ACER losses of one window batch (lengths inside `w`). std: [act].
// In LibTorch: the reference of acer_gradients.
Losses acer_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic, const torch::Tensor& std,
                   double gamma, double b, double beta);
// The gradients of acer_losses on the engine (only the windows' real states through the networks; the first-state
// losses of common.hpp), into actor_grad and critic_grad (overwritten).
LossStats acer_gradients(const WindowBatch& w, const DenseNets& nets, double std, double gamma, double b,
                         double beta, WhiteWindowScratch& s, std::span<float> actor_grad,
                         std::span<float> critic_grad);

class AcerAgent final : public Agent {
 public:
  AcerAgent(const AgentContext& ctx, const AcerConfig& cfg);
  std::string name() const override { return core_.name; }
  UpdateSchedule schedule() const override { return core_.schedule(); }
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override { core_.push(t); }
  void on_episode_start() override {}
  UpdateStats update() override;
  void save(Archive& ar) const override { core_.save(ar); }
  void load(const Archive& ar) override { core_.load(ar); }
  void save_policy(Archive& ar) const override { core_.save_policy(ar); }
  void load_policy(const Archive& ar) override { core_.load_policy(ar); }
  bool export_policy(const std::string& path) const override { return core_.export_policy(path); }
  std::optional<PolicyDescription> describe_policy() const override { return core_.describe_policy(); }

 private:
  AcerCore core_;
  double lambda_;  // per-step lambda_d
  int max_len_;
  std::vector<int32_t> lengths_;
  WhiteWindowScratch scratch_;
};

}  // namespace finerl::acer
