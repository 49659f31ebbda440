#include "finerl/env/goal/platforms.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "finerl/core/config.hpp"  // format_double
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"

namespace finerl::goal {
namespace {
// The reference's derived constants, in its arithmetic.
constexpr double kPi = std::numbers::pi;
constexpr double kLevelWidth = 2.0;  // positions are normalised by level_width / 2 = 1
constexpr double kDiff1 = Platforms::kLevel1 - Platforms::kGroundLevel;
constexpr double kLevel2 = Platforms::kLevel1 + kDiff1;
constexpr double kPhi1 = -0.8 * kPi, kPhi2 = 0.0;
constexpr double kPlatformWidth = 0.5;
constexpr double kPlatform0X = 0.75, kPlatform1X = 0.25;
constexpr double kTriggerX = -0.0, kTriggerY = Platforms::kGroundLevel + 0.05, kTriggerSize = 0.1;
constexpr int kVelocityIterations = 10, kPositionIterations = 8;
constexpr size_t kFixedStateSize = 20;  // state entries before the actions

b2Vec2 vec(double x, double y) {
  return b2Vec2(static_cast<float>(x), static_cast<float>(y));
}

b2Body* static_box(b2World& w, double cx, double cy, double width, double height) {
  b2BodyDef def;
  def.position = vec(cx, cy);
  b2Body* b = w.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * width), static_cast<float>(0.5 * height));
  b2FixtureDef f;  // friction 0.2, restitution 0, density 0 (Box2D's defaults, as in the reference)
  f.shape = &box;
  b->CreateFixture(&f);
  return b;
}

b2Body* kinematic_box(b2World& w, double cx, double cy, double vy, double width, double height) {
  b2BodyDef def;
  def.type = b2_kinematicBody;
  def.position = vec(cx, cy);
  def.linearVelocity = vec(0.0, vy);
  b2Body* b = w.CreateBody(&def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(0.5 * width), static_cast<float>(0.5 * height));
  b2FixtureDef f;
  f.shape = &box;
  b->CreateFixture(&f);
  return b;
}

Platforms::Body body_of(const b2Body* b) {
  const b2Vec2 p = b->GetPosition(), v = b->GetLinearVelocity();
  return {p.x, p.y, b->GetAngle(), v.x, v.y, b->GetAngularVelocity()};
}
}  // namespace

struct Platforms::World {
  b2World world{b2Vec2(0.0f, -9.8f)};
  b2Body* ball = nullptr;
  std::array<b2Body*, 2> platform{};
};

Platforms::Platforms(int max_episode_steps, bool fix_platform1_velocity)
    : fixed_velocity_(fix_platform1_velocity) {
  spec_.id = fix_platform1_velocity ? "PlatformsFixed" : "Platforms";
  spec_.action = Box::uniform(1, -1.0f, 1.0f);
  spec_.dt = kDt;
  spec_.max_episode_steps = max_episode_steps < 0 ? kEpisodeSteps : max_episode_steps;
  spec_.observation = KeyedLayout::sorted(
      {{"ang_vel", 1}, {"platform0", 4}, {"platform1", 4}, {"position", 2}, {"velocity", 2}});
  const float inf = std::numeric_limits<float>::infinity();
  // The reference's bounds: [-1, 1] except the platforms' velocities, which are unbounded.
  std::vector<float> lo(13, -1.0f), hi(13, 1.0f);
  for (int i : {3, 4, 7, 8}) {
    lo[static_cast<size_t>(i)] = -inf;
    hi[static_cast<size_t>(i)] = inf;
  }
  spec_.observation_bounds = Box(lo, hi);
  spec_.goal = KeyedLayout::sorted({{"position", 2}});
  spec_.goal_bounds = Box::uniform(2, -1.0f, 1.0f);
  spec_.goal_thresholds = {kGoalRadius / kLevelWidth / 0.5};
  spec_.partial_observation = {"ang_vel", "platform0", "platform1", "position", "velocity"};
  spec_.subgoal = KeyedLayout::sorted({{"position", 2}, {"velocity", 2}});
  spec_.subgoal_bounds = Box::uniform(4, -1.0f, 1.0f);
  spec_.subgoal_thresholds = {0.05, 0.2};  // position (goal_achievement_threshold), velocity (hard-coded)
  reset(0);
}

