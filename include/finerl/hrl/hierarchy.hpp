#pragma once
// Goal-conditioned hierarchies: HAC (Levy et al. 2019, "Learning Multi-Level Hierarchies with Hindsight") and
// HiTS (Gürtler et al. 2021, "Hierarchical Reinforcement Learning with Timed Subgoals"), with the subgoal
// required distance of each lower level as a strategy (fixed, or ASRD: "Subgoal Reachability in Goal Conditioned
// Hierarchical Reinforcement Learning", Sec. 4, Algorithm 1). The semantics are those of the code that produced
// the ASRD paper's numbers (graph_rl); docs/hrl.md lists them, with the points where finerl offers a switch.
//
// A hierarchy is an ordinary Agent on a goal task seen through its hierarchy view (env.goal_view = hierarchy:
// observations [desired_goal, observation, achieved_goal, f(s)], docs/envs-goal.md), so the Trainer, its
// evaluation protocol, checkpoints, `finerl grid` and `finerl report` run it unchanged. Every level is a SAC
// learner (algo/sac_agent.hpp) with its own replay of relabelled transitions. Level 0 acts in the env; level l >= 1
// proposes goals for level l - 1; the top level L - 1 pursues the env's desired goal within a budget of actions.
// Torch-free header.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "finerl/algo/agent.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/sac.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/goal/goal_task.hpp"
#include "finerl/hrl/subgoal_threshold.hpp"
#include "finerl/replay/hindsight.hpp"

namespace finerl {
class SacAgent;
}

namespace finerl::hrl {

enum class HrlAlgo { Hac, Hits };

// One level's learner and its data (keys <algo>.level<l>.*; the reference settings per task are the presets).
struct LevelConfig {
  SacConfig sac;  // gamma, tau, lr, alpha (fixed or learned), hidden sizes, batch, buffer size ...
  double updates_per_step = 1.0;  // gradient steps per training env step, made after every training episode
  int64_t learning_starts = 0;    // no update before this many training env steps
  HindsightStrategy hindsight = HindsightStrategy::Future;
  int n_hindsight = 3;            // hindsight goals per transition
  double testing_fraction = 0.3;  // share of testing actions (levels >= 1; level 0 has no child to test)
};

struct HierarchyConfig {
  HrlAlgo algo = HrlAlgo::Hac;
  int levels = 2;
  int64_t budget = 0;  // the top level's actions per episode (its subgoal budget)
  std::vector<double>
      horizons;              // HAC: H_l for l < top, level l's actions per goal (a float, compared with >=)
  double delta_t_max = 0.0;  // HiTS: the longest timed subgoal, in env steps
  double delta_t_weight = 0.0;    // HiTS: w_dt of the top level's auxiliary reward -w_dt (dt + 1) / 2
  std::vector<double> penalties;  // per level l >= 1: reward of a failed testing action (default -its budget)
  bool bootstrap_testing =
      true;  // testing transitions bootstrap (the reference code) or are terminal (HAC paper)
  bool deterministic_testing = false;  // levels below a testing action act deterministically (the papers) or
                                       // stay stochastic (the reference code)
  SrdConfig srd;                       // the subgoal thresholds of every level below the top
  std::vector<LevelConfig> level;      // [levels], level 0 first

  // Reads <algo>.* and srd.* for the goal task `task` (its max_episode_steps sets the default horizons);
  // `total_steps` (train.steps) sets the default replay sizes as the reference code does.
  static HierarchyConfig from(const Config& c, HrlAlgo algo, const goal::GoalTaskSpec& task,
                              int64_t max_episode_steps, int64_t total_steps);
};

class HierarchyAgent final : public Agent {
 public:
  HierarchyAgent(const EnvSpec& env, const goal::GoalTaskSpec& task, HierarchyConfig cfg, uint64_t seed);
  ~HierarchyAgent() override;
  std::string name() const override;
  UpdateSchedule schedule() const override { return {0, 1, 1}; }  // learns after every training episode
  void act(std::span<const float> obs, bool explore, std::span<float> action) override;
  void observe(const Transition& t) override;
  void on_episode_start() override;
  UpdateStats update() override;
  bool ended_episode() const override;
  void on_test_episode_start() override;
  bool observe_test(std::span<const float> next_obs, bool terminated, bool truncated) override;
  std::vector<std::vector<float>> test_subgoals() const override;
  void save(Archive& ar) const override;
  void load(const Archive& ar) override;
  void save_policy(Archive& ar) const override;
  void load_policy(const Archive& ar) override;

