#pragma once
// The environment interface, with Gymnasium semantics:
//  * `terminated`: the MDP reached a terminal state (no bootstrapping through it);
//  * `truncated`: the episode was cut (time limit); the returned `obs` is the TRUE final observation of the
//  episode,
//    so learners can bootstrap from it. The next call must be reset().
// Envs act in their native action box; make_env() wraps them so agents see actions in [-1, 1] (RescaleAction)
// and a time limit (TimeLimit). Envs know nothing of learning.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "finerl/core/space.hpp"

namespace finerl {

struct EnvSpec {
  std::string id;             // registry name, e.g. "Hopper"
  Box observation;            // observation bounds (may be infinite)
  Box action;                 // action bounds the env accepts
  double dt = 0.0;            // control period in seconds (base dt / time_divisor)
  int max_episode_steps = 0;  // time limit in env steps (0 = none); base limit * time_divisor
  int time_divisor = 1;
  // The factor each entry of the env's raw observation was multiplied by before it was returned (empty: none,
  // all 1). Set by env.velocity_scale; `finerl export` folds it into the deployed policy, which then takes the
  // raw observation (docs/deploy.md).
  std::vector<double> obs_scale;
};

struct StepResult {
  std::span<const float> obs;  // valid until the next call on the env
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  bool unstable = false;  // the simulation blew up (non-finite state / solver warning); implies terminated
};

// Named per-step quantities (reward terms, x position ...), exposed for tests and logging.
struct InfoTerm {
  std::string_view name;
  double value;
};

// RGB frame, rows top to bottom.
struct Frame {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3
};

class Env {
 public:
  virtual ~Env() = default;
  virtual const EnvSpec& spec() const = 0;
  // Starts an episode. The seed fully determines the initial state (Gymnasium reset(seed=...)).
  virtual std::span<const float> reset(uint64_t seed) = 0;
  // Applies `action` (size spec().action.dim(); must be finite: a NaN/inf throws EnvError naming the env and
  // index).
  virtual StepResult step(std::span<const float> action) = 0;
  virtual std::span<const InfoTerm> info() const { return {}; }
  // Exact mid-episode state (physics + counters) for checkpoints; set_state restores it bit for bit.
  virtual std::vector<double> get_state() const = 0;
  virtual void set_state(std::span<const double> state) = 0;
  // Offscreen rendering; returns false when the env cannot render.
  virtual bool render(int /*width*/, int /*height*/, Frame& /*out*/) { return false; }
  // The same picture with a hierarchy's live subgoals drawn in (each in the goal task's subgoal layout,
  // native units; docs/envs-goal.md, "Pictures"). Envs without subgoals ignore them: the default is render().
  virtual bool render_with_subgoals(int width, int height, std::span<const std::vector<float>> /*subgoals*/,
                                    Frame& out) {
    return render(width, height, out);
  }
};

// What a goal task's env observes (docs/envs-goal.md, "The hierarchy view"):
//  * Flat: [desired_goal, observation], the input of a flat agent (and of the reference code's top level);
//  * Hierarchy: [desired_goal, observation, achieved_goal, f(s)], all a goal-conditioned hierarchy needs to
//    run as an ordinary Agent (goal/flat_goal_env.hpp, hierarchy_obs_layout).
// Other envs accept only Flat.
enum class GoalView { Flat, Hierarchy };

struct EnvOptions {
  int time_divisor = 1;         // docs/envs.md, "Time divisor d": physics dt / d, limit x d, reward / d
  int max_episode_steps = -1;   // -1: the env's default (x time_divisor); 0: no limit
  bool rescale_actions = true;  // wrap so the agent acts in [-1, 1]
  GoalView goal_view = GoalView::Flat;  // goal tasks only (env.goal_view: flat | hierarchy)
  // MuJoCo tasks only (env.ctrl_cost_on_raw_action): the control cost charges the action as given, before
  // clipping to the box (PyBullet's locomotion convention), instead of the applied one (docs/envs.md).
  bool ctrl_cost_on_raw_action = false;
  // MuJoCo tasks only (env.velocity_scale): the observation's velocity entries (qvel) multiplied by this,
  // e.g. 0.1, the factor PyBullet's locomotion tasks apply to joint speeds (docs/envs.md).
  double velocity_scale = 1.0;
  // PendulumHAC and UR5Reacher only (env.reset_keeps_control): reset takes its one physics step with the control
  // the previous episode left, as the reference code does (true, the default), or with zero control (false), so
  // that the seed alone fixes the first state, as Gymnasium's reset contract asks (docs/envs-goal.md).
  bool reset_keeps_control = true;
};

// Creates a registered env ("Pendulum", "HalfCheetah", "Hopper-v4" ...). Unknown names throw UsageError
// listing the known ones.
std::unique_ptr<Env> make_env(const std::string& name, const EnvOptions& opts = {});
std::vector<std::string> list_envs();  // canonical names, sorted
}  // namespace finerl
