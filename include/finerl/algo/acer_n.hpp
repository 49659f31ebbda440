#pragma once
// ACER with constant trajectory length n ("FastACER" in the authors' lychanl/acer-release, the SusACER
// paper's ACER baseline; docs/algorithms.md):
//   A^m = sum_{k<m} gamma^k r_k + gamma^m V(s_m) - V(s_0),  IS^m = prod_{k<m} pi/pi_old,  rho^m =
//   psi_b(IS^m), d = (1/n) sum_m A^m rho^m;  actor ascent grad ln pi(a_0|s_0) d,  critic ascent grad V(s_0)
//   d.
#include "finerl/algo/acer.hpp"

namespace finerl::acer {

struct AcerNConfig {
  CommonConfig common;
  int64_t n = 8;  // base value; n * d steps at time divisor d
  static AcerNConfig read(const Config& c);
};

Losses acer_n_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                     const torch::Tensor& std, double gamma, double b, double beta);

class AcerNAgent final : public AcerAgentBase {
 public:
  AcerNAgent(const AgentContext& ctx, const AcerNConfig& cfg);
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override { push(t); }
  void on_episode_start() override {}
  UpdateStats update() override;

 private:
  int n_;
};

}  // namespace finerl::acer
