// HAC and HiTS: the control loop of a goal-conditioned hierarchy, as the code behind the HiTS and ASRD papers
// runs it (graph_rl; docs/hrl.md, "The control loop"). One env step, top level first:
//
//   act:     every level l without a current action chooses one: level l >= 1 a goal for level l - 1 (HAC: a
//            subgoal g in the subgoal box; HiTS: a timed subgoal [dt, g], dt in [-1, 1] for [0, dt_max] steps),
//            level 0 the env action. A level >= 1 marks its action a testing one with probability
//            testing_fraction (training only).
//   observe: level 0 evaluates its goal at s' (HAC: achieved iff ||f(s') - g|| < eps per key, reward 0 / -1,
//            ended on achievement or after H actions; HiTS: reward 1 at expiry if achieved, else 0, ended at
//            expiry). When level l's episode under its goal ends (or the env episode does), level l stores it with
//            hindsight goals, the SRD of level l takes the final error d = g - f(s_end) (ASRD, Algorithm 1), and
//            level l + 1's action is complete: its reward (own goal achieved: 0, else -1; HiTS top minus
//            w_dt (dt + 1) / 2), a testing transition with the penalty if it was a testing action whose child failed,
//            and a hindsight-action transition (the action replaced by what the child achieved, if it failed).
//   learn:   after every training episode, each level makes int(updates_per_step * new env steps) SAC updates.
//
// Test episodes run a separate controller: every level deterministic, no random actions, nothing stored.
#include "finerl/hrl/hierarchy.hpp"

#include <algorithm>
#include <cmath>

#include "controller.hpp"
#include "finerl/algo/sac_agent.hpp"
#include "finerl/core/error.hpp"
#include "finerl/env/goal/flat_goal_env.hpp"

