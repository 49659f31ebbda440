#pragma once
// Goal-conditioned tasks (the tasks of "Subgoal Reachability in Goal Conditioned Hierarchical Reinforcement
// Learning", the ASRD paper; docs/envs-goal.md). A GoalTask is a Gymnasium GoalEnv: its observation is made of
// named parts ({observation, desired_goal, achieved_goal}, and named keys inside `observation`), each flattened in
// sorted-key order as the reference code (graph_rl) does. It also declares what a goal-conditioned hierarchy
// needs: the partial observation the lower level sees, the subgoal space with its projection f(s) (named keys,
// per-key bounds) and default per-key subgoal thresholds, and the env-goal thresholds. make_env() offers every
// goal task as a plain Env too (FlatGoalEnv: observation [desired_goal, observation], reward -1 per step and 0 on
// success), so the flat agents, the trainer, grid and report work on them unchanged.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "finerl/core/space.hpp"
#include "finerl/env/env.hpp"

namespace finerl::goal {

// One named part of a flat vector.
struct KeySlice {
  std::string name;
  int offset = 0, size = 0;
};

// A flat vector made of named parts, laid out in sorted-key order.
struct KeyedLayout {
  std::vector<KeySlice> keys;  // sorted by name; offsets contiguous from 0
  // Sorts the (name, size) parts by name and assigns offsets. Throws std::invalid_argument on a duplicate name
  // or a size < 1 (a programming error in a task definition).
  static KeyedLayout sorted(std::vector<std::pair<std::string, int>> parts);
  int dim() const;
  // The part called `name`; UsageError naming `what` and the known keys if there is none.
  const KeySlice& find(std::string_view name, std::string_view what) const;
  std::vector<std::string> names() const;
};

struct GoalTaskSpec {
  std::string id;         // registry name, e.g. "Drawbridge"
  Box action;             // native action box
  double dt = 0.0;        // control period (s); nominal for Drawbridge, whose dynamics count steps
  int max_episode_steps;  // the task's own episode limit (truncated at it); 0 = none
  KeyedLayout observation;
  Box observation_bounds;
  KeyedLayout goal;                     // the env goal: desired_goal / achieved_goal
  Box goal_bounds;                      // the goal space; desired goals outside it are refused
  std::vector<double> goal_thresholds;  // per goal key: success iff every key's ||achieved - desired|| <= it
  std::vector<std::string> partial_observation;  // observation keys the lower level sees, sorted
  KeyedLayout subgoal;                           // keys of f(s), sorted
  Box subgoal_bounds;
  std::vector<double> subgoal_thresholds;  // default per-key epsilon for subgoal achievement (strict <)
};

struct GoalStep {
  double reward = 0.0;      // -1, or 0 when the desired goal is achieved
  bool success = false;     // the desired goal is achieved after this step
  bool terminated = false;  // = success (the reference tasks end an episode when the goal is reached)
  bool truncated = false;   // the task's episode limit was reached
};

class GoalTask {
 public:
  virtual ~GoalTask() = default;
  virtual const GoalTaskSpec& spec() const = 0;
  // Starts an episode: the initial state and a new desired goal, fully determined by `seed`.
  virtual void reset(uint64_t seed) = 0;
  // Applies `action` (native box; non-finite entries throw EnvError naming the task and index).
  virtual GoalStep step(std::span<const float> action) = 0;
  virtual std::span<const float> observation() const = 0;    // spec().observation layout
  virtual std::span<const float> desired_goal() const = 0;   // spec().goal layout
  virtual std::span<const float> achieved_goal() const = 0;  // spec().goal layout
  // f(s): the current state projected into the subgoal space (spec().subgoal layout).
  virtual void project_subgoal(std::span<float> out) const = 0;
  // Replaces the desired goal (tests, curricula); UsageError naming the key and its bounds if outside the goal
  // space.
  virtual void set_desired_goal(std::span<const float> goal) = 0;
  // Exact state (physics, counters, desired goal) for checkpoints.
  virtual std::vector<double> get_state() const = 0;
  virtual void set_state(std::span<const double> state) = 0;
  // A picture of the task with its desired goal and, optionally, subgoals (each in the subgoal layout).
  virtual bool render(int /*width*/, int /*height*/, std::span<const std::vector<float>> /*subgoals*/,
                      Frame& /*out*/) {
    return false;
  }
};

// True iff for every key k: ||a_k - b_k||_2 < thresholds[k] (strict; the subgoal test of the reference code).
bool keys_within(const KeyedLayout& layout, std::span<const float> a, std::span<const float> b,
                 std::span<const double> thresholds);
// True iff for every key k: ||a_k - b_k||_2 <= thresholds[k] (the env-goal test of the reference tasks).
bool keys_within_or_on(const KeyedLayout& layout, std::span<const float> a, std::span<const float> b,
                       std::span<const double> thresholds);
// Copies the spec's partial-observation keys of `observation` into `out` (sorted-key order).
void partial_observation(const GoalTaskSpec& spec, std::span<const float> observation, std::span<float> out);
int partial_observation_dim(const GoalTaskSpec& spec);
// ConfigError naming `field` unless `thresholds` has one finite value > 0 per key of `layout`.
void check_thresholds(const KeyedLayout& layout, std::span<const double> thresholds,
                      const std::string& field);
// UsageError naming `what`, the key and its bounds unless `goal` lies in `bounds` (and has the layout's size).
void check_in_space(const KeyedLayout& layout, const Box& bounds, std::span<const float> goal,
                    const std::string& what);

}  // namespace finerl::goal
