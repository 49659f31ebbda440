#pragma once
// ACER with constant trajectory length n ("FastACER" in the authors' lychanl/acer-release, the SusACER
// paper's ACER baseline; docs/algorithms.md):
//   A^m = sum_{k<m} gamma^k r_k + gamma^m V(s_m) - V(s_0),  IS^m = prod_{k<m} pi/pi_old,
//   rho^m = psi_b(IS^m),  d = (1/n) sum_m A^m rho^m;
//   actor ascent grad ln pi(a_0|s_0) d,  critic ascent grad V(s_0) d.
#include "finerl/algo/acer.hpp"

namespace finerl::acer {

struct AcerNConfig {
  CommonConfig common;
  int64_t n = 8;  // n * d steps at time divisor d (base value 8)
  static AcerNConfig from(const Config& c, const EnvSpec& spec);
};

// In LibTorch: the reference of acer_n_gradients.
Losses acer_n_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                     const torch::Tensor& std, double gamma, double b, double beta);
// The gradients of acer_n_losses on the engine, into actor_grad and critic_grad (overwritten).
LossStats acer_n_gradients(const WindowBatch& w, const DenseNets& nets, double std, double gamma, double b,
                           double beta, WhiteWindowScratch& s, std::span<float> actor_grad,
                           std::span<float> critic_grad);

class AcerNAgent final : public Agent {
 public:
  AcerNAgent(const AgentContext& ctx, const AcerNConfig& cfg);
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
  int n_;
  WhiteWindowScratch scratch_;
};

}  // namespace finerl::acer