namespace finerl::hrl {

namespace {

// Native subgoal from an action in [-1, 1] (the reference code rescales the level's action linearly to its box).
void to_box(const Box& box, const float* a, float* out) {
  for (size_t i = 0; i < box.dim(); ++i)
    out[i] = box.low[i] + 0.5f * (a[i] + 1.0f) * (box.high[i] - box.low[i]);
}
// And back, clipped to [-1, 1] (how the reference code stores a relabelled action).
void from_box(const Box& box, const float* g, float* out) {
  for (size_t i = 0; i < box.dim(); ++i) {
    const float w = box.high[i] - box.low[i];
    const float a = w > 0.0f ? 2.0f * (g[i] - box.low[i]) / w - 1.0f : 0.0f;
    out[i] = std::clamp(a, -1.0f, 1.0f);
  }
}

// "<head><l>_<tail>" (built with +=: GCC 12's -Wrestrict misfires on operator+(const char*, string&&)).
std::string fmt_key(const char* head, size_t l, const std::string& tail) {
  std::string s = head;
  s += std::to_string(l);
  s += '_';
  s += tail;
  return s;
}

std::string dist_bin_name(int k) {  // dist_hist_00 ... dist_hist_17
  std::string s = "dist_hist_";
  if (k < 10) s += '0';
  s += std::to_string(k);
  return s;
}

template <class T>
void append(std::vector<T>& v, std::span<const T> x) {
  v.insert(v.end(), x.begin(), x.end());
}

std::span<const float> row(const std::vector<float>& v, int i, int width) {
  return {v.data() + static_cast<size_t>(i) * width, static_cast<size_t>(width)};
}

}  // namespace

HierarchyAgent::~HierarchyAgent() = default;

HierarchyAgent::HierarchyAgent(const EnvSpec& env, const goal::GoalTaskSpec& task, HierarchyConfig cfg,
                               uint64_t seed)
    : env_(env), task_(task), cfg_(std::move(cfg)), rng_(Rng::derive(seed, "hrl/hierarchy")) {
  layout_ = std::make_unique<Layout>();
  Layout& L = *layout_;
  L.env = goal::hierarchy_obs_layout(task_);
  if (static_cast<int>(env.observation.dim()) != L.env.total)
    throw UsageError(
        name() +
        " needs the hierarchy view of a goal task (env.goal_view = hierarchy, the default of --algo " +
        name() + "): the env '" + env.id + "' has " + std::to_string(env.observation.dim()) +
        " observation entries, the hierarchy view of " + task_.id + " has " + std::to_string(L.env.total));
  for (const auto& key : task_.partial_observation) {
    const auto& k = task_.observation.find(key, task_.id + " partial observation");
    for (int i = 0; i < k.size; ++i) L.partial_index.push_back(k.offset + i);
  }
  const int levels = cfg_.levels, top = levels - 1;
  const bool hits = cfg_.algo == HrlAlgo::Hits;
  for (int l = 0; l < levels; ++l) {
    L.extra.push_back(hits && l == 0 ? 1 : 0);
    L.goal.push_back(l == top ? L.env.goal_dim : L.env.subgoal_dim);
    L.part.push_back(l == top ? L.env.obs_dim : static_cast<int>(L.partial_index.size()));
    L.act.push_back(l == 0 ? static_cast<int>(env.action.dim())
                           : L.env.subgoal_dim + (hits && l == top ? 1 : 0));
  }
  if (static_cast<int>(cfg_.level.size()) != levels)
    throw ConfigError(name() + ": " + std::to_string(cfg_.level.size()) + " level configs for " +
                      std::to_string(levels) + " levels");
  for (int l = 0; l < levels; ++l) {
    EnvSpec s;
    s.id = env.id + "/level" + std::to_string(l);
    s.observation = Box::uniform(static_cast<size_t>(L.obs(l)), -INFINITY, INFINITY);
    s.action = Box::uniform(static_cast<size_t>(L.act[l]), -1.0f, 1.0f);
    s.dt = env.dt;
    s.max_episode_steps = env.max_episode_steps;
    learners_.push_back(
        std::make_unique<SacAgent>(s, cfg_.level[static_cast<size_t>(l)].sac,
                                   Rng::derive(seed, "hrl/level" + std::to_string(l)).next_u64()));
  }
  for (int l = 0; l < top; ++l) thresholds_.emplace_back(task_.subgoal, task_.subgoal_thresholds, cfg_.srd);
  last_learn_.assign(static_cast<size_t>(levels), -1);
  double unit2 = 0.0;
  for (double e : task_.subgoal_thresholds) unit2 += e * e;
  dist_unit_ = unit2 > 0.0 ? std::sqrt(unit2) : 1.0;
  auto make_controller = [&] {
    auto c = std::make_unique<Controller>();
    c->level.resize(static_cast<size_t>(levels));
    for (int l = 0; l < levels; ++l) {
      auto& r = c->level[static_cast<size_t>(l)];
      r.goal.assign(static_cast<size_t>(L.goal[l]), 0.0f);
      r.obs.assign(static_cast<size_t>(L.obs(l)), 0.0f);
      r.part.assign(static_cast<size_t>(L.part[l]), 0.0f);
      r.action.assign(static_cast<size_t>(L.act[l]), 0.0f);
    }
    c->f_next.assign(static_cast<size_t>(L.env.subgoal_dim), 0.0f);
    c->part_next.assign(L.partial_index.size(), 0.0f);
    c->top_next.assign(static_cast<size_t>(L.env.obs_dim), 0.0f);
    return c;
  };
  train_ = make_controller();
  test_ = make_controller();
  int widest = 0, widest_act = 0;
  for (int l = 0; l < levels; ++l)
    widest = std::max(widest, L.obs(l)), widest_act = std::max(widest_act, L.act[l]);
  row_obs_.assign(static_cast<size_t>(widest), 0.0f);
  row_next_.assign(static_cast<size_t>(widest), 0.0f);
  row_action_.assign(static_cast<size_t>(widest_act), 0.0f);
}

std::string HierarchyAgent::name() const {
  return cfg_.algo == HrlAlgo::Hac ? "hac" : "hits";
}

// ---- the control loop --------------------------------------------------------------------------------------

void HierarchyAgent::begin_episode(Controller& c) const {
  for (auto& r : c.level) {
    r.active = false;
    r.testing = r.deterministic = false;
    r.n = 0;
    r.start = 0;
    r.delta_t = 0.0;
    r.ep.clear();
  }
  c.step = 0;
  c.over = false;
}

void HierarchyAgent::on_episode_start() {
  begin_episode(*train_);
}
void HierarchyAgent::on_test_episode_start() {
  begin_episode(*test_);
}

void HierarchyAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  check_observation_size(obs, layout_->env.total);
  Controller& c = explore ? *train_ : *test_;
  if (c.over) begin_episode(c);  // act() without an episode start (e.g. a fresh test rollout)
  choose_actions(c, obs, explore);
  const auto& a = c.level[0].action;
  std::copy(a.begin(), a.end(), action.begin());
}

