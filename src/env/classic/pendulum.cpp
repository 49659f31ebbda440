// Pendulum-v1 (Gymnasium classic_control/pendulum.py), with the time divisor d (docs/envs-classic.md,
// "Pendulum").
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

bool Pendulum::render(int width, int height, Frame& out) {
  if (width <= 0 || height <= 0 || width > 8192 || height > 8192)
    throw UsageError("Pendulum: render size " + std::to_string(width) + "x" + std::to_string(height) +
                     " must be within 1..8192 on each side");
  out.width = width;
  out.height = height;
  out.rgb.assign(static_cast<size_t>(width) * height * 3, 255);
  // Pixel coordinates, y down; the rod points up at theta = 0 (Gymnasium draws it at theta + pi/2).
  const double scale = std::min(width, height) / 2.2;  // pixels per metre; the rod spans 1 m
  const double cx = width / 2.0, cy = height / 2.0;
  const double tx = cx + scale * kLength * std::cos(theta_ + std::numbers::pi / 2);
  const double ty = cy - scale * kLength * std::sin(theta_ + std::numbers::pi / 2);
  const double half_width = 0.1 * scale, pivot_radius = 0.05 * scale;
  const double dx = tx - cx, dy = ty - cy, len2 = dx * dx + dy * dy;
  const auto blend = [&](size_t i, double coverage, const uint8_t rgb[3]) {
    for (int c = 0; c < 3; ++c)
      out.rgb[i + c] =
          static_cast<uint8_t>(std::lround(out.rgb[i + c] + coverage * (rgb[c] - out.rgb[i + c])));
  };
  constexpr uint8_t kRod[3] = {204, 77, 77}, kPivot[3] = {0, 0, 0};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      // Distance to the rod segment; one pixel of linear falloff for anti-aliasing.
      const double t = std::clamp(((px - cx) * dx + (py - cy) * dy) / len2, 0.0, 1.0);
      const double d_rod = std::hypot(px - cx - t * dx, py - cy - t * dy);
      const double d_pivot = std::hypot(px - cx, py - cy);
      const size_t i = (static_cast<size_t>(y) * width + x) * 3;
      const double c_rod = std::clamp(half_width + 0.5 - d_rod, 0.0, 1.0);
      if (c_rod > 0) blend(i, c_rod, kRod);
      const double c_pivot = std::clamp(pivot_radius + 0.5 - d_pivot, 0.0, 1.0);
      if (c_pivot > 0) blend(i, c_pivot, kPivot);
    }
  }
  return true;
}

void Pendulum::write_obs() {
  obs_[0] = static_cast<float>(std::cos(theta_));
  obs_[1] = static_cast<float>(std::sin(theta_));
  obs_[2] = static_cast<float>(theta_dot_);
}

}  // namespace finerl
