#include "finerl/env/goal/drawbridge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "canvas.hpp"
#include "finerl/core/config.hpp"  // format_double
#include "finerl/core/error.hpp"

namespace finerl::goal {
namespace {
// Normalised position, as the reference computes it: 2 p / L - 1.
double normalise(double p) {
  return 2.0 * p / Drawbridge::kRiverLength - 1.0;
}
}  // namespace

Drawbridge::Drawbridge(int max_episode_steps) {
  spec_.id = "Drawbridge";
  spec_.action = Box::uniform(1, -1.0f, 1.0f);
  spec_.dt = 0.05;  // nominal: the dynamics are per step; 20 steps per second for videos and time axes
  spec_.max_episode_steps = max_episode_steps < 0 ? kEpisodeSteps : max_episode_steps;
  spec_.observation =
      KeyedLayout::sorted({{"bridge_phase", 1}, {"sails_unfurled", 1}, {"ship_pos", 1}, {"ship_vel", 1}});
  spec_.observation_bounds = Box::uniform(4, -1.0f, 1.0f);
  spec_.goal = KeyedLayout::sorted({{"ship_pos", 1}});
  spec_.goal_bounds = Box::uniform(1, -1.0f, 1.0f);
  spec_.goal_thresholds = {kGoalRadius / kRiverLength};
  spec_.partial_observation = {"bridge_phase", "sails_unfurled", "ship_pos", "ship_vel"};
  spec_.subgoal = KeyedLayout::sorted({{"sails_unfurled", 1}, {"ship_pos", 1}, {"ship_vel", 1}});
  spec_.subgoal_bounds = Box::uniform(3, -1.0f, 1.0f);
  spec_.subgoal_thresholds = {0.1, 0.05, 0.2};  // sails_unfurled, ship_pos, ship_vel
  goal_n_ = normalise(kGoalPosition);
  write_obs();
}

double Drawbridge::bridge_angle(int64_t k) {
  return -std::min(static_cast<double>(std::max<int64_t>(k - kBridgeStart, 0)) * 0.4, 90.0);
}

void Drawbridge::write_obs() {
  obs_[0] = static_cast<float>(2.0 * static_cast<double>(obs_k_) / kEpisodeSteps - 1.0);
  obs_[1] = static_cast<float>(2.0 * s_ - 1.0);
  obs_[2] = static_cast<float>(normalise(p_));
  obs_[3] = static_cast<float>(v_ / kMaxVelocity);
  achieved_[0] = obs_[2];
  desired_[0] = static_cast<float>(goal_n_);
}

void Drawbridge::reset(uint64_t /*seed: the reference reset is deterministic*/) {
  p_ = v_ = s_ = 0.0;
  k_ = obs_k_ = 0;
  goal_n_ = normalise(kGoalPosition);
  write_obs();
}

GoalStep Drawbridge::step(std::span<const float> action) {
  if (action.size() != 1)
    throw EnvError("Drawbridge: action has " + std::to_string(action.size()) + " elements, expected 1");
  if (!std::isfinite(action[0]))
    throw EnvError("Drawbridge: action[0] = " + format_double(action[0]) + " is not finite");
  const double a = action[0];
  s_ = std::clamp(s_ + kUnfurlSpeed * a, 0.0, 1.0);
  p_ = std::clamp(p_ + v_, 0.0, kRiverLength);  // the old velocity
  v_ = std::clamp(v_ + kSailThrust * s_, -kMaxVelocity, kMaxVelocity);
  if (bridge_angle(k_) > -25.0 && p_ > kBridgePosition && v_ > 0.0) v_ = -0.1 * v_;  // crash into the bridge
  obs_k_ = k_;  // the observation is taken before the step counter moves
  write_obs();
  GoalStep r;
  r.success = std::abs(normalise(p_) - goal_n_) <= spec_.goal_thresholds[0];
  r.reward = r.success ? 0.0 : -1.0;
  r.terminated = r.success;
  ++k_;
  r.truncated = spec_.max_episode_steps > 0 && k_ >= spec_.max_episode_steps;
  return r;
}

void Drawbridge::project_subgoal(std::span<float> out) const {
  out[0] = obs_[1];
  out[1] = obs_[2];
  out[2] = obs_[3];
}

void Drawbridge::set_desired_goal(std::span<const float> goal) {
  check_in_space(spec_.goal, spec_.goal_bounds, goal, "Drawbridge desired goal");
  goal_n_ = goal[0];
  write_obs();
}

std::vector<double> Drawbridge::get_state() const {
  return {p_, v_, s_, static_cast<double>(k_), static_cast<double>(obs_k_), goal_n_};
}

void Drawbridge::set_state(std::span<const double> st) {
  if (st.size() != 6)
    throw EnvError("Drawbridge: set_state got " + std::to_string(st.size()) +
                   " values, expected 6 (state of another env?)");
  for (size_t i = 0; i < st.size(); ++i)
    if (!std::isfinite(st[i]))
      throw EnvError("Drawbridge: set_state value [" + std::to_string(i) + "] is not finite");
  p_ = st[0];
  v_ = st[1];
  s_ = st[2];
  k_ = static_cast<int64_t>(st[3]);
  obs_k_ = static_cast<int64_t>(st[4]);
  goal_n_ = st[5];
  write_obs();
}

namespace {
// A ship at position p (m) with sails s in [0, 1]; alpha < 1 draws a subgoal's ghost.
void draw_ship(Canvas& c, double p, double s, double alpha, Rgb hull, Rgb sail) {
  const double hx[] = {p - 0.45, p + 0.45, p + 0.3, p - 0.35}, hy[] = {0.12, 0.12, -0.15, -0.15};
  c.polygon(hx, hy, 4, hull, alpha);
  c.line(p, 0.12, p, 1.35, hull, alpha < 1.0 ? 1.5 : 2.5);
  const double w = 0.05 + 0.55 * std::clamp(s, 0.0, 1.0);
  const double sx[] = {p + 0.03, p + 0.03, p + 0.03 + w}, sy[] = {1.3, 0.25, 0.3};
  c.polygon(sx, sy, 3, sail, alpha);
}
}  // namespace

bool Drawbridge::render(int width, int height, std::span<const std::vector<float>> subgoals, Frame& out) {
  Canvas c(width, height, -0.6, kRiverLength + 0.6, -1.0, 2.6, {0.93, 0.96, 1.0});
  const Rgb water{0.36, 0.6, 0.86}, bank{0.45, 0.66, 0.38}, stone{0.45, 0.45, 0.5}, goal_c{0.2, 0.7, 0.3};
  c.rect(0.0, -1.0, kRiverLength, 0.0, water);
  c.rect(-0.6, -1.0, 0.0, 0.15, bank);
  c.rect(kRiverLength, -1.0, kRiverLength + 0.6, 0.15, bank);
  // Goal zone (success: |p_n - g_n| <= 0.1, i.e. p within 1 m of the desired position) and its flag.
  const double g = (goal_n_ + 1.0) * kRiverLength / 2.0, r = spec_.goal_thresholds[0] * kRiverLength / 2.0;
  c.rect(std::max(0.0, g - r), -1.0, std::min(kRiverLength, g + r), -0.02, {0.55, 0.85, 0.6});
  c.line(g, -0.02, g, 1.9, {0.2, 0.2, 0.2}, 2.0);
  const double fx[] = {g, g + 0.5, g}, fy[] = {1.9, 1.7, 1.5};
  c.polygon(fx, fy, 3, goal_c);
  // The bridge: two piers and a leaf hinged on the left pier that lifts by |angle(k)|.
  const double left = kBridgePosition - 0.75, right = kBridgePosition + 0.75;
  c.rect(left - 0.15, -1.0, left, 0.55, stone);
  c.rect(right, -1.0, right + 0.15, 0.55, stone);
  const double a = -bridge_angle(k_) * 3.141592653589793 / 180.0, len = right - left;
  c.line(left, 0.5, left + len * std::cos(a), 0.5 + len * std::sin(a), {0.55, 0.3, 0.15}, 6.0);
  for (const auto& sg : subgoals)
    if (sg.size() == 3)
      draw_ship(c, (sg[1] + 1.0) * kRiverLength / 2.0, (sg[0] + 1.0) / 2.0, 0.35, {0.9, 0.5, 0.1},
                {1.0, 0.75, 0.4});
  draw_ship(c, p_, s_, 1.0, {0.25, 0.2, 0.35}, {0.98, 0.98, 0.98});
  char line[160];
  std::snprintf(line, sizeof line,
                "step %lld   position %.2f m   velocity %+.4f m/step   sails %.2f   bridge %.0f deg",
                static_cast<long long>(k_), p_, v_, s_, -bridge_angle(k_));
  c.text_px(8, 20, line, {0.1, 0.1, 0.1}, std::max(10.0, height / 28.0));
  c.to_frame(out);
  return true;
}

}  // namespace finerl::goal
