#pragma once
// Pendulum-v1, exactly as Gymnasium's classic_control/pendulum.py (docs/envs-classic.md), computed in double:
//   u = clip(u, -2, 2); cost = angle_normalize(th)^2 + 0.1 thdot^2 + 0.001 u^2 (pre-step state);
//   thdot' = clip(thdot + (3g/(2l) sin th + 3/(m l^2) u) dt, -8, 8); th' = th + thdot' dt (semi-implicit
//   Euler); obs = [cos th', sin th', thdot'] (float32); reward = -cost; reset th ~ U(-pi, pi), thdot ~ U(-1,
//   1).
// Time divisor d (docs/envs-classic.md, "Pendulum"): dt = 0.05 / d, episode limit 200 d, reward -cost / d.
// This is the bare env: native action box [-2, 2], no time limit (make_env adds TimeLimit and RescaleAction).
#include <array>

#include "finerl/env/env.hpp"

namespace finerl {

// ((x + pi) mod 2 pi) - pi with Python's floored modulo: the result is in [-pi, pi).
double angle_normalize(double x);

class Pendulum final : public Env {
 public:
  static constexpr double kMaxSpeed = 8.0;
  static constexpr double kMaxTorque = 2.0;
  static constexpr double kBaseDt = 0.05;
  static constexpr double kMass = 1.0;
  static constexpr double kLength = 1.0;
  static constexpr int kBaseMaxEpisodeSteps = 200;

  explicit Pendulum(int time_divisor = 1, double gravity = 10.0);
  const EnvSpec& spec() const override { return spec_; }
  std::span<const float> reset(uint64_t seed) override;
  StepResult step(std::span<const float> action) override;
  // reward_angle, reward_speed, reward_ctrl of the last step (each -term / d; they sum to the reward).
  std::span<const InfoTerm> info() const override { return info_; }
  // (theta, theta_dot)
  std::vector<double> get_state() const override { return {theta_, theta_dot_}; }
  void set_state(std::span<const double> state) override;
  // Software-rasterised frame as Gymnasium draws it: white background, red rod from the pivot (up at theta =
  // 0, counter-clockwise for positive theta), black pivot. Needs no GL.
  bool render(int width, int height, Frame& out) override;

 private:
  void write_obs();

  EnvSpec spec_;
  double g_, dt_, reward_scale_;
  double theta_ = 0.0, theta_dot_ = 0.0;
  bool started_ = false;
  std::array<float, 3> obs_{};
  std::array<InfoTerm, 3> info_{{{"reward_angle", 0.0}, {"reward_speed", 0.0}, {"reward_ctrl", 0.0}}};
};

}  // namespace finerl