Platforms::~Platforms() = default;

double Platforms::platform0_y(double t) {
  return 0.5 * (kGroundLevel + kLevel1) - 0.5 * kLevelThickness +
         0.5 * kDiff1 * std::sin(kOmega1 * t + kPhi1);
}

double Platforms::platform0_vy(double t) {
  return kOmega1 * 0.5 * kDiff1 * std::cos(kOmega1 * t + kPhi1);
}

double Platforms::platform1_y(double tau_steps) {
  return kLevel1 + 0.5 * kDiff1 - 0.5 * kLevelThickness +
         0.5 * kDiff1 * std::cos(kOmega2 * tau_steps * kDt + kPhi2);
}

double Platforms::platform1_vy(double tau_steps, bool active, bool fixed_velocity) {
  if (!active) return 0.0;
  const double omega = fixed_velocity ? kOmega2 : kOmega1;  // the reference's quirk: omega1
  return -omega * 0.5 * kDiff1 * std::sin(kOmega2 * tau_steps * kDt + kPhi2);
}

double Platforms::trigger_duration() {
  return 2.0 * kPi / kDt / kOmega2;
}

double Platforms::max_angular_velocity() {
  return 2.0 * kPi * kMaxVelocityComponent / (2.0 * kPi * kBallRadius);
}

// A fresh world in the episode's initial state: the level, the platforms at their t = 0 pose, the ball at rest
// on the ground at x = -0.8, the trigger off.
void Platforms::build_world() {
  world_ = std::make_unique<World>();
  b2World& w = world_->world;
  static_box(w, -0.0, -0.5 * kLevelWidth - 0.5, kLevelWidth, 1.0);             // pit floor
  static_box(w, -0.25, kGroundLevel - 0.35, 1.5, 0.7);                         // ground
  static_box(w, -0.5 * kLevelWidth - 0.5, 0.0, 1.0, 10.0);                     // left wall
  static_box(w, 0.5 * kLevelWidth + 0.5, 0.0, 1.0, 10.0);                      // right wall
  static_box(w, -0.5, kLevel2 - 0.5 * kLevelThickness, 1.0, kLevelThickness);  // upper level
  world_->platform[0] =
      kinematic_box(w, kPlatform0X, platform0_y(0.0), platform0_vy(0.0), kPlatformWidth, kLevelThickness);
  world_->platform[1] =
      kinematic_box(w, kPlatform1X, platform1_y(0.0), platform1_vy(0.0, false, fixed_velocity_),
                    kPlatformWidth, kLevelThickness);
  b2BodyDef def;
  def.type = b2_dynamicBody;
  def.position = vec(-0.8, kGroundLevel + kBallRadius);
  world_->ball = w.CreateBody(&def);
  b2CircleShape circle;
  circle.m_p.Set(0.0f, 0.0f);
  circle.m_radius = static_cast<float>(kBallRadius);
  b2FixtureDef f;  // friction 0.2 (default)
  f.shape = &circle;
  f.density = 1.0f;
  f.restitution = 0.4f;
  world_->ball->CreateFixture(&f);
  k_ = 0;
  trigger_active_ = false;
  tau_ = 0.0;
  actions_.clear();
}

void Platforms::reset(uint64_t seed) {
  build_world();
  Rng rng(seed);
  goal_x_ = -0.5;
  goal_x_ += rng.uniform(-0.1, 0.1);
  goal_y_ = kLevel2 + kGoalRadius;
  restored_exactly_ = true;
  write_obs();
}

