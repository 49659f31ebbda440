#include "finerl/env/goal/pendulum_hac.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "finerl/core/config.hpp"  // format_double
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"

namespace finerl::goal {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kAngleThreshold = 9.5 * kPi / 180.0;  // np.deg2rad(9.5) = 0.16580627893946132
constexpr double kVelocityThreshold = 0.6;
}  // namespace

double python_mod(double x, double y) {
  double m = std::fmod(x, y);
  if (m != 0.0) {
    if ((y < 0.0) != (m < 0.0)) m += y;
  } else {
    m = std::copysign(0.0, y);
  }
  return m;
}

double PendulumHAC::bound(double x) {
  double b = python_mod(x, 2.0 * kPi);
  if (std::abs(b) > kPi) b = -(kPi - python_mod(b, kPi));
  return b;
}

PendulumHAC::PendulumHAC(int max_episode_steps, bool reset_keeps_control)
    : reset_keeps_control_(reset_keeps_control) {
  spec_.id = "PendulumHAC";
  spec_.action = Box::uniform(1, static_cast<float>(-kMaxTorque), static_cast<float>(kMaxTorque));
  spec_.dt = kTimestep * kSubsteps;
  spec_.max_episode_steps = max_episode_steps < 0 ? kEpisodeSteps : max_episode_steps;
  spec_.observation = KeyedLayout::sorted({{"angle_cos", 1}, {"angle_sin", 1}, {"velocity", 1}});
  spec_.observation_bounds = Box({-1.0f, -1.0f, -INFINITY}, {1.0f, 1.0f, INFINITY});
  const auto pi = static_cast<float>(kPi), vmax = static_cast<float>(kMaxVelocity);
  spec_.goal = KeyedLayout::sorted({{"angle", 1}, {"velocity", 1}});
  spec_.goal_bounds = Box({-pi, -vmax}, {pi, vmax});
  spec_.goal_thresholds = {kAngleThreshold, kVelocityThreshold};
  spec_.partial_observation = {"angle_cos", "angle_sin", "velocity"};
  spec_.subgoal = spec_.goal;
  spec_.subgoal_bounds = spec_.goal_bounds;
  spec_.subgoal_thresholds = {kAngleThreshold, kVelocityThreshold};  // the SRD eps0 of the HiTS configs
  write_obs();
}

void PendulumHAC::substep(double& q, double& qd, double u) {
  const double qacc =
      (std::clamp(u, -kMaxTorque, kMaxTorque) + kGravityTorque * std::sin(q) - kDamping * qd) /
      (kInertia + kTimestep * kDamping);
  qd += kTimestep * qacc;
  q += kTimestep * qd;
}

void PendulumHAC::write_obs() {
  obs_[0] = static_cast<float>(std::cos(q_));
  obs_[1] = static_cast<float>(std::sin(q_));
  obs_[2] = static_cast<float>(qd_);
  achieved_[0] = static_cast<float>(bound(q_));
  achieved_[1] = static_cast<float>(std::clamp(qd_, -kMaxVelocity, kMaxVelocity));
  desired_[0] = static_cast<float>(goal_angle_);
  desired_[1] = static_cast<float>(goal_velocity_);
}

bool PendulumHAC::achieved() const {
  return std::abs(bound(q_) - goal_angle_) <= spec_.goal_thresholds[0] &&
         std::abs(std::clamp(qd_, -kMaxVelocity, kMaxVelocity) - goal_velocity_) <= spec_.goal_thresholds[1];
}

void PendulumHAC::reset(uint64_t seed) {
  Rng rng(seed);
  // The reference draws the goal first (get_next_goal), then the initial state (reset_sim).
  goal_angle_ = rng.uniform(-16.0 * kPi / 180.0, 16.0 * kPi / 180.0);
  goal_velocity_ = rng.uniform(-0.6, 0.6);
  q_ = rng.uniform(kPi / 4.0, 7.0 * kPi / 4.0);
  qd_ = rng.uniform(-0.05, 0.05);
  if (!reset_keeps_control_) ctrl_ = 0.0;
  substep(q_, qd_, ctrl_);  // sim.step() with the previous episode's control (the reference) or none
  k_ = 0;
  write_obs();
}

GoalStep PendulumHAC::step(std::span<const float> action) {
  if (action.size() != 1)
    throw EnvError("PendulumHAC: action has " + std::to_string(action.size()) + " elements, expected 1");
  if (!std::isfinite(action[0]))
    throw EnvError("PendulumHAC: action[0] = " + format_double(action[0]) + " is not finite");
  ctrl_ = std::clamp(static_cast<double>(action[0]), -kMaxTorque, kMaxTorque);  // MuJoCo's ctrlrange clamp
  for (int i = 0; i < kSubsteps; ++i) substep(q_, qd_, ctrl_);
  write_obs();
  GoalStep r;
  r.success = achieved();
  r.reward = r.success ? 0.0 : -1.0;
  r.terminated = r.success;
  ++k_;
  r.truncated = spec_.max_episode_steps > 0 && k_ >= spec_.max_episode_steps;
  return r;
}

void PendulumHAC::project_subgoal(std::span<float> out) const {
  out[0] = achieved_[0];
  out[1] = achieved_[1];
}

void PendulumHAC::set_desired_goal(std::span<const float> goal) {
  check_in_space(spec_.goal, spec_.goal_bounds, goal, "PendulumHAC desired goal");
  goal_angle_ = goal[0];
  goal_velocity_ = goal[1];
  write_obs();
}

std::vector<double> PendulumHAC::get_state() const {
  return {q_, qd_, ctrl_, static_cast<double>(k_), goal_angle_, goal_velocity_};
}

void PendulumHAC::set_state(std::span<const double> st) {
  if (st.size() != 6)
    throw EnvError("PendulumHAC: set_state got " + std::to_string(st.size()) +
                   " values, expected 6 (state of another env?)");
  for (size_t i = 0; i < st.size(); ++i)
    if (!std::isfinite(st[i]))
      throw EnvError("PendulumHAC: set_state value [" + std::to_string(i) + "] is not finite");
  q_ = st[0];
  qd_ = st[1];
  ctrl_ = st[2];
  k_ = static_cast<int64_t>(st[3]);
  goal_angle_ = st[4];
  goal_velocity_ = st[5];
  write_obs();
}

}  // namespace finerl::goal
