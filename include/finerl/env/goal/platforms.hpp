#pragma once
// Platforms (the ASRD paper's Platforms-v1, from the dynamic-rl-benchmarks suite, `platforms_env.py`;
// docs/envs-goal.md): a ball (Box2D, 2-D side view) must reach a goal on an upper level. The way up is two
// kinematic platforms: platform 0 moves up and down over a pit all the time; platform 1 stays at the top until the
// ball rolls over a trigger on the ground, then makes one down-and-up cycle. The ball has to roll over the trigger,
// ride platform 0 up, step onto platform 1 while it is at its bottom, ride it up and roll left to the goal.
//
// One step, in this order (k = steps since reset, t = k dt, tau = steps since the trigger fired):
//   1. horizontal force 0.1 a on the ball's centre (a is not clipped, as in the reference);
//   2. each platform: SetTransform(its position law), SetLinearVelocity(its velocity law);
//        platform 0: x 0.75, y = -0.4 + 0.25 sin(3 t - 0.8 pi),      vy = 3 * 0.25 cos(3 t - 0.8 pi);
//        platform 1: x 0.25, y =  0.1 + 0.25 cos(2 tau dt),          vy = -w * 0.25 sin(2 tau dt) while the
//        trigger is active, else 0; w = 3 in the reference (its quirk: the position law's rate is 2), w = 2 with
//        fix_platform1_velocity (the "PlatformsFixed" registry entry);
//   3. Box2D 2.4.1 world step (dt 1/60, 10 velocity and 8 position iterations), ClearForces;
//   4. the ball's velocity clipped to [-0.9, 0.9] per component and its angular velocity to +-19.9 rad/s;
//   5. the trigger: if active, tau += 1 and it turns inactive at tau >= 2 pi / dt / 2 (188.5 steps); then, if
//      inactive and the ball's centre is inside the zone (-0.05, 0.05) x (-0.6, -0.5), it fires (tau = 0);
//   6. k += 1; success iff ||position - goal|| <= 0.05.
// Observation keys (sorted; positions in m, velocities in m/s, normalised as the reference does, by 1):
// ang_vel (1) = w / 20, platform0 (4) = [x, y, vx, vy], platform1 (4), position (2) = ball, velocity (2) = ball;
// 13 values. Goal key position (2): x = -0.5 + U(-0.1, 0.1), y = 0.45, drawn from reset's seed. Subgoal keys
// position (2), velocity (2) with default thresholds 0.05 and 0.2 (the HiTS configs). Episode limit 500 steps.
//
// Deviations (docs/envs-goal.md): the world is rebuilt at every reset, so an episode is fully determined by its
// seed (the reference keeps one world, whose contacts and sleep timers carry over between episodes), and the
// reset observation shows the platforms at their t = 0 pose (the reference shows where the previous episode
// left them; its first step re-imposes the pose, so the dynamics are the same).
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "finerl/env/goal/goal_task.hpp"

namespace finerl::goal {

class Platforms final : public GoalTask {
 public:
  static constexpr double kDt = 1.0 / 60.0;
  static constexpr int kEpisodeSteps = 500;
  static constexpr double kBallRadius = 0.05, kMaxForce = 0.1;
  static constexpr double kGroundLevel = -0.6, kLevel1 = -0.1, kLevelThickness = 0.1;
  static constexpr double kOmega1 = 3.0, kOmega2 = 2.0;
  static constexpr double kMaxVelocityComponent = 1.0, kClipMargin = 0.1;
  static constexpr double kGoalRadius = 0.05;

  // max_episode_steps: -1 the task's 500, 0 none. fix_platform1_velocity: platform 1's velocity uses omega2 = 2,
  // the rate of its position law (the reference uses omega1 = 3).
  explicit Platforms(int max_episode_steps = -1, bool fix_platform1_velocity = false);
  ~Platforms() override;
  Platforms(const Platforms&) = delete;
  Platforms& operator=(const Platforms&) = delete;

  const GoalTaskSpec& spec() const override { return spec_; }
  void reset(uint64_t seed) override;
  GoalStep step(std::span<const float> action) override;
  std::span<const float> observation() const override { return obs_; }
  std::span<const float> desired_goal() const override { return desired_; }
  std::span<const float> achieved_goal() const override { return achieved_; }
  void project_subgoal(std::span<float> out) const override;
  void set_desired_goal(std::span<const float> goal) override;
  // (goal x, goal y, k, trigger active, tau, ball x, y, angle, vx, vy, w, platform 0 x, y, vx, vy, platform 1
  // x, y, vx, vy, n, then the n = k actions since reset). set_state rebuilds the world and replays the actions,
  // which restores Box2D's internal state too (contacts, warm-starting impulses, sleep timers, the broad phase),
  // so a restored task continues bit for bit; it then checks the replayed bodies against the stored ones. If they
  // differ (a state written by another Box2D build) it imposes the stored bodies and trigger on the replayed
  // world: then only the bodies are exact, and restored_exactly() is false.
  std::vector<double> get_state() const override;
  void set_state(std::span<const double> state) override;
  // A 2-D side view: walls, ground, pit and upper level, the trigger (lit while active), both platforms, the
  // ball, the goal disc (radius 0.05), and each subgoal (layout position, velocity) as an orange ring with a
  // velocity arrow.
  bool render(int width, int height, std::span<const std::vector<float>> subgoals, Frame& out) override;

  // The platforms' laws (positions of their centres, m; velocities, m/s), in the reference's arithmetic.
  static double platform0_y(double t);
  static double platform0_vy(double t);
  static double platform1_y(double tau_steps);
  static double platform1_vy(double tau_steps, bool active, bool fixed_velocity);
  // Steps the trigger stays active: 2 pi / dt / omega2.
  static double trigger_duration();
  // The reference's max_ang_vel, 2 pi v_max / (2 pi r) = 20 rad/s: ang_vel = w / it; w is clipped 0.1 below it.
  static double max_angular_velocity();

  struct Body {
    double x = 0, y = 0, angle = 0, vx = 0, vy = 0, w = 0;
  };
  Body ball() const;
  Body platform(int i) const;  // i = 0 or 1
  bool trigger_active() const { return trigger_active_; }
  double trigger_time() const { return tau_; }
  int64_t steps() const { return k_; }
  bool fixed_platform1_velocity() const { return fixed_velocity_; }
  bool restored_exactly() const { return restored_exactly_; }

 private:
  struct World;
  void build_world();
  void advance(float action);
  void write_obs();
  std::array<double, 17> physical_state() const;  // k, trigger, ball, platforms (state entries 2..18)

  GoalTaskSpec spec_;
  bool fixed_velocity_ = false;
  std::unique_ptr<World> world_;
  int64_t k_ = 0;
  bool trigger_active_ = false;
  double tau_ = 0.0;
  double goal_x_ = 0.0, goal_y_ = 0.0;
  std::vector<float> actions_;  // since reset: set_state replays them
  bool restored_exactly_ = true;
  std::array<float, 13> obs_{};  // ang_vel, platform0 (4), platform1 (4), position (2), velocity (2)
  std::array<float, 2> desired_{}, achieved_{};
};

}  // namespace finerl::goal
