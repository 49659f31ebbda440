#pragma once
// The hierarchy's internal state (private to src/hrl/): the layout of the level observations and the
// per-episode controller. hierarchy.cpp runs it; hierarchy_state.cpp serialises it.
#include <cstdint>
#include <vector>

#include "finerl/env/goal/flat_goal_env.hpp"
#include "finerl/hrl/hierarchy.hpp"

namespace finerl::hrl {

// Slices of the env observation (the hierarchy view) and sizes of each level's observation
// [extra, goal, part]: the top sees [desired goal, observation], a lower level [subgoal, partial observation],
// HiTS level 0 [remaining time (converted), subgoal, partial observation].
struct HierarchyAgent::Layout {
  goal::HierarchyObsLayout env;
  std::vector<int> partial_index;           // observation entries of the partial observation, in order
  std::vector<int> extra, goal, part, act;  // per level
  int obs(int l) const { return extra[l] + goal[l] + part[l]; }
};

// One level's transitions under its current goal, kept until that (sub)episode ends for hindsight relabelling.
struct LevelEpisode {
  int n = 0;
  std::vector<float> part, next_part, action, achieved_next;  // rows: [n, part] [n, part] [n, act] [n, goal]
  std::vector<float> reward, dt, dt_next;  // [n]; dt: HiTS level 0's remaining time (converted)
  std::vector<uint8_t> done;
  std::vector<int64_t> t_next;  // the episode step after the transition (HiTS level 0)
  void clear() {
    n = 0;
    part.clear(), next_part.clear(), action.clear(), achieved_next.clear();
    reward.clear(), dt.clear(), dt_next.clear(), done.clear(), t_next.clear();
  }
};

struct LevelRun {
  std::vector<float> goal;     // native units (the top: the env's desired goal)
  bool active = false;         // has a current action
  std::vector<float> obs;      // the level's observation when it chose the action
  std::vector<float> part;     // its goal-independent part
  std::vector<float> action;   // in [-1, 1]
  bool testing = false;        // a testing action (levels >= 1)
  bool deterministic = false;  // a level above is testing and hrl deterministic_testing is on
  int64_t n = 0;               // actions taken under the current goal
  int64_t start = 0;           // episode step at which the current goal was set
  double delta_t = 0.0;        // HiTS level 0: the timed subgoal's duration in env steps
  LevelEpisode ep;
};

struct HierarchyAgent::Controller {
  std::vector<LevelRun> level;
  int64_t step = 0;  // env steps in this episode
  bool over = true;  // the top level's episode has ended (the env episode must end)
  std::vector<float> f_next, part_next, top_next;  // scratch at s'
};

}  // namespace finerl::hrl
