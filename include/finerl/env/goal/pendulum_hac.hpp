#pragma once
// PendulumHAC (the ASRD paper's PendulumHAC-v1: the HAC paper's inverted pendulum, as shipped in martius-lab/HiTS
// `hac_envs`; docs/envs-goal.md). A pole on a hinge about y, q = 0 upright, must be swung up (the motor's 2 N m
// is less than the 4.905 N m of gravity) and held near a random goal state. The reference is a MuJoCo model
// (timestep 0.002, Euler, contacts off, hinge damping 0.1, a sphere r = 0.05 of mass 1 at 0.5 m, so I = 0.251);
// for one hinge MuJoCo's Euler step (damping implicit) is exactly, in double precision:
//   qacc = (clamp(u, -2, 2) + 4.905 sin q - 0.1 qd) / (0.251 + 0.002 * 0.1);  qd += 0.002 qacc;  q += 0.002 qd
// repeated 10 times per env step (dt 0.02 s). reset(seed): desired goal angle ~ U(-16, 16) deg, velocity ~
// U(-0.6, 0.6); then q ~ U(pi/4, 7pi/4), qd ~ U(-0.05, 0.05); then ONE substep with the control left over from
// the previous episode (the reference never zeroes it; 0 in a new task).
// Observation keys (sorted): angle_cos = cos q, angle_sin = sin q, velocity = qd (raw, unclipped; q is never
// wrapped). Goal and subgoal keys: angle = bound(q) in (-pi, pi] (bound: Python's floored modulo, then
// (pi, 2pi) -> (-pi, 0)), velocity = clip(qd, -15, 15); space [-pi, pi] x [-15, 15]. Success iff
// |angle - goal angle| <= 9.5 deg and |velocity - goal velocity| <= 0.6. Default subgoal thresholds
// (9.5 deg, 0.6) (the HiTS configs). Episode limit 1000 steps.
#include <array>

#include "finerl/env/goal/goal_task.hpp"

namespace finerl::goal {

class PendulumHAC final : public GoalTask {
 public:
  static constexpr double kTimestep = 0.002, kDamping = 0.1, kMaxTorque = 2.0;
  static constexpr double kInertia = 0.251;  // about the hinge: 0.4 m r^2 + m l^2 = 0.001 + 0.25
  static constexpr double kGravityTorque = 1.0 * 9.81 * 0.5;  // m g l = 4.905
  static constexpr double kMaxVelocity = 15.0;                // clip of the goal velocity
  static constexpr int kSubsteps = 10, kEpisodeSteps = 1000;

  // max_episode_steps: -1 the task's 1000, 0 none. reset_keeps_control: EnvOptions::reset_keeps_control.
  explicit PendulumHAC(int max_episode_steps = -1, bool reset_keeps_control = true);
  const GoalTaskSpec& spec() const override { return spec_; }
  void reset(uint64_t seed) override;
  GoalStep step(std::span<const float> action) override;
  std::span<const float> observation() const override { return obs_; }
  std::span<const float> desired_goal() const override { return desired_; }
  std::span<const float> achieved_goal() const override { return achieved_; }
  void project_subgoal(std::span<float> out) const override;
  void set_desired_goal(std::span<const float> goal) override;
  // (q, qd, ctrl, k, goal angle, goal velocity)
  std::vector<double> get_state() const override;
  void set_state(std::span<const double> state) override;
  // A 2-D side view: the pole at its angle, the desired goal as a green pole (with an arrow for its velocity), and
  // each subgoal (layout angle, velocity) as a translucent orange pole.
  bool render(int width, int height, std::span<const std::vector<float>> subgoals, Frame& out) override;

  // One MuJoCo Euler substep of 2 ms under control u (clamped to [-2, 2]).
  static void substep(double& q, double& qd, double u);
  // The reference's angle map: b = x mod 2 pi (Python's floored modulo); if b > pi: -(pi - (b mod pi)).
  static double bound(double x);
  double angle() const { return q_; }
  double velocity() const { return qd_; }
  double control() const { return ctrl_; }
  int64_t steps() const { return k_; }

 private:
  void write_obs();
  bool achieved() const;
  GoalTaskSpec spec_;
  bool reset_keeps_control_ = true;
  double q_ = 0.0, qd_ = 0.0, ctrl_ = 0.0;  // ctrl_: the clamped control last applied (kept across resets)
  int64_t k_ = 0;
  double goal_angle_ = 0.0, goal_velocity_ = 0.0;
  std::array<float, 3> obs_{};  // angle_cos, angle_sin, velocity
  std::array<float, 2> desired_{}, achieved_{};
};

// Python's float modulo (the sign of the result follows the divisor), as `x % y` in the reference code.
double python_mod(double x, double y);

}  // namespace finerl::goal
