// Pendulum-v1 (Gymnasium classic_control/pendulum.py), with the time divisor of design.md §4.
#include "finerl/env/classic/pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/wrappers.hpp"

namespace finerl {

double angle_normalize(double x) {
  // Python's float %: fmod, then shifted into the divisor's sign.
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double m = std::fmod(x + std::numbers::pi, kTwoPi);
  if (m < 0.0) m += kTwoPi;
  return m - std::numbers::pi;
}

Pendulum::Pendulum(int time_divisor, double gravity) : g_(gravity) {
  if (time_divisor < 1)
    throw ConfigError("env.time_divisor = " + std::to_string(time_divisor) +
                      " is out of range: must be >= 1");
  dt_ = kBaseDt / time_divisor;
  reward_scale_ = 1.0 / time_divisor;
  spec_.id = "Pendulum";
  spec_.observation =
      Box({-1.0f, -1.0f, static_cast<float>(-kMaxSpeed)}, {1.0f, 1.0f, static_cast<float>(kMaxSpeed)});
  spec_.action = Box::uniform(1, static_cast<float>(-kMaxTorque), static_cast<float>(kMaxTorque));
  spec_.dt = dt_;
  spec_.max_episode_steps = kBaseMaxEpisodeSteps * time_divisor;
  spec_.time_divisor = time_divisor;
}

std::span<const float> Pendulum::reset(uint64_t seed) {
  Rng rng(seed);
  theta_ = rng.uniform(-std::numbers::pi, std::numbers::pi);
  theta_dot_ = rng.uniform(-1.0, 1.0);
  started_ = true;
  for (auto& t : info_) t.value = 0.0;
  write_obs();
  return obs_;
}

StepResult Pendulum::step(std::span<const float> action) {
  check_action(spec_, action);
  if (!started_) throw EnvError("Pendulum: step() before reset()");
  const double u = std::clamp(static_cast<double>(action[0]), -kMaxTorque, kMaxTorque);
  // Cost on the pre-step state, as Gymnasium.
  const double th = angle_normalize(theta_);
  const double c_angle = th * th, c_speed = 0.1 * theta_dot_ * theta_dot_, c_ctrl = 0.001 * (u * u);
  const double cost = c_angle + c_speed + c_ctrl;
  // Semi-implicit Euler: the new velocity moves the angle.
  double new_theta_dot =
      theta_dot_ +
      (3.0 * g_ / (2.0 * kLength) * std::sin(theta_) + 3.0 / (kMass * kLength * kLength) * u) * dt_;
  new_theta_dot = std::clamp(new_theta_dot, -kMaxSpeed, kMaxSpeed);
  theta_ = theta_ + new_theta_dot * dt_;
  theta_dot_ = new_theta_dot;
  write_obs();
  info_[0].value = -c_angle * reward_scale_;
  info_[1].value = -c_speed * reward_scale_;
  info_[2].value = -c_ctrl * reward_scale_;
  StepResult r;
  r.obs = obs_;
  r.reward = -cost * reward_scale_;  // returns stay on the d = 1 scale
  return r;
}

void Pendulum::set_state(std::span<const double> state) {
  check_state(spec_, state, 2);
  theta_ = state[0];
  theta_dot_ = state[1];
  started_ = true;
  write_obs();
}

void Pendulum::write_obs() {
  obs_[0] = static_cast<float>(std::cos(theta_));
  obs_[1] = static_cast<float>(std::sin(theta_));
  obs_[2] = static_cast<float>(theta_dot_);
}

}  // namespace finerl