void HierarchyAgent::choose_actions(Controller& c, std::span<const float> obs, bool training) {
  const Layout& L = *layout_;
  const int top = cfg_.levels - 1;
  const auto observation =
      obs.subspan(static_cast<size_t>(L.env.observation), static_cast<size_t>(L.env.obs_dim));
  for (int l = top; l >= 0; --l) {
    LevelRun& r = c.level[static_cast<size_t>(l)];
    if (r.active) continue;
    if (l == top) {
      const auto g =
          obs.subspan(static_cast<size_t>(L.env.desired_goal), static_cast<size_t>(L.env.goal_dim));
      std::copy(g.begin(), g.end(), r.goal.begin());
      std::copy(observation.begin(), observation.end(), r.part.begin());
    } else {
      for (size_t i = 0; i < L.partial_index.size(); ++i)
        r.part[i] = observation[static_cast<size_t>(L.partial_index[i])];
    }
    // The level's observation [extra, goal, part]; HiTS level 0's extra is its remaining time, converted to
    // [-1, 1] as convert(t) = 2 t / dt_max - 1.
    float* o = r.obs.data();
    if (L.extra[l] == 1) {
      const double remaining = r.delta_t - static_cast<double>(c.step - r.start);
      *o++ = static_cast<float>(2.0 * remaining / cfg_.delta_t_max - 1.0);
    }
    o = std::copy(r.goal.begin(), r.goal.end(), o);
    std::copy(r.part.begin(), r.part.end(), o);
    const LevelConfig& lc = cfg_.level[static_cast<size_t>(l)];
    r.testing = training && l >= 1 && lc.testing_fraction > 0.0 && rng_.bernoulli(lc.testing_fraction);
    learners_[static_cast<size_t>(l)]->act(r.obs, training && !r.deterministic, r.action);
    r.active = true;
    if (l == 0) break;
    // The child's new goal.
    LevelRun& child = c.level[static_cast<size_t>(l - 1)];
    const float* a = r.action.data();
    if (cfg_.algo == HrlAlgo::Hits) {  // [dt, g]: dt in [-1, 1] is (dt + 1) / 2 dt_max env steps
      child.delta_t = 0.5 * (static_cast<double>(a[0]) + 1.0) * cfg_.delta_t_max;
      ++a;
    }
    to_box(task_.subgoal_bounds, a, child.goal.data());
    child.active = false;
    child.n = 0;
    child.start = c.step;
    child.deterministic = cfg_.deterministic_testing && (r.testing || r.deterministic);
    child.ep.clear();
  }
}

void HierarchyAgent::observe(const Transition& t) {
  ++total_steps_;
  Controller& c = *train_;
  const bool env_done = t.terminated || t.truncated;
  step_levels(c, t.next_obs, t.terminated, env_done, /*training=*/true);
  if (c.over || env_done) {
    c.over = true;
    learn_pending_ = true;
  }
}

bool HierarchyAgent::ended_episode() const {
  return train_->over;
}

bool HierarchyAgent::observe_test(std::span<const float> next_obs, bool terminated, bool truncated) {
  check_observation_size(next_obs, layout_->env.total);
  step_levels(*test_, next_obs, terminated, terminated || truncated, /*training=*/false);
  if (terminated || truncated) test_->over = true;
  return test_->over;
}

