// The configuration of a goal-conditioned hierarchy (docs/hrl.md, "Configuration"): <algo>.* for the hierarchy,
// <algo>.level<l>.* for each level's SAC learner, srd.* for the subgoal thresholds. The defaults are the settings
// the reference code (graph_rl, used by the HiTS and ASRD papers) shares across tasks; the per-task values are
// the presets (presets/hac/, presets/hits/).
#include <algorithm>
#include <cmath>

#include "finerl/core/error.hpp"
#include "finerl/hrl/hierarchy.hpp"

namespace finerl::hrl {
namespace {

std::string algo_key(HrlAlgo a) {
  return a == HrlAlgo::Hac ? "hac" : "hits";
}

// graph_rl's SAC (tianshou 0.3): sigma = exp(head) clamped to [1e-3, 6], the mean to [-3, 3].
constexpr double kSigmaMin = 1e-3, kSigmaMax = 6.0, kMeanMax = 3.0;

LevelConfig read_level(const Config& c, const std::string& p, int level, bool top, HrlAlgo algo,
                       int64_t act_dim, int64_t default_buffer) {
  LevelConfig r;
  SacConfig& s = r.sac;
  s.gamma = c.get_double(p + "gamma", top ? 0.97 : 0.99, Range::closed(0.0, 1.0));
  s.tau = c.get_double(p + "tau", 0.005, Range{0.0, 1.0, true, false});
  const double lr = c.get_double(p + "lr", 3e-4, Range::positive());
  s.actor_lr = s.critic_lr = lr;
  s.adam_eps = c.get_double(p + "adam_eps", 1e-8, Range::positive());
  s.batch_size = static_cast<int>(c.get_int(p + "batch_size", 256, Range::closed(1, 1 << 20)));
  s.actor_hidden = s.critic_hidden = [&] {
    auto h = c.get_int_list(p + "hidden", {32, 32}, Range::at_least(1));
    if (h.empty())
      throw ConfigError(p + "hidden = [] is out of range: must list at least one hidden layer size");
    return h;
  }();
  // alpha: fixed (auto_alpha false), or learned from log alpha = ln(alpha) towards target_entropy at alpha_lr.
  s.auto_alpha = c.get_bool(p + "auto_alpha", false);
  s.alpha = c.get_double(p + "alpha", s.auto_alpha ? 1.0 : 0.01, Range::positive());
  s.alpha_lr = c.get_double(p + "alpha_lr", 1e-3, Range::positive());
  s.target_entropy = c.get_double(p + "target_entropy", -static_cast<double>(act_dim), Range::any());
  // LogSigmoid head (Q <= 0) for levels with rewards -1/0; HiTS level 0 (rewards 0/1) has none.
  s.negative_critic = c.get_bool(p + "negative_critic", !(algo == HrlAlgo::Hits && level == 0));
  s.random_action_prob = c.get_double(p + "random_action_prob", 0.05, Range::closed(0.0, 1.0));
  s.buffer_size = c.get_int(p + "buffer_size", default_buffer, Range::at_least(1));
  s.random_warmup = false;
  s.log_std_min = std::log(kSigmaMin);
  s.log_std_max = std::log(kSigmaMax);
  s.mean_max = kMeanMax;
  s.learning_starts = 0;
  s.update_every = 1;
  s.gradient_steps = 1;
  r.updates_per_step = c.get_double(p + "updates_per_step", 1.0, Range::non_negative());
  r.learning_starts = c.get_int(p + "learning_starts", 0, Range::non_negative());
  r.hindsight = parse_hindsight_strategy(c.get_string(p + "hindsight", "future", {"future", "episode"}),
                                         p + "hindsight");
  if (algo == HrlAlgo::Hits && level == 0 && r.hindsight == HindsightStrategy::Episode)
    throw ConfigError(
        p + "hindsight = episode is not allowed: a timed-subgoal level relabels with future goals only");
  r.n_hindsight = static_cast<int>(c.get_int(p + "n_hindsight", 3, Range::closed(0, 1000)));
  r.testing_fraction = level == 0 ? 0.0 : c.get_double(p + "testing_fraction", 0.3, Range::closed(0.0, 1.0));
  return r;
}

}  // namespace

HierarchyConfig HierarchyConfig::from(const Config& c, HrlAlgo algo, const goal::GoalTaskSpec& task,
                                      int64_t max_episode_steps, int64_t total_steps) {
  const std::string a = algo_key(algo) + ".";
  HierarchyConfig r;
  r.algo = algo;
  r.levels = static_cast<int>(c.get_int(a + "levels", 2, Range::closed(2, 8)));
  if (algo == HrlAlgo::Hits && r.levels != 2)
    throw ConfigError(
        "hits.levels = " + std::to_string(r.levels) +
        " is out of range: HiTS is defined for 2 levels (a timed-subgoal level with a timed-subgoal "
        "child is not); use hac for more levels");
  if (max_episode_steps <= 0)
    throw ConfigError("env.max_episode_steps = " + std::to_string(max_episode_steps) +
                      " is out of range: a hierarchy needs an episode limit (its horizons derive from it)");
  r.budget = c.get_int(a + "budget", 10, Range::closed(1, max_episode_steps));
  const double ep = static_cast<double>(max_episode_steps);
  // The reference code's level-0 horizon: the episode limit shared out over the top level's budget.
  const double per_action = ep / static_cast<double>(r.budget);
  if (algo == HrlAlgo::Hac) {
    const int lower = r.levels - 1;
    const double h = std::pow(per_action, 1.0 / lower);
    r.horizons = c.get_double_list(a + "horizon", std::vector<double>(static_cast<size_t>(lower), h),
                                   Range::at_least(1.0));
    if (static_cast<int>(r.horizons.size()) != lower)
      throw ConfigError(a + "horizon has " + std::to_string(r.horizons.size()) +
                        " values: must list one horizon per level below the top (" + std::to_string(lower) +
                        ")");
  } else {
    r.delta_t_max = c.get_double(a + "delta_t_max", per_action, Range::at_least(1.0));
    r.delta_t_weight = c.get_double(a + "delta_t_weight", 0.0, Range::non_negative());
  }
  // Actions a level can take per goal: the horizon below the top, the budget at the top.
  auto max_actions = [&](int l) -> double {
    if (l == r.levels - 1) return static_cast<double>(r.budget);
    return algo == HrlAlgo::Hac ? r.horizons[static_cast<size_t>(l)] : r.delta_t_max;
  };
  std::vector<double> penalty_default;
  for (int l = 1; l < r.levels; ++l) penalty_default.push_back(-max_actions(l));
  r.penalties = c.get_double_list(a + "penalty", penalty_default, Range::any());
  if (r.penalties.size() != penalty_default.size())
    throw ConfigError(a + "penalty has " + std::to_string(r.penalties.size()) +
                      " values: must list one per level above level 0 (" +
                      std::to_string(penalty_default.size()) + ")");
  r.bootstrap_testing = c.get_bool(a + "bootstrap_testing", true);
  r.deterministic_testing = c.get_bool(a + "deterministic_testing", false);
  r.srd = SrdConfig::from(c);

  const int64_t sub_dim = task.subgoal_bounds.dim();
  for (int l = 0; l < r.levels; ++l) {
    const bool top = l == r.levels - 1;
    const std::string p = a + "level" + std::to_string(l) + ".";
    int64_t act_dim = l == 0 ? static_cast<int64_t>(task.action.dim()) : sub_dim;
    if (top && algo == HrlAlgo::Hits) act_dim += 1;  // [delta_t, goal]
    // Replay capacity as the reference code sizes it (the HiTS repository's scripts/run/graphs.py): transitions per
    // run times (n_hindsight + 1). HiTS level 0 stores one transition per env step; a HAC level l one per
    // action, i.e. episodes * prod_{j >= l} (actions per goal of level j).
    const int n_hg = static_cast<int>(c.has(p + "n_hindsight") ? c.get_int(p + "n_hindsight", 3) : 3);
    double per_run = 0.0;
    if (algo == HrlAlgo::Hits && l == 0) {
      per_run = static_cast<double>(total_steps);
    } else {
      double prod = 1.0;
      for (int j = l; j < r.levels; ++j) prod *= max_actions(j);
      per_run = std::floor(static_cast<double>(total_steps) / ep * prod);
    }
    const int64_t buffer = std::max<int64_t>(1024, static_cast<int64_t>(per_run) * (n_hg + 1));
    r.level.push_back(read_level(c, p, l, top, algo, act_dim, buffer));
  }
  return r;
}

}  // namespace finerl::hrl
