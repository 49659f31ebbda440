#include "finerl/env/goal/ur5_reacher.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../mujoco/render.hpp"
#include "finerl/core/config.hpp"  // format_double
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/goal/pendulum_hac.hpp"  // python_mod
#include "finerl/env/mujoco/mujoco_env.hpp"  // load_mjcf_string

namespace finerl::goal {
namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kAngleThreshold = 10.0 * kPi / 180.0;  // np.deg2rad(10) = 0.17453292519943295
constexpr double kVelocityClip = 4.0, kVelocityThreshold = 2.0;
constexpr double kStateTag = 20240501.0;  // format tag of get_state()
constexpr double kInitialLift = 3.22757851e-3, kInitialElbow = -1.27944547e-1;
constexpr size_t kStateSize = 18;

bool state_is_bad(const mjModel* m, const mjData* d) {
  if (d->warning[mjWARN_BADQPOS].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
      d->warning[mjWARN_BADQACC].number > 0)
    return true;
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i]) || !std::isfinite(d->qvel[i])) return true;
  return false;
}
}  // namespace

double UR5Reacher::bound(double x) {
  const double b = python_mod(std::abs(x), 2.0 * kPi);
  return x < 0.0 ? -b : b;
}

UR5Reacher::UR5Reacher(int max_episode_steps, bool reset_keeps_control)
    : reset_keeps_control_(reset_keeps_control) {
  m_ = load_mjcf_string(ur5_reacher_mjcf(), "UR5Reacher");
  d_ = mj_makeData(m_);
  spec_.id = "UR5Reacher";
  std::vector<float> lo(3), hi(3);
  for (int i = 0; i < 3; ++i) {
    lo[static_cast<size_t>(i)] = static_cast<float>(m_->actuator_ctrlrange[2 * i]);
    hi[static_cast<size_t>(i)] = static_cast<float>(m_->actuator_ctrlrange[2 * i + 1]);
  }
  spec_.action = Box(lo, hi);
  spec_.dt = m_->opt.timestep * kFrameSkip;
  spec_.max_episode_steps = max_episode_steps < 0 ? kEpisodeSteps : max_episode_steps;
  spec_.observation = KeyedLayout::sorted({{"joint_angles", 3}, {"joint_velocities", 3}});
  spec_.observation_bounds = Box::uniform(6, -INFINITY, INFINITY);
  const auto two_pi = static_cast<float>(2.0 * kPi), vmax = static_cast<float>(kVelocityClip);
  spec_.goal = KeyedLayout::sorted({{"q1_shoulder_pan", 1}, {"q2_shoulder_lift", 1}, {"q3_elbow", 1}});
  spec_.goal_bounds = Box::uniform(3, -two_pi, two_pi);
  spec_.goal_thresholds = {kAngleThreshold, kAngleThreshold, kAngleThreshold};
  spec_.partial_observation = {"joint_angles", "joint_velocities"};
  spec_.subgoal = KeyedLayout::sorted({{"q1_shoulder_pan", 1},
                                       {"q2_shoulder_lift", 1},
                                       {"q3_elbow", 1},
                                       {"qd1_shoulder_pan", 1},
                                       {"qd2_shoulder_lift", 1},
                                       {"qd3_elbow", 1}});
  spec_.subgoal_bounds =
      Box({-two_pi, -two_pi, -two_pi, -vmax, -vmax, -vmax}, {two_pi, two_pi, two_pi, vmax, vmax, vmax});
  spec_.subgoal_thresholds = {kAngleThreshold,    kAngleThreshold,    kAngleThreshold,
                              kVelocityThreshold, kVelocityThreshold, kVelocityThreshold};
  mj_forward(m_, d_);
  write_obs();
}

UR5Reacher::~UR5Reacher() {
  renderer_.reset();  // needs the model
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

void UR5Reacher::write_obs() {
  for (int i = 0; i < 3; ++i) {
    const auto u = static_cast<size_t>(i);
    obs_[u] = static_cast<float>(d_->qpos[i]);
    obs_[u + 3] = static_cast<float>(d_->qvel[i]);
    achieved_[u] = static_cast<float>(bound(d_->qpos[i]));
    desired_[u] = static_cast<float>(goal_[u]);
  }
}

bool UR5Reacher::achieved() const {
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(bound(d_->qpos[i]) - goal_[static_cast<size_t>(i)]) <=
          spec_.goal_thresholds[static_cast<size_t>(i)]))
      return false;
  return true;
}