bool HierarchyAgent::own_goal_achieved(int l, std::span<const float> achieved,
                                       std::span<const float> goal) const {
  if (l == cfg_.levels - 1)  // the env goal, with the task's thresholds (<=, as the task counts success)
    return goal::keys_within_or_on(task_.goal, achieved, goal, task_.goal_thresholds);
  return thresholds_[static_cast<size_t>(l)].achieved(achieved, goal);
}

// HiTS: the top level pays -w_dt (dt + 1) / 2 per action for the duration it asks for.
double HierarchyAgent::aux_reward(int l, std::span<const float> action) const {
  if (cfg_.algo != HrlAlgo::Hits || l != cfg_.levels - 1) return 0.0;
  return -cfg_.delta_t_weight * 0.5 * (static_cast<double>(action[0]) + 1.0);
}

void HierarchyAgent::step_levels(Controller& c, std::span<const float> next_obs, bool /*env_success*/,
                                 bool env_done, bool training) {
  const Layout& L = *layout_;
  ++c.step;
  const auto f = next_obs.subspan(static_cast<size_t>(L.env.subgoal), static_cast<size_t>(L.env.subgoal_dim));
  const auto observation =
      next_obs.subspan(static_cast<size_t>(L.env.observation), static_cast<size_t>(L.env.obs_dim));
  std::copy(f.begin(), f.end(), c.f_next.begin());
  std::copy(observation.begin(), observation.end(), c.top_next.begin());
  for (size_t i = 0; i < L.partial_index.size(); ++i)
    c.part_next[i] = observation[static_cast<size_t>(L.partial_index[i])];

  // Level 0's step under its goal.
  LevelRun& r0 = c.level[0];
  r0.active = false;
  ++r0.n;
  bool achieved = false, done = false, normal_end = false;
  double reward = 0.0, dt_next = 0.0;
  if (cfg_.algo == HrlAlgo::Hac) {
    achieved = thresholds_[0].achieved(c.f_next, r0.goal);
    reward = achieved ? 0.0 : -1.0;
    done = achieved;
    normal_end = achieved || static_cast<double>(r0.n) >= cfg_.horizons[0];
  } else {  // a timed subgoal ends at the first step with elapsed >= dt, and counts only then
    const double remaining = r0.delta_t - static_cast<double>(c.step - r0.start);
    const bool time_up = remaining <= 0.0;
    achieved = time_up && thresholds_[0].achieved(c.f_next, r0.goal);
    reward = achieved ? 1.0 : 0.0;
    done = time_up;
    normal_end = time_up;
    dt_next = 2.0 * remaining / cfg_.delta_t_max - 1.0;
  }
  if (training) {
    LevelEpisode& e = r0.ep;
    append<float>(e.part, r0.part);
    append<float>(e.next_part, c.part_next);
    append<float>(e.action, r0.action);
    append<float>(e.achieved_next, c.f_next);
    e.reward.push_back(static_cast<float>(reward));
    e.done.push_back(done ? 1 : 0);
    e.dt.push_back(L.extra[0] == 1 ? r0.obs[0] : 0.0f);
    e.dt_next.push_back(static_cast<float>(dt_next));
    e.t_next.push_back(c.step);
    ++e.n;
  }
  if (!(normal_end || env_done)) return;

  // Level l's (sub)episode has ended: l stores it, its SRD takes the final error, and l + 1's action is complete.
  const int top = cfg_.levels - 1;
  bool child_achieved = achieved;
  bool normal = normal_end;  // the ended level ended by its own rule, not because the env episode ended
  for (int l = 0;; ++l) {
    LevelRun& r = c.level[static_cast<size_t>(l)];
    if (training) {
      if (l == 0)
        store_level0(c, training);
      else
        store_upper(c, l, training);
      if (l < top && cfg_.srd.mode == SrdMode::Asrd && (normal || cfg_.srd.push_truncated))
        thresholds_[static_cast<size_t>(l)].push(r.goal, c.f_next);
      if (l == 0) {
        ++hl_actions_;
        ++hl_ended_;
        hl_achieved_ += achieved ? 1 : 0;
        hl_steps_ += r.n;
        double d2 = 0.0;
        for (size_t i = 0; i < r.goal.size(); ++i) {
          const double d = static_cast<double>(r.goal[i]) - static_cast<double>(c.f_next[i]);
          d2 += d * d;
        }
        const double dist = std::sqrt(d2);
        hl_dist_sum_ += dist;
        const double u = dist / dist_unit_;
        const int bin = u < std::ldexp(1.0, -8)
                            ? 0
                            : std::min(kDistBins - 1, 9 + static_cast<int>(std::floor(std::log2(u))));
        ++hl_dist_hist_[static_cast<size_t>(bin)];
      }
    }
    r.ep.clear();
    if (l == top) {
      c.over = true;
      return;
    }
    // The parent's action is complete.
    const int p = l + 1;
    LevelRun& pr = c.level[static_cast<size_t>(p)];
    pr.active = false;
    ++pr.n;
    const std::span<const float> ach_p = p == top ? next_obs.subspan(static_cast<size_t>(L.env.achieved_goal),
                                                                     static_cast<size_t>(L.env.goal_dim))
                                                  : std::span<const float>(c.f_next);
    const bool p_achieved = own_goal_achieved(p, ach_p, pr.goal);
    const double p_reward = (p_achieved ? 0.0 : -1.0) + aux_reward(p, pr.action);
    const double p_limit =
        p == top ? static_cast<double>(cfg_.budget) : cfg_.horizons[static_cast<size_t>(p)];
    const bool p_ended = p_achieved || static_cast<double>(pr.n) >= p_limit || env_done;
    if (training) {
      const std::span<const float> next_part =
          p == top ? std::span<const float>(c.top_next) : std::span<const float>(c.part_next);
      // Testing transition: a testing action whose child failed is penalised (bootstrapped in the reference
      // code; a terminal transition in the HAC paper).
      if (pr.testing && !child_achieved) {
        float* o = std::copy(pr.goal.begin(), pr.goal.end(), row_next_.data());
        std::copy(next_part.begin(), next_part.end(), o);
        push(p, pr.obs, pr.action, cfg_.penalties[static_cast<size_t>(p - 1)],
             cfg_.bootstrap_testing ? p_achieved : true, {row_next_.data(), static_cast<size_t>(L.obs(p))});
      }
      // Hindsight action: what the child achieved, if it failed (HiTS: [convert(elapsed - u), f(s_end)], u ~ U(0,
      // 1), so that dt is re-drawn within its integer step).
      LevelEpisode& e = pr.ep;
      std::copy(pr.action.begin(), pr.action.end(), row_action_.begin());
      if (!child_achieved) {
        float* a = row_action_.data();
        if (cfg_.algo == HrlAlgo::Hits && p == top) {
          const double elapsed = static_cast<double>(c.step - c.level[static_cast<size_t>(l)].start);
          *a++ = std::clamp(static_cast<float>(2.0 * (elapsed - rng_.uniform()) / cfg_.delta_t_max - 1.0),
                            -1.0f, 1.0f);
        }
        from_box(task_.subgoal_bounds, c.f_next.data(), a);
      }
      append<float>(e.part, pr.part);
      append<float>(e.next_part, next_part);
      append<float>(e.action, {row_action_.data(), static_cast<size_t>(L.act[p])});
      append<float>(e.achieved_next, ach_p);
      e.reward.push_back(static_cast<float>(p_reward));  // the aux term of the original dt (reference code)
      e.done.push_back(p_achieved ? 1 : 0);
      ++e.n;
    }
    if (!p_ended) return;
    child_achieved = p_achieved;
    normal = p_achieved || static_cast<double>(pr.n) >= p_limit;
  }
}

