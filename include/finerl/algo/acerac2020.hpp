#pragma once
// ACERAC, ICONIP 2020 version ("A Framework for Reinforcement Learning with Autocorrelated Actions"): AR(1)
// noise, value critic V(s), and for every n = 1..tau the n-step TD weighted by the softly truncated n-step
// sequence density ratio (eq. 13-15), averaged over n.
#include "finerl/algo/acer.hpp"
#include "finerl/explore/ar1.hpp"

namespace finerl::acer {

struct Acerac2020Config {
  CommonConfig common;
  int64_t n = 4;       // tau: tau * d at time divisor d (base value 4)
  double alpha = 0.5;  // AR(1) coefficient per step: alpha^(1/d) of the base value
  // Authors' code (mszulc913/acerac; docs/algorithms.md, "Compatibility options"), default off: divide by the
  // window length L instead of tau, and average the bound penalty over the window's states.
  bool compat_length_scaling = false;
  static Acerac2020Config from(const Config& c, const EnvSpec& spec);
};

struct Acerac2020Params {
  double alpha, gamma, b, beta;
  bool compat_length_scaling = false;
};

Losses acerac2020_losses(const WindowTensors& w, nn::MlpImpl& actor, nn::MlpImpl& critic,
                         const torch::Tensor& std, const Acerac2020Params& p);

class Acerac2020Agent final : public Agent {
 public:
  Acerac2020Agent(const AgentContext& ctx, const Acerac2020Config& cfg);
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
  Acerac2020Params params_;
  Ar1Process noise_;
  std::vector<float> xi_;
};

}  // namespace finerl::acer
