#pragma once
// ACERAC, TNNLS version (TNNLS 2024, Algorithm 1; docs/algorithms.md): AR(1) action noise, noise-value
// critic W(u, s) with input [s, u], n-step action sequences whose density ratio is softly truncated, and the
// gamma^L grad_theta W term.
#include "finerl/algo/acer.hpp"
#include "finerl/explore/ar1.hpp"

namespace finerl::acer {

struct AceracConfig {
  CommonConfig common;
  int64_t n = 2;       // base window; n * d at time divisor d
  double alpha = 0.5;  // base AR(1) coefficient; alpha^(1/d)
  // Authors' code (lychanl/acerac; docs/algorithms.md, "Compatibility options"), default off: scale the
  // likelihood and critic terms by 1/L (not the gamma^L grad W term) and average the bound penalty over the
  // window's states.
  bool compat_length_scaling = false;
  // Authors' code: rewards discounted with gamma^(k+1) instead of gamma^k (W ~ gamma W_true).
  bool compat_reward_discount_shift = false;
  static AceracConfig read(const Config& c);
};

struct AceracParams {
  double alpha, gamma, b, beta;
  bool compat_length_scaling = false, compat_reward_discount_shift = false;
};

// TNNLS Alg. 1 losses of one window batch (behaviour = stored actor means, prev_* = step j-1).
Losses acerac_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                     const torch::Tensor& std, const AceracParams& p);

class AceracAgent final : public AcerAgentBase {
 public:
  AceracAgent(const AgentContext& ctx, const AceracConfig& cfg);
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override { push(t); }
  void on_episode_start() override { noise_.reset(); }
  UpdateStats update() override;
  const Ar1Process& noise() const { return noise_; }

 protected:
  void save_extra(Archive& ar) const override { noise_.save(ar, "agent/noise"); }
  void load_extra(const Archive& ar) override { noise_.load(ar, "agent/noise"); }

 private:
  int n_;
  AceracParams params_;
  Ar1Process noise_;
  std::vector<float> xi_;
};

}  // namespace finerl::acer