void UR5Reacher::reset(uint64_t seed) {
  Rng rng(seed);
  // The goal first (get_next_goal), by rejection: a pan away from the start, the wrist well above the floor.
  for (;;) {
    goal_[0] = rng.uniform(-kPi, kPi);
    goal_[1] = rng.uniform(-kPi / 4.0, 0.0);
    goal_[2] = rng.uniform(-kPi / 4.0, kPi / 4.0);
    if (std::abs(goal_[0]) > kPi / 4.0 && elbow_height(goal_[1]) > 0.05 &&
        wrist_height(goal_[1], goal_[2]) > 0.15)
      break;
  }
  // Then the initial state (reset_sim), and one mj_step with the control the previous episode left (the
  // reference) or none.
  std::array<double, 3> ctrl = {d_->ctrl[0], d_->ctrl[1], d_->ctrl[2]};
  if (!reset_keeps_control_) ctrl = {0.0, 0.0, 0.0};
  mj_resetData(m_, d_);
  for (int i = 0; i < 3; ++i) d_->ctrl[i] = ctrl[static_cast<size_t>(i)];
  d_->qpos[0] = rng.uniform(-kPi / 8.0, kPi / 8.0);
  d_->qpos[1] = kInitialLift;
  d_->qpos[2] = kInitialElbow;
  mj_step(m_, d_);
  k_ = 0;
  write_obs();
}

GoalStep UR5Reacher::step(std::span<const float> action) {
  if (action.size() != 3)
    throw EnvError("UR5Reacher: action has " + std::to_string(action.size()) + " elements, expected 3");
  for (size_t i = 0; i < 3; ++i)
    if (!std::isfinite(action[i]))
      throw EnvError("UR5Reacher: action[" + std::to_string(i) + "] = " + format_double(action[i]) +
                     " is not finite");
  for (int i = 0; i < 3; ++i)  // MuJoCo clamps to the ctrlrange too; clamping here keeps ctrl in the state
    d_->ctrl[i] = std::clamp(static_cast<double>(action[static_cast<size_t>(i)]),
                             m_->actuator_ctrlrange[2 * i], m_->actuator_ctrlrange[2 * i + 1]);
  for (int w = mjWARN_BADQPOS; w <= mjWARN_BADQACC; ++w) d_->warning[w].number = 0;
  for (int n = 0; n < kFrameSkip; ++n) mj_step(m_, d_);
  GoalStep r;
  if (state_is_bad(m_, d_)) {
    // MuJoCo has reset the data (or the state is not finite): end the episode, never hand out NaN.
    mj_resetData(m_, d_);
    mj_forward(m_, d_);
    write_obs();
    r.reward = -1.0;
    r.terminated = true;
    ++k_;
    return r;
  }
  write_obs();
  r.success = achieved();
  r.reward = r.success ? 0.0 : -1.0;
  r.terminated = r.success;
  ++k_;
  r.truncated = spec_.max_episode_steps > 0 && k_ >= spec_.max_episode_steps;
  return r;
}

void UR5Reacher::project_subgoal(std::span<float> out) const {
  for (int i = 0; i < 3; ++i) {
    out[static_cast<size_t>(i)] = achieved_[static_cast<size_t>(i)];
    out[static_cast<size_t>(i) + 3] =
        static_cast<float>(std::clamp(d_->qvel[i], -kVelocityClip, kVelocityClip));
  }
}

void UR5Reacher::set_desired_goal(std::span<const float> goal) {
  check_in_space(spec_.goal, spec_.goal_bounds, goal, "UR5Reacher desired goal");
  for (size_t i = 0; i < 3; ++i) goal_[i] = goal[i];
  write_obs();
}