// HAC level 0: the transitions as they happened, then hindsight goals f(s') of other transitions with reward
// 0 / -1 by the SRD in force. HiTS level 0: hindsight timed goals (g = f(s_i'), expiring at t_i - u), which
// pay 1 exactly at their expiry.
void HierarchyAgent::store_level0(Controller& c, bool /*training*/) {
  const Layout& L = *layout_;
  LevelRun& r = c.level[0];
  const LevelEpisode& e = r.ep;
  const LevelConfig& lc = cfg_.level[0];
  const int P = L.part[0], A = L.act[0], G = L.goal[0], X = L.extra[0];
  const auto obs_row = [&](float* out, float dt, std::span<const float> goal, std::span<const float> part) {
    if (X == 1) *out++ = dt;
    out = std::copy(goal.begin(), goal.end(), out);
    std::copy(part.begin(), part.end(), out);
  };
  const size_t width = static_cast<size_t>(L.obs(0));
  std::vector<int>& idx = hindsight_idx_;
  for (int i = 0; i < e.n; ++i) {
    const auto part = row(e.part, i, P), next_part = row(e.next_part, i, P), action = row(e.action, i, A);
    obs_row(row_obs_.data(), e.dt[static_cast<size_t>(i)], r.goal, part);
    obs_row(row_next_.data(), e.dt_next[static_cast<size_t>(i)], r.goal, next_part);
    push(0, {row_obs_.data(), width}, action, e.reward[static_cast<size_t>(i)],
         e.done[static_cast<size_t>(i)] != 0, {row_next_.data(), width});
    const auto ach_i = row(e.achieved_next, i, G);
    if (cfg_.algo == HrlAlgo::Hac) {
      hac_hindsight_indices(lc.hindsight, i, e.n, lc.n_hindsight, rng_, idx);
      for (int j : idx) {
        const auto g = row(e.achieved_next, j, G);
        const bool ach = thresholds_[0].achieved(ach_i, g);
        obs_row(row_obs_.data(), 0.0f, g, part);
        obs_row(row_next_.data(), 0.0f, g, next_part);
        push(0, {row_obs_.data(), width}, action, ach ? 0.0 : -1.0, ach, {row_next_.data(), width});
      }
    } else {
      hits_hindsight_indices(i, e.n, lc.n_hindsight, rng_, idx);
      const double t_i = static_cast<double>(e.t_next[static_cast<size_t>(i)]);
      for (int j : idx) {
        const auto g = row(e.achieved_next, j, G);
        const double t_j = static_cast<double>(e.t_next[static_cast<size_t>(j)]), u = rng_.uniform();
        const double remaining_next = t_j - t_i - u;  // the goal expires at step t_j - u
        const bool time_up = remaining_next <= 0.0;
        const bool ach = time_up && thresholds_[0].achieved(ach_i, g);
        const float conv = static_cast<float>(2.0 / cfg_.delta_t_max);
        obs_row(row_obs_.data(), static_cast<float>(conv * (remaining_next + 1.0) - 1.0), g, part);
        obs_row(row_next_.data(), static_cast<float>(conv * remaining_next - 1.0), g, next_part);
        push(0, {row_obs_.data(), width}, action, ach ? 1.0 : 0.0, time_up, {row_next_.data(), width});
      }
    }
  }
}

