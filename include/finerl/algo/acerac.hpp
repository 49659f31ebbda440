#pragma once
// ACERAC, TNNLS version (TNNLS 2024, Algorithm 1; docs/algorithms.md): AR(1) action noise, noise-value
// critic W(u, s) with input [s, u], n-step action sequences whose density ratio is softly truncated, and the
// gamma^L grad_theta W term.
#include "finerl/algo/acer.hpp"
#include "finerl/explore/ar1.hpp"

namespace finerl::acer {

struct AceracConfig {
  CommonConfig common;
  int64_t n = 2;       // window: n * d at time divisor d (base value 2)
  double alpha = 0.5;  // AR(1) coefficient per step: alpha^(1/d) of the base value
  // Authors' code (lychanl/acerac; docs/algorithms.md, "Compatibility options"), default off: scale the
  // likelihood and critic terms by 1/L (not the gamma^L grad W term) and average the bound penalty over the
  // window's states.
  bool compat_length_scaling = false;
  // Authors' code: rewards discounted with gamma^(k+1) instead of gamma^k (W ~ gamma W_true).
  bool compat_reward_discount_shift = false;
  static AceracConfig from(const Config& c, const EnvSpec& spec);
};

struct AceracParams {
  double alpha, gamma, b, beta;
  bool compat_length_scaling = false, compat_reward_discount_shift = false;
};

// TNNLS Alg. 1 losses of one window batch (behaviour = stored actor means, prev_* = step j-1), in LibTorch:
// the reference that acerac_gradients is tested against (differentiate them with autograd).
Losses acerac_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                     const torch::Tensor& std, const AceracParams& p);

// Buffers of acerac_gradients, sized on first use at a batch shape and reused without allocating.
struct AceracScratch {
  nn::DenseTape actor, actor_prev, critic_prev, critic_last;
  std::vector<float> x_prev;                    // [B, act]  X_{j-1} (zero at an episode start)
  std::vector<float> in_prev, in_last;          // [B, obs + act]  [s_j, u_{j-1}] and [s_{j+L}, u_{j+L-1}]
  std::vector<float> e_over_sd;                 // [B, n, act]  mask_k (xi_k - alpha xi_{k-1}) / sd_k^2
  std::vector<float> d_actor;                   // [B, n + 1, act]  dLoss/dA(s_{j+k})
  std::vector<float> d_w_prev, d_w_last;        // [B]  dLoss/dW
  std::vector<float> d_in_last;                 // [B, obs + act]  dLoss/d[s_{j+L}, u_{j+L-1}]
  std::vector<double> rho, dr, boot, logp_now;  // [B]
};

// The gradients of acerac_losses' actor loss (theta only) and critic loss (nu only), differentiated by hand
// and computed on the engine: the same function of the same window batch, without LibTorch (one BLAS call
// per layer and direction; docs/benchmarks.md, "Small networks"). Overwrites actor_grad and critic_grad (the
// layouts of the networks' flat parameters); returns the losses' values and the ratio and d statistics.
LossStats acerac_gradients(const WindowBatch& w, const DenseNets& nets, std::span<const float> std,
                           const AceracParams& p, AceracScratch& s, std::span<float> actor_grad,
                           std::span<float> critic_grad);

class AceracAgent final : public Agent {
 public:
  AceracAgent(const AgentContext& ctx, const AceracConfig& cfg);
  std::string name() const override { return core_.name; }
  UpdateSchedule schedule() const override { return core_.schedule(); }
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override { core_.push(t); }
  void on_episode_start() override { noise_.reset(); }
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
  AceracParams params_;
  Ar1Process noise_;
  std::vector<float> xi_;
  std::vector<float> std_;  // the exploration std per action dim
  AceracScratch scratch_;
};

}  // namespace finerl::acer