void Platforms::advance(float action) {
  b2Body* ball = world_->ball;
  ball->ApplyForce(vec(action * kMaxForce, 0.0), ball->GetPosition(), true);
  const double t = static_cast<double>(k_) * kDt;
  b2Body* p0 = world_->platform[0];
  b2Body* p1 = world_->platform[1];
  p0->SetTransform(vec(kPlatform0X, platform0_y(t)), p0->GetAngle());
  p0->SetLinearVelocity(vec(0.0, platform0_vy(t)));
  p1->SetTransform(vec(kPlatform1X, platform1_y(tau_)), p1->GetAngle());
  p1->SetLinearVelocity(vec(0.0, platform1_vy(tau_, trigger_active_, fixed_velocity_)));
  world_->world.Step(static_cast<float>(kDt), kVelocityIterations, kPositionIterations);
  world_->world.ClearForces();
  // Clip the ball's velocities (in double, as the reference's np.clip, then back to Box2D's float).
  const double vmax = kMaxVelocityComponent - kClipMargin, wmax = max_angular_velocity() - kClipMargin;
  const b2Vec2 v = ball->GetLinearVelocity();
  ball->SetLinearVelocity(vec(std::clamp<double>(v.x, -vmax, vmax), std::clamp<double>(v.y, -vmax, vmax)));
  ball->SetAngularVelocity(static_cast<float>(std::clamp<double>(ball->GetAngularVelocity(), -wmax, wmax)));
  // The trigger (delta 1 per step).
  if (trigger_active_) {
    tau_ += 1.0;
    if (tau_ >= trigger_duration()) trigger_active_ = false;
  }
  if (!trigger_active_) {
    const double x = ball->GetPosition().x, y = ball->GetPosition().y;
    if (kTriggerX - 0.5 * kTriggerSize < x && x < kTriggerX + 0.5 * kTriggerSize &&
        kTriggerY - 0.5 * kTriggerSize < y && y < kTriggerY + 0.5 * kTriggerSize) {
      trigger_active_ = true;
      tau_ = 0.0;
    }
  }
  ++k_;
}

void Platforms::write_obs() {
  const Body b = ball();
  const auto norm_pos = [](double p) { return static_cast<float>(p / kLevelWidth * 2.0); };
  const auto norm_vel = [](double v) { return static_cast<float>(v / kMaxVelocityComponent); };
  obs_[0] = static_cast<float>(b.w / max_angular_velocity());
  for (int i = 0; i < 2; ++i) {
    const Body p = platform(i);
    const size_t o = 1 + 4 * static_cast<size_t>(i);
    obs_[o] = norm_pos(p.x);
    obs_[o + 1] = norm_pos(p.y);
    obs_[o + 2] = norm_vel(p.vx);
    obs_[o + 3] = norm_vel(p.vy);
  }
  obs_[9] = norm_pos(b.x);
  obs_[10] = norm_pos(b.y);
  obs_[11] = norm_vel(b.vx);
  obs_[12] = norm_vel(b.vy);
  achieved_ = {obs_[9], obs_[10]};
  desired_ = {norm_pos(goal_x_), norm_pos(goal_y_)};
}

GoalStep Platforms::step(std::span<const float> action) {
  if (action.size() != 1)
    throw EnvError(spec_.id + ": action has " + std::to_string(action.size()) + " elements, expected 1");
  if (!std::isfinite(action[0]))
    throw EnvError(spec_.id + ": action[0] = " + format_double(action[0]) + " is not finite");
  advance(action[0]);
  actions_.push_back(action[0]);
  write_obs();
  const Body b = ball();
  const double dx = b.x / kLevelWidth * 2.0 - goal_x_ / kLevelWidth * 2.0;
  const double dy = b.y / kLevelWidth * 2.0 - goal_y_ / kLevelWidth * 2.0;
  GoalStep r;
  r.success = std::sqrt(dx * dx + dy * dy) <= spec_.goal_thresholds[0];
  r.reward = r.success ? 0.0 : -1.0;
  r.terminated = r.success;
  r.truncated = spec_.max_episode_steps > 0 && k_ >= spec_.max_episode_steps;
  return r;
}