// A level >= 1: its hindsight-action transitions, then hindsight goals (achieved goals of other transitions of
// its episode: env goals at the top, subgoals below), reward and done recomputed, the aux term from the stored
// action.
void HierarchyAgent::store_upper(Controller& c, int l, bool /*training*/) {
  const Layout& L = *layout_;
  LevelRun& r = c.level[static_cast<size_t>(l)];
  const LevelEpisode& e = r.ep;
  const LevelConfig& lc = cfg_.level[static_cast<size_t>(l)];
  const int P = L.part[l], A = L.act[l], G = L.goal[l];
  const size_t width = static_cast<size_t>(L.obs(l));
  const auto obs_row = [&](float* out, std::span<const float> goal, std::span<const float> part) {
    out = std::copy(goal.begin(), goal.end(), out);
    std::copy(part.begin(), part.end(), out);
  };
  std::vector<int>& idx = hindsight_idx_;
  for (int i = 0; i < e.n; ++i) {
    const auto part = row(e.part, i, P), next_part = row(e.next_part, i, P), action = row(e.action, i, A);
    obs_row(row_obs_.data(), r.goal, part);
    obs_row(row_next_.data(), r.goal, next_part);
    push(l, {row_obs_.data(), width}, action, e.reward[static_cast<size_t>(i)],
         e.done[static_cast<size_t>(i)] != 0, {row_next_.data(), width});
    const auto ach_i = row(e.achieved_next, i, G);
    hac_hindsight_indices(lc.hindsight, i, e.n, lc.n_hindsight, rng_, idx);
    for (int j : idx) {
      const auto g = row(e.achieved_next, j, G);
      const bool ach = own_goal_achieved(l, ach_i, g);
      obs_row(row_obs_.data(), g, part);
      obs_row(row_next_.data(), g, next_part);
      push(l, {row_obs_.data(), width}, action, (ach ? 0.0 : -1.0) + aux_reward(l, action), ach,
           {row_next_.data(), width});
    }
  }
}

