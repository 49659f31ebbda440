#pragma once
// SusACER ("Actor-Critic with Variable Time Discretization via Sustained Actions", ICONIP 2023): actions
// sustained with probability 1 - p_t (E_t = 1/p_t, eq. 11), behaviour std sigma / sqrt(E_t) (§4.2),
// trajectories of n steps starting at decision steps, per-step ratios of eq. 3/4 with the current p,
// d = (1/n) sum_m A^m psi_b(IS^m), actor gradient from the first action's density.
#include "finerl/algo/acer.hpp"
#include "finerl/explore/sustain.hpp"

namespace finerl::acer {

struct SusacerConfig {
  CommonConfig common;
  int64_t n = 8;     // trajectory length = L_max: n * d at time divisor d (base value 8)
  double e0 = 4.0;   // E_0 (not scaled)
  double t_e = 1e5;  // T_E in env steps: x d of the base value
  // Authors' code (lychanl/acer-release, tag SusACER; docs/algorithms.md, "Compatibility options"), default
  // off: keep the behaviour std at sigma (their 1/sqrt(E_t) scaling is dead code).
  bool compat_constant_std = false;
  // Authors' pre-2023 code: multiply IS^m by K/N, the fraction of decision steps in the buffer.
  bool compat_decision_fraction = false;
  static SusacerConfig from(const Config& c, const EnvSpec& spec);
};

// Behaviour fields stored per step.
enum SusBehaviour : int { kLogPiEnv = 0, kLogPiA = 1, kKind = 2, kSusBehaviourDim = 3 };

struct SusacerParams {
  double gamma, b, beta;
  double p;           // current decision probability p = 1 / E_now
  double log_weight;  // log of the extra IS factor (compat K/N), 0 by default
};

// std: the CURRENT behaviour std [act] (sigma / sqrt(E_now)). In LibTorch: the reference of susacer_gradients.
Losses susacer_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                      const torch::Tensor& std, const SusacerParams& p);
// The gradients of susacer_losses on the engine (white_window_forward / white_window_gradients, common.hpp),
// into actor_grad and critic_grad (overwritten); std the current behaviour std (every dim).
LossStats susacer_gradients(const WindowBatch& w, const DenseNets& nets, double std, const SusacerParams& p,
                            WhiteWindowScratch& s, std::span<float> actor_grad, std::span<float> critic_grad);

class SusacerAgent final : public Agent {
 public:
  SusacerAgent(const AgentContext& ctx, const SusacerConfig& cfg);
  std::string name() const override { return core_.name; }
  UpdateSchedule schedule() const override { return core_.schedule(); }
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override;
  void on_episode_start() override { sustain_.reset(); }
  UpdateStats update() override;
  void save(Archive& ar) const override { core_.save(ar); }
  void load(const Archive& ar) override { core_.load(ar); }
  void save_policy(Archive& ar) const override { core_.save_policy(ar); }
  void load_policy(const Archive& ar) override { core_.load_policy(ar); }
  bool export_policy(const std::string& path) const override { return core_.export_policy(path); }
  std::optional<PolicyDescription> describe_policy() const override { return core_.describe_policy(); }

  double expected_duration() const { return sustain_.schedule().expected_duration(core_.env_steps); }
  double behaviour_std() const;  // sigma / sqrt(E_t) (or sigma with compat_constant_std)

 private:
  AcerCore core_;
  int n_;
  bool constant_std_, decision_fraction_;
  SustainProcess sustain_;
  std::vector<float> last_action_;
  bool last_flagged_ = true;
  int64_t decisions_ = 0;  // decision steps pushed (for the compat K/N factor)
  WhiteWindowScratch scratch_;
};

}  // namespace finerl::acer
