#pragma once
// Drawbridge (the ASRD paper's Drawbridge-v1, from the dynamic-rl-benchmarks suite; docs/envs-goal.md): a ship
// on a 10 m river must sail to 9 m, but a drawbridge at 4.3 m opens only after step 562. Plain arithmetic in
// double precision, no randomness (reset ignores its seed). One step, in this order (k = steps so far):
//   s = clip(s + 0.03 a, 0, 1);  p = clip(p + v, 0, 10)  (the OLD velocity);  v = clip(v + 1e-4 s, -0.03, 0.03);
//   if bridge_angle(k) > -25 deg and p > 4.3 and v > 0: v = -0.1 v  (crash; bridge_angle(k) =
//   -min(max(k - 500, 0) 0.4, 90));  observation (k not yet incremented);  success iff |p_n - g_n| <= 0.1;  k += 1.
// Observation keys (each 1-D in [-1, 1]): bridge_phase = 2k/1000 - 1 (lags one step: it shows k before the
// increment), sails_unfurled = 2s - 1, ship_pos = 2p/10 - 1, ship_vel = v/0.03. Goal key ship_pos (desired 0.8,
// i.e. 9 m). Subgoal keys sails_unfurled, ship_pos, ship_vel with default thresholds 0.1, 0.05, 0.2 (the HiTS
// configs). Episode limit 1000 steps; dt = 0.05 s is nominal (the dynamics count steps; it sets the time axis of
// reports and videos only).
#include <array>

#include "finerl/env/goal/goal_task.hpp"

namespace finerl::goal {

class Drawbridge final : public GoalTask {
 public:
  static constexpr double kRiverLength = 10.0, kGoalPosition = 9.0, kGoalRadius = 1.0;
  static constexpr double kUnfurlSpeed = 0.03, kSailThrust = 1e-4, kMaxVelocity = 0.03;
  static constexpr double kBridgePosition = 4.3;
  static constexpr int kBridgeStart = 500, kEpisodeSteps = 1000;

  // max_episode_steps: -1 the task's 1000, 0 none.
  explicit Drawbridge(int max_episode_steps = -1);
  const GoalTaskSpec& spec() const override { return spec_; }
  void reset(uint64_t seed) override;
  GoalStep step(std::span<const float> action) override;
  std::span<const float> observation() const override { return obs_; }
  std::span<const float> desired_goal() const override { return desired_; }
  std::span<const float> achieved_goal() const override { return achieved_; }
  void project_subgoal(std::span<float> out) const override;
  void set_desired_goal(std::span<const float> goal) override;
  // (p, v, s, k, desired ship_pos)
  std::vector<double> get_state() const override;
  void set_state(std::span<const double> state) override;
  // The river, the bridge at its current angle, the ship with its sails, the goal zone and flag, and each
  // subgoal as a translucent ship (subgoal layout: sails_unfurled, ship_pos, ship_vel).
  bool render(int width, int height, std::span<const std::vector<float>> subgoals, Frame& out) override;

  // Bridge angle in degrees at step counter k (0: closed, -90: open).
  static double bridge_angle(int64_t k);
  double position() const { return p_; }
  double velocity() const { return v_; }
  double sails() const { return s_; }
  int64_t steps() const { return k_; }

 private:
  void write_obs();
  GoalTaskSpec spec_;
  double p_ = 0.0, v_ = 0.0, s_ = 0.0;
  int64_t k_ = 0;               // steps since reset
  int64_t obs_k_ = 0;           // the k the observation shows (one behind k_ after a step)
  double goal_n_ = 0.0;         // desired normalised ship position
  std::array<float, 4> obs_{};  // bridge_phase, sails_unfurled, ship_pos, ship_vel
  std::array<float, 1> desired_{}, achieved_{};
};

}  // namespace finerl::goal