// One transition into level l's replay. Each is stored with its own next observation (terminated when done,
// else an episode end that bootstraps).
void HierarchyAgent::push(int l, std::span<const float> obs, std::span<const float> action, double reward,
                          bool done, std::span<const float> next_obs) {
  Transition t;
  t.obs = obs;
  t.action = action;
  t.reward = reward;
  t.terminated = done;
  t.truncated = !done;
  t.next_obs = next_obs;
  learners_[static_cast<size_t>(l)]->observe(t);
}

// ---- learning -------------------------------------------------------------------------------------------------

UpdateStats HierarchyAgent::update() {
  UpdateStats stats;
  if (!learn_pending_) return stats;
  learn_pending_ = false;
  for (int l = 0; l < cfg_.levels; ++l) {
    const LevelConfig& lc = cfg_.level[static_cast<size_t>(l)];
    int64_t& last = last_learn_[static_cast<size_t>(l)];
    if (last < 0) last = total_steps_ - 1;  // the reference code's first learn counts one step
    const auto n = static_cast<int64_t>(lc.updates_per_step * static_cast<double>(total_steps_ - last));
    last = total_steps_;
    SacAgent& learner = *learners_[static_cast<size_t>(l)];
    if (learner.replay_size() < lc.sac.batch_size || total_steps_ <= lc.learning_starts) continue;
    std::vector<std::pair<std::string, double>> sums;
    for (int64_t k = 0; k < n; ++k) {
      const UpdateStats s = learner.update();
      if (sums.empty()) {
        sums = s.values;
      } else {
        for (size_t i = 0; i < sums.size() && i < s.values.size(); ++i) sums[i].second += s.values[i].second;
      }
    }
    for (const auto& [key, sum] : sums)
      stats.add(fmt_key("l", static_cast<size_t>(l), key), sum / static_cast<double>(n));
  }
  // The SRD in force, per key (a curve over training in `finerl report`).
  for (size_t l = 0; l < thresholds_.size(); ++l) {
    const auto eps = thresholds_[l].per_key();
    for (size_t k = 0; k < eps.size(); ++k)
      stats.add(fmt_key("srd_l", l, task_.subgoal.keys[k].name), eps[k]);
  }
  // Level 0's (sub)episodes of the training episodes since the last report: the share that reached their
  // subgoal (HiTS: at expiry) and their mean length in env steps.
  if (hl_ended_ > 0) {
    stats.add("subgoal_success", static_cast<double>(hl_achieved_) / static_cast<double>(hl_ended_));
    stats.add("subgoal_steps", static_cast<double>(hl_steps_) / static_cast<double>(hl_ended_));
    stats.add("subgoal_dist", hl_dist_sum_ / static_cast<double>(hl_ended_));
  }
  for (int k = 0; k < kDistBins; ++k)
    stats.add(dist_bin_name(k), static_cast<double>(hl_dist_hist_[static_cast<size_t>(k)]));
  stats.add("hl_actions", static_cast<double>(hl_actions_));
  hl_ended_ = hl_achieved_ = hl_steps_ = 0;
  hl_dist_sum_ = 0.0;
  std::fill(hl_dist_hist_.begin(), hl_dist_hist_.end(), 0);
  return stats;
}

std::vector<std::vector<float>> HierarchyAgent::test_subgoals() const {
  std::vector<std::vector<float>> out;
  if (test_->over) return out;
  for (int l = cfg_.levels - 2; l >= 0; --l) out.push_back(test_->level[static_cast<size_t>(l)].goal);
  return out;
}

}  // namespace finerl::hrl