void Platforms::project_subgoal(std::span<float> out) const {
  out[0] = obs_[9];  // position
  out[1] = obs_[10];
  out[2] = obs_[11];  // velocity
  out[3] = obs_[12];
}

void Platforms::set_desired_goal(std::span<const float> goal) {
  check_in_space(spec_.goal, spec_.goal_bounds, goal, spec_.id + " desired goal");
  goal_x_ = goal[0] * (kLevelWidth / 2.0);
  goal_y_ = goal[1] * (kLevelWidth / 2.0);
  write_obs();
}

Platforms::Body Platforms::ball() const {
  return body_of(world_->ball);
}

Platforms::Body Platforms::platform(int i) const {
  return body_of(world_->platform.at(static_cast<size_t>(i)));
}

std::array<double, 17> Platforms::physical_state() const {
  const Body b = ball(), p0 = platform(0), p1 = platform(1);
  return {static_cast<double>(k_),
          trigger_active_ ? 1.0 : 0.0,
          tau_,
          b.x,
          b.y,
          b.angle,
          b.vx,
          b.vy,
          b.w,
          p0.x,
          p0.y,
          p0.vx,
          p0.vy,
          p1.x,
          p1.y,
          p1.vx,
          p1.vy};
}

std::vector<double> Platforms::get_state() const {
  std::vector<double> s = {goal_x_, goal_y_};
  const auto phys = physical_state();
  s.insert(s.end(), phys.begin(), phys.end());
  s.push_back(static_cast<double>(actions_.size()));
  s.insert(s.end(), actions_.begin(), actions_.end());
  return s;
}

void Platforms::set_state(std::span<const double> st) {
  const std::string who = spec_.id + ": set_state";
  if (st.size() < kFixedStateSize)
    throw EnvError(who + " got " + std::to_string(st.size()) + " values, expected at least " +
                   std::to_string(kFixedStateSize) + " (state of another env?)");
  for (size_t i = 0; i < st.size(); ++i)
    if (!std::isfinite(st[i])) throw EnvError(who + " value [" + std::to_string(i) + "] is not finite");
  const double k = st[2], n = st[kFixedStateSize - 1];
  if (k < 0 || k != std::floor(k) || n != k || st.size() != kFixedStateSize + static_cast<size_t>(n) ||
      (st[3] != 0.0 && st[3] != 1.0))
    throw EnvError(who + ": inconsistent state (step counter " + format_double(k) + ", " + format_double(n) +
                   " actions, " + std::to_string(st.size()) + " values; state of another env?)");
  // Replay the episode from its start on a fresh world: this rebuilds Box2D's contacts and solver state too.
  build_world();
  for (size_t i = kFixedStateSize; i < st.size(); ++i) {
    const float a = static_cast<float>(st[i]);
    advance(a);
    actions_.push_back(a);
  }
  goal_x_ = st[0];
  goal_y_ = st[1];
  const auto phys = physical_state();
  restored_exactly_ = std::equal(phys.begin(), phys.end(), st.begin() + 2);
  if (!restored_exactly_) {  // another Box2D build: impose the stored bodies and trigger
    trigger_active_ = st[3] != 0.0;
    tau_ = st[4];
    b2Body* ball = world_->ball;
    ball->SetTransform(vec(st[5], st[6]), static_cast<float>(st[7]));
    ball->SetLinearVelocity(vec(st[8], st[9]));
    ball->SetAngularVelocity(static_cast<float>(st[10]));
    for (size_t i = 0; i < 2; ++i) {
      const size_t o = 11 + 4 * i;
      world_->platform[i]->SetTransform(vec(st[o], st[o + 1]), 0.0f);
      world_->platform[i]->SetLinearVelocity(vec(st[o + 2], st[o + 3]));
    }
  }
  write_obs();
}

}  // namespace finerl::goal