  const HierarchyConfig& config() const { return cfg_; }
  const SubgoalThreshold& threshold(int level) const { return thresholds_.at(static_cast<size_t>(level)); }
  const SacAgent& learner(int level) const { return *learners_.at(static_cast<size_t>(level)); }
  int64_t training_steps() const { return total_steps_; }

  struct Controller;  // one episode's state of every level (hierarchy.cpp)

 private:
  struct Layout;  // slices of the env observation and of each level's observation
  void begin_episode(Controller& c) const;
  void choose_actions(Controller& c, std::span<const float> obs, bool training);
  void step_levels(Controller& c, std::span<const float> next_obs, bool env_success, bool env_done,
                   bool training);
  void finish_level_episode(Controller& c, int l, std::span<const float> next_obs, bool training);
  void store_level0(Controller& c, bool training);
  void store_upper(Controller& c, int l, bool training);
  void push(int l, std::span<const float> obs, std::span<const float> action, double reward, bool done,
            std::span<const float> next_obs);
  bool own_goal_achieved(int l, std::span<const float> achieved, std::span<const float> goal) const;
  double aux_reward(int l, std::span<const float> action) const;

  EnvSpec env_;
  goal::GoalTaskSpec task_;
  HierarchyConfig cfg_;
  std::unique_ptr<Layout> layout_;
  std::vector<std::unique_ptr<SacAgent>> learners_;  // [levels]
  std::vector<SubgoalThreshold> thresholds_;         // [levels - 1]: the SRD of each level below the top
  std::unique_ptr<Controller> train_, test_;
  Rng rng_;                          // testing draws, hindsight sampling, HiTS time draws (training only)
  int64_t total_steps_ = 0;          // training env steps
  std::vector<int64_t> last_learn_;  // per level: training step of the last learn (-1: never)
  bool learn_pending_ = false;       // a training episode ended; update() learns
  int64_t hl_actions_ = 0;           // ended level-0 (sub)episodes of training, in all
  // Since the last reported update: ended level-0 (sub)episodes, how many reached their subgoal, their steps.
  int64_t hl_ended_ = 0, hl_achieved_ = 0, hl_steps_ = 0;
  double hl_dist_sum_ = 0.0;  // sum of ||g - f(s_end)||_2 over those
  // ... and their histogram in units of ||eps_task||_2 (the task's default SRD): bin 0 = [0, 2^-8), bin k =
  // [2^(k-9), 2^(k-8)) for k = 1..16, bin 17 = [2^8, inf). Reported per training episode (dist_hist_<k>), so
  // `finerl report` recovers the counts of any part of training (the ASRD paper's Fig. 5).
  static constexpr int kDistBins = 18;
  std::vector<int64_t> hl_dist_hist_ = std::vector<int64_t>(kDistBins, 0);
  double dist_unit_ = 1.0;
  std::vector<float> row_obs_, row_next_, row_action_;  // scratch rows for replay pushes
  std::vector<int> hindsight_idx_;                      // scratch: indices of hindsight goals
};

std::unique_ptr<Agent> make_hac_agent(const AgentContext& ctx);
std::unique_ptr<Agent> make_hits_agent(const AgentContext& ctx);
std::vector<AgentFactoryEntry> hrl_agents();

}  // namespace finerl::hrl