std::vector<double> UR5Reacher::get_state() const {
  std::vector<double> s;
  s.reserve(kStateSize);
  s.push_back(kStateTag);
  s.insert(s.end(), d_->qpos, d_->qpos + 3);
  s.insert(s.end(), d_->qvel, d_->qvel + 3);
  s.insert(s.end(), d_->ctrl, d_->ctrl + 3);
  s.push_back(d_->time);
  s.insert(s.end(), d_->qacc_warmstart, d_->qacc_warmstart + 3);
  s.push_back(static_cast<double>(k_));
  s.insert(s.end(), goal_.begin(), goal_.end());
  return s;
}

void UR5Reacher::set_state(std::span<const double> s) {
  if (s.size() != kStateSize || s[0] != kStateTag)
    throw EnvError("UR5Reacher: set_state got " + std::to_string(s.size()) +
                   " values that are not a UR5Reacher state (expected " + std::to_string(kStateSize) +
                   " starting with the tag " + format_double(kStateTag) + ")");
  for (size_t i = 0; i < s.size(); ++i)
    if (!std::isfinite(s[i]))
      throw EnvError("UR5Reacher: set_state value [" + std::to_string(i) + "] is not finite");
  mj_resetData(m_, d_);
  std::copy(s.begin() + 1, s.begin() + 4, d_->qpos);
  std::copy(s.begin() + 4, s.begin() + 7, d_->qvel);
  std::copy(s.begin() + 7, s.begin() + 10, d_->ctrl);
  d_->time = s[10];
  mj_forward(m_, d_);
  std::copy(s.begin() + 11, s.begin() + 14, d_->qacc_warmstart);  // after mj_forward: the solver's warm start
  k_ = static_cast<int64_t>(s[14]);
  std::copy(s.begin() + 15, s.begin() + 18, goal_.begin());
  write_obs();
}

std::array<double, 6> UR5Reacher::elbow_and_wrist(double q1, double q2, double q3) {
  // In the pan frame: elbow (0.425 c2, 0.13585 - 0.1197, 0.089159 - 0.425 s2), wrist = elbow + 0.39225 (c23, 0, -s23).
  const double y = 0.13585 - 0.1197;
  const double ex = kUpperArm * std::cos(q2), ez = elbow_height(q2);
  const double wx = ex + kForearm * std::cos(q2 + q3), wz = wrist_height(q2, q3);
  const double c = std::cos(q1), s = std::sin(q1);
  return {c * ex - s * y, s * ex + c * y, ez, c * wx - s * y, s * wx + c * y, wz};
}

bool UR5Reacher::render(int width, int height, std::span<const std::vector<float>> subgoals, Frame& out) {
  if (!renderer_) renderer_ = std::make_unique<MujocoRenderer>();
  // Mocap bodies, in MJCF order after the arm: goal elbow, goal wrist, then (elbow, wrist) of subgoals 0-2.
  auto place = [&](int marker, const std::array<double, 6>& p) {
    for (int k = 0; k < 3; ++k) {
      d_->mocap_pos[3 * (2 * marker) + k] = p[static_cast<size_t>(k)];
      d_->mocap_pos[3 * (2 * marker + 1) + k] = p[static_cast<size_t>(k) + 3];
    }
  };
  place(0, elbow_and_wrist(goal_[0], goal_[1], goal_[2]));
  const int first_site = m_->nsite - 6;  // the subgoal markers' sites are the last six
  for (int i = 0; i < 3; ++i) {
    const bool shown =
        static_cast<size_t>(i) < subgoals.size() && subgoals[static_cast<size_t>(i)].size() >= 3;
    if (shown) {
      const auto& g = subgoals[static_cast<size_t>(i)];
      place(1 + i, elbow_and_wrist(g[0], g[1], g[2]));
    }
    for (int j = 0; j < 2; ++j) m_->site_rgba[4 * (first_site + 2 * i + j) + 3] = shown ? 0.6f : 0.0f;
  }
  mj_kinematics(m_, d_);  // marker poses (the arm's are unchanged: same qpos)
  return renderer_->render(m_, d_, width, height, out);
}

}  // namespace finerl::goal
