// The 2-D pictures of PendulumHAC and Platforms (Cairo, through canvas.hpp). Drawbridge draws itself in
// drawbridge.cpp; UR5Reacher uses the MuJoCo renderer.
#include <cmath>
#include <cstdio>

#include "canvas.hpp"
#include "finerl/env/goal/pendulum_hac.hpp"
#include "finerl/env/goal/platforms.hpp"

namespace finerl::goal {
namespace {
constexpr Rgb kInk{0.15, 0.15, 0.18}, kGoal{0.2, 0.7, 0.3}, kSubgoal{0.95, 0.55, 0.1};

// An arrow from (x, y) along (dx, dy) (world units).
void arrow(Canvas& c, double x, double y, double dx, double dy, Rgb colour, double width_px) {
  c.line(x, y, x + dx, y + dy, colour, width_px);
  const double len = std::hypot(dx, dy);
  if (len < 1e-9) return;
  const double ux = dx / len, uy = dy / len, h = std::min(0.3 * len, 0.06);
  c.line(x + dx, y + dy, x + dx - h * (ux - 0.5 * uy), y + dy - h * (uy + 0.5 * ux), colour, width_px);
  c.line(x + dx, y + dy, x + dx - h * (ux + 0.5 * uy), y + dy - h * (uy - 0.5 * ux), colour, width_px);
}

template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}
}  // namespace

bool PendulumHAC::render(int width, int height, std::span<const std::vector<float>> subgoals, Frame& out) {
  Canvas c(width, height, -0.75, 0.75, -0.75, 0.75, {0.97, 0.97, 0.97});
  constexpr double kLength = 0.5;
  // q = 0 points up; a positive q turns the pole towards +x (MuJoCo's hinge about +y).
  auto tip = [&](double q, double& x, double& y) {
    x = kLength * std::sin(q);
    y = kLength * std::cos(q);
  };
  double x = 0, y = 0;
  for (const auto& sg : subgoals) {
    if (sg.size() != 2) continue;
    tip(sg[0], x, y);
    c.line(0, 0, x, y, kSubgoal, 5.0);
    c.circle(x, y, 0.05, kSubgoal, 0.45);
  }
  tip(goal_angle_, x, y);
  c.line(0, 0, x, y, kGoal, 4.0);
  c.circle_outline(x, y, 0.06, kGoal, 2.0, true);
  // The goal velocity as an arrow tangent to the circle (0.02 m per rad/s).
  arrow(c, x, y, 0.02 * goal_velocity_ * std::cos(goal_angle_),
        -0.02 * goal_velocity_ * std::sin(goal_angle_), kGoal, 2.0);
  tip(q_, x, y);
  c.line(0, 0, x, y, {0.8, 0.3, 0.3}, 7.0);
  c.circle(x, y, 0.05, {0.6, 0.15, 0.15});
  c.circle(0, 0, 0.02, kInk);
  c.text_px(8, 20,
            format("step %lld   angle %+.2f rad   velocity %+.2f rad/s", static_cast<long long>(k_),
                   bound(q_), qd_),
            kInk, std::max(10.0, height / 26.0));
  c.to_frame(out);
  return true;
}

bool Platforms::render(int width, int height, std::span<const std::vector<float>> subgoals, Frame& out) {
  Canvas c(width, height, -1.05, 1.05, -1.05, 0.7, {0.94, 0.95, 0.98});
  const Rgb wall{0.55, 0.55, 0.6}, ground{0.62, 0.58, 0.5}, platform_colour{0.35, 0.45, 0.7};
  // The static boxes of the reference level (centre, width x height).
  auto box = [&](double cx, double cy, double w, double h, Rgb colour) {
    c.rect(cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2, colour);
  };
  box(0.0, -1.5, 2.0, 1.0, ground);     // pit floor
  box(-0.25, -0.95, 1.5, 0.7, ground);  // ground: top at y = -0.6 for x in [-1, 0.5]
  box(-1.5, 0.0, 1.0, 10.0, wall);      // walls
  box(1.5, 0.0, 1.0, 10.0, wall);
  box(-0.5, 0.35, 1.0, 0.1, ground);  // upper level: top at y = 0.4 for x in [-1, 0]
  // The trigger zone, lit while active.
  const Rgb trig = trigger_active_ ? Rgb{1.0, 0.8, 0.2} : Rgb{0.8, 0.8, 0.8};
  box(0.0, -0.55, 0.1, 0.1, trig);
  for (int i = 0; i < 2; ++i) {
    const Body p = platform(i);
    box(p.x, p.y, 0.5, 0.1, platform_colour);
  }
  // Goal disc (success radius 0.05 around the goal position).
  c.circle(goal_x_, goal_y_, kGoalRadius, kGoal, 0.35);
  c.circle_outline(goal_x_, goal_y_, kGoalRadius, kGoal, 2.0);
  for (const auto& sg : subgoals) {
    if (sg.size() != 4) continue;  // position (2), velocity (2)
    c.circle_outline(sg[0], sg[1], kBallRadius, kSubgoal, 2.0, true);
    arrow(c, sg[0], sg[1], 0.1 * sg[2], 0.1 * sg[3], kSubgoal, 2.0);
  }
  const Body b = ball();
  c.circle(b.x, b.y, kBallRadius, {0.75, 0.2, 0.2});
  c.line(b.x, b.y, b.x + kBallRadius * std::cos(b.angle), b.y + kBallRadius * std::sin(b.angle), {1, 1, 1},
         1.5);
  const std::string status =
      trigger_active_ ? format("step %lld   trigger active for %.0f steps", static_cast<long long>(k_), tau_)
                      : format("step %lld   trigger off", static_cast<long long>(k_));
  c.text_px(8, 20, status, kInk, std::max(10.0, height / 26.0));
  c.to_frame(out);
  return true;
}

}  // namespace finerl::goal
