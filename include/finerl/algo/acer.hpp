#pragma once
// ACER (Wawrzynski 2009) as the TNNLS/ICONIP baseline, as the authors' code (lychanl/acerac) runs it
// (docs/algorithms.md): Gaussian policy with fixed std, trajectories of 1 + Geometric(1 - lambda) steps cut
// at episode ends, hard-truncated cumulative density ratios min(prod pi/pi_old, b), gradients at the first
// state of each trajectory.
#include "finerl/algo/common.hpp"

namespace finerl::acer {

struct AcerConfig {
  CommonConfig common;
  double lambda = 0.9;  // base value; lambda_d = 1 - (1 - lambda) / d
  int64_t max_len = 0;  // cap on the trajectory length (0 = auto: 1 + ceil(10 / (1 - lambda_d)))
  static AcerConfig read(const Config& c);
};

// The ACER losses of one window batch (lengths inside `w`). std: [act].
Losses acer_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic, const torch::Tensor& std,
                   double gamma, double b, double beta);

class AcerAgent final : public AcerAgentBase {
 public:
  AcerAgent(const AgentContext& ctx, const AcerConfig& cfg);
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override { push(t); }
  void on_episode_start() override {}
  UpdateStats update() override;

 private:
  double lambda_;  // per-step lambda_d
  int max_len_;
  std::vector<int32_t> lengths_;
};

}  // namespace finerl::acer
