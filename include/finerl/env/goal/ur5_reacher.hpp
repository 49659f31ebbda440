#pragma once
// UR5Reacher (the ASRD paper's UR5Reacher-v1: the HAC paper's UR5 reacher, as shipped in martius-lab/HiTS
// `hac_envs`; docs/envs-goal.md): the first three joints of a UR5 arm (shoulder pan about z, shoulder lift and
// elbow about y) must reach a random goal pose. MuJoCo 2.2.2 with finerl's own MJCF (src/env/goal/ur5_model.cpp):
// the reference's bodies, frames, inertias, joints (damping 10), options (Euler, timestep 0.002, impratio 5,
// tolerance 1e-10, elliptic cones; condim 4, solref 0.01 1, solimp 0.99 0.99 0.01 for every geom) and
// velocity-servo actuators (force = 10 ctrl - 10 qd, clamped to +-150; ctrlrange pan +-3.15, lift +-5, elbow
// +-3.15), with capsules fitted to the bounding boxes of the reference's collision meshes instead of the
// meshes, and a floor plane. No joint limits. One env step = 15 mj_step (dt 0.03 s); episode limit 600 steps.
// reset(seed): the goal (q1 ~ U(-pi, pi), q2 ~ U(-pi/4, 0), q3 ~ U(-pi/4, pi/4), drawn again until |q1| > pi/4,
// elbow z > 0.05 and wrist z > 0.15), then qpos = (U(-pi/8, pi/8), 3.22757851e-3, -1.27944547e-1), qvel = 0,
// then ONE mj_step with the control left over from the previous episode (the reference never zeroes it).
// Observation keys: joint_angles (q, raw), joint_velocities (qd). Goal keys q1_shoulder_pan, q2_shoulder_lift,
// q3_elbow (1-D each: bound(q_i) = sign(q_i) (|q_i| mod 2 pi)); success iff every |bound(q_i) - goal_i| <=
// 10 deg. Subgoal keys: the goal keys plus qd1_shoulder_pan, qd2_shoulder_lift, qd3_elbow = clip(qd_i, -4, 4);
// space [-2 pi, 2 pi]^3 x [-4, 4]^3; default thresholds 10 deg and 2.0 per key (the HiTS configs).
// Not copyable (it owns its mjModel/mjData).
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <memory>

#include "finerl/env/goal/goal_task.hpp"

namespace finerl {
class MujocoRenderer;  // src/env/mujoco/render.hpp
}

namespace finerl::goal {

class UR5Reacher final : public GoalTask {
 public:
  static constexpr int kFrameSkip = 15, kEpisodeSteps = 600;
  static constexpr double kShoulderHeight = 0.089159, kUpperArm = 0.425, kForearm = 0.39225;

  // max_episode_steps: -1 the task's 600, 0 none. reset_keeps_control: EnvOptions::reset_keeps_control.
  explicit UR5Reacher(int max_episode_steps = -1, bool reset_keeps_control = true);
  ~UR5Reacher() override;
  UR5Reacher(const UR5Reacher&) = delete;
  UR5Reacher& operator=(const UR5Reacher&) = delete;

  const GoalTaskSpec& spec() const override { return spec_; }
  void reset(uint64_t seed) override;
  GoalStep step(std::span<const float> action) override;
  std::span<const float> observation() const override { return obs_; }
  std::span<const float> desired_goal() const override { return desired_; }
  std::span<const float> achieved_goal() const override { return achieved_; }
  void project_subgoal(std::span<float> out) const override;
  void set_desired_goal(std::span<const float> goal) override;
  // [tag, qpos (3), qvel (3), ctrl (3), time, qacc_warmstart (3), k, goal (3)]: continues bit for bit.
  std::vector<double> get_state() const override;
  void set_state(std::span<const double> state) override;
  // The arm (OSMesa, the model's "track" camera), the desired goal's elbow and wrist as yellow boxes and those of
  // up to three subgoals as magenta ones (as the reference shows them). False when built without OSMesa.
  bool render(int width, int height, std::span<const std::vector<float>> subgoals, Frame& out) override;

  // World positions of the elbow (forearm origin) and the wrist point at joint angles q (the closed-form FK).
  static std::array<double, 6> elbow_and_wrist(double q1, double q2, double q3);
  // The reference's angle map: sign(x) (|x| mod 2 pi), in (-2 pi, 2 pi).
  static double bound(double x);
  // Heights of the elbow and the wrist at joint angles (q2, q3) (the reference's goal-rejection FK).
  static double elbow_height(double q2) { return kShoulderHeight - kUpperArm * std::sin(q2); }
  static double wrist_height(double q2, double q3) { return elbow_height(q2) - kForearm * std::sin(q2 + q3); }

  const mjModel* model() const { return m_; }
  const mjData* data() const { return d_; }
  int64_t steps() const { return k_; }

 private:
  void write_obs();
  bool achieved() const;
  GoalTaskSpec spec_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  bool reset_keeps_control_ = true;
  int64_t k_ = 0;
  std::array<double, 3> goal_{};
  std::array<float, 6> obs_{};
  std::array<float, 3> desired_{}, achieved_{};
  std::unique_ptr<MujocoRenderer> renderer_;
};

// The embedded MJCF of UR5Reacher (src/env/goal/ur5_model.cpp).
const char* ur5_reacher_mjcf();

}  // namespace finerl::goal
