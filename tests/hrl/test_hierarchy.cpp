// HAC and HiTS (hrl/hierarchy.hpp): the control loop's episode structure, replay contents, the SRD hook, test
// episodes, exact resume and bad input. Small networks and few updates: these check machinery, not learning
// (docs/results-hrl.md has the learning runs).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <map>

#include "finerl/algo/registry.hpp"
#include "finerl/algo/sac_agent.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/hrl/hierarchy.hpp"
#include "finerl/train/trainer.hpp"
#include "train/test_util.hpp"

namespace finerl {
namespace {

using hrl::HierarchyAgent;

struct Setup {
  std::unique_ptr<Env> env, eval_env;
  Config cfg;
  std::unique_ptr<Agent> agent;
  HierarchyAgent& hier() { return dynamic_cast<HierarchyAgent&>(*agent); }
};

Setup make(const std::string& algo, const std::string& env, const std::vector<std::string>& sets,
           uint64_t seed = 1) {
  Setup s;
  s.cfg.set("train.steps", "3000");
  for (const auto& a : sets) s.cfg.set_assignment(a);
  EnvOptions eo;
  eo.goal_view = GoalView::Hierarchy;
  s.env = make_env(env, eo);
  s.eval_env = make_env(env, eo);
  s.agent = make_agent(algo, AgentContext{s.env->spec(), s.cfg, seed});
  return s;
}

struct EpisodeResult {
  int steps = 0;
  bool env_done = false, agent_ended = false;
  std::map<std::string, double> stats;
};

// One training episode as the Trainer runs it (act, step, observe, update).
EpisodeResult train_episode(Setup& s, uint64_t seed) {
  EpisodeResult r;
  std::vector<float> obs(s.env->spec().observation.dim()), action(s.env->spec().action.dim());
  auto first = s.env->reset(seed);
  std::copy(first.begin(), first.end(), obs.begin());
  s.agent->on_episode_start();
  while (true) {
    s.agent->act(obs, true, action);
    const StepResult st = s.env->step(action);
    Transition t{obs, action, st.reward, st.terminated, st.truncated, st.obs};
    std::vector<float> next(st.obs.begin(), st.obs.end());
    t.next_obs = next;
    s.agent->observe(t);
    ++r.steps;
    for (const auto& [k, v] : s.agent->update().values) r.stats[k] = v;
    r.env_done = st.terminated || st.truncated;
    r.agent_ended = s.agent->ended_episode();
    if (r.env_done || r.agent_ended) break;
    obs = next;
  }
  return r;
}

// sum over idx < n of min(n_hg, n - idx - 1): HAC's "future" hindsight goals of an n-transition episode.
int64_t future_goals(int64_t n, int64_t n_hg) {
  int64_t s = 0;
  for (int64_t i = 0; i < n; ++i) s += std::min(n_hg, n - i - 1);
  return s;
}

const std::vector<std::string> kSmall = {"hac.level0.hidden=[8, 8]",     "hac.level1.hidden=[8, 8]",
                                         "hac.level0.batch_size=16",     "hac.level1.batch_size=16",
                                         "hac.level0.n_hindsight=3",     "hac.level1.n_hindsight=3",
                                         "hac.level1.testing_fraction=0"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(Hierarchy, HacLowerLevelRunsHStepsWhenSubgoalsAreNeverReached) {
  // eps -> 0: no subgoal is reached, so every level-0 episode lasts H = 100 steps, and 10 of them fill the
  // PendulumHAC episode of 1000 steps; no learning (updates_per_step 0) so only the data is checked.
  auto s = make("hac", "PendulumHAC",
                with(kSmall, {"hac.budget=10", "srd.multiplier=1e-9", "hac.level0.updates_per_step=0",
                              "hac.level1.updates_per_step=0"}));
  const auto r = train_episode(s, 3);
  EXPECT_EQ(r.steps, 1000);
  EXPECT_TRUE(r.env_done);
  EXPECT_DOUBLE_EQ(r.stats.at("subgoal_success"), 0.0);
  EXPECT_DOUBLE_EQ(r.stats.at("subgoal_steps"), 100.0);
  // Level 0: each of the 10 episodes stores its 100 transitions and their "future" hindsight goals.
  EXPECT_EQ(s.hier().learner(0).replay_size(), 10 * (100 + future_goals(100, 3)));
  // The top: 10 hindsight-action transitions (no testing actions) and their hindsight goals.
  EXPECT_EQ(s.hier().learner(1).replay_size(), 10 + future_goals(10, 3));
}

TEST(Hierarchy, HacEndsTheEpisodeWhenTheTopHasSpentItsBudget) {
  // eps huge: every subgoal is reached at its first step, so the top's 5 actions take 5 env steps and the
  // hierarchy ends the episode itself (the env has not ended).
  auto s = make("hac", "PendulumHAC", with(kSmall, {"hac.budget=5", "srd.multiplier=1e9"}));
  const auto r = train_episode(s, 3);
  EXPECT_EQ(r.steps, 5);
  EXPECT_FALSE(r.env_done);
  EXPECT_TRUE(r.agent_ended);
  EXPECT_DOUBLE_EQ(r.stats.at("subgoal_success"), 1.0);
  EXPECT_DOUBLE_EQ(r.stats.at("subgoal_steps"), 1.0);
  // A truncated last subgoal: budget 27 with H = 1000 / 27 = 37.04 gives 26 subgoals of 38 steps, then the env
  // ends the 27th after 12 steps.
  auto t = make("hac", "PendulumHAC", with(kSmall, {"hac.budget=27", "srd.multiplier=1e-9"}));
  const auto rt = train_episode(t, 3);
  EXPECT_EQ(rt.steps, 1000);
  EXPECT_NEAR(rt.stats.at("subgoal_steps"), 1000.0 / 27.0, 1e-9);
  EXPECT_EQ(t.hier().learner(1).replay_size(), 27 + future_goals(27, 3));
}

TEST(Hierarchy, HitsTimedSubgoalsLastCeilDeltaTSteps) {
  const std::vector<std::string> small = {"hits.level0.hidden=[8, 8]",      "hits.level1.hidden=[8, 8]",
                                          "hits.level0.batch_size=16",      "hits.level1.batch_size=16",
                                          "hits.level1.testing_fraction=0", "hits.budget=5"};
  // dt_max = 1: every timed subgoal lasts max(1, ceil(dt)) = 1 step.
  auto s = make("hits", "PendulumHAC", with(small, {"hits.delta_t_max=1"}));
  const auto r = train_episode(s, 5);
  EXPECT_EQ(r.steps, 5);
  EXPECT_TRUE(r.agent_ended);
  EXPECT_DOUBLE_EQ(r.stats.at("subgoal_steps"), 1.0);
  // dt_max = 10: between 1 and 10 steps each, 5 of them.
  auto t = make("hits", "PendulumHAC", with(small, {"hits.delta_t_max=10", "srd.multiplier=1e9"}));
  const auto rt = train_episode(t, 5);
  EXPECT_GE(rt.steps, 5);
  EXPECT_LE(rt.steps, 50);
  EXPECT_TRUE(rt.agent_ended);
  EXPECT_NEAR(rt.stats.at("subgoal_steps"), rt.steps / 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(rt.stats.at("subgoal_success"), 1.0);  // eps huge: reached at every expiry
}

TEST(Hierarchy, AsrdAdaptsAfterNTrainingPushesAndTestEpisodesPushNothing) {
  auto s = make("hac", "PendulumHAC",
                with(kSmall, {"hac.budget=10", "srd.mode=asrd", "srd.window=15", "srd.q=0.5",
                              "hac.level0.updates_per_step=0", "hac.level1.updates_per_step=0"}));
  auto& h = s.hier();
  const std::vector<double> eps0(h.threshold(0).per_key().begin(), h.threshold(0).per_key().end());
  train_episode(s, 1);  // 10 HL actions: fewer than N, eps0 still in force
  EXPECT_EQ(h.threshold(0).fifo_size(), 10);
  EXPECT_EQ(std::vector<double>(h.threshold(0).per_key().begin(), h.threshold(0).per_key().end()), eps0);
  // Test episodes: deterministic, nothing stored, nothing pushed.
  const int64_t before = h.learner(0).replay_size(), pushes = h.threshold(0).pushes();
  std::vector<float> obs(s.eval_env->spec().observation.dim()), action(s.eval_env->spec().action.dim());
  for (int e = 0; e < 2; ++e) {
    auto first = s.eval_env->reset(100 + e);
    std::copy(first.begin(), first.end(), obs.begin());
    h.on_test_episode_start();
    int steps = 0;
    while (true) {
      h.act(obs, false, action);
      const StepResult st = s.eval_env->step(action);
      std::copy(st.obs.begin(), st.obs.end(), obs.begin());
      ++steps;
      if (h.observe_test(obs, st.terminated, st.truncated)) break;
      if (steps == 1) {
        EXPECT_EQ(h.test_subgoals().size(), 1u);
      }
    }
    EXPECT_EQ(steps, 1000);
  }
  EXPECT_EQ(h.learner(0).replay_size(), before);
  EXPECT_EQ(h.threshold(0).pushes(), pushes);
  train_episode(s, 2);  // 20 pushes > N = 15: eps is now the median of the last 15 errors
  EXPECT_EQ(h.threshold(0).fifo_size(), 15);
  EXPECT_NE(std::vector<double>(h.threshold(0).per_key().begin(), h.threshold(0).per_key().end()), eps0);
}

TEST(Hierarchy, AsrdEvaluatesTheEndedActionWithTheOldThresholdThenPushes) {
  // eps0 huge: the first HL action is achieved at its first step. Had the error been pushed before the
  // evaluation, the threshold would be that action's own error |d| (N = 1, median = |d|), and the strict test
  // |d| < |d| would fail: the action would not have ended. After it, eps = |d_1| applies to the next action.
  auto s =
      make("hac", "PendulumHAC",
           with(kSmall, {"hac.budget=10", "srd.mode=asrd", "srd.window=1", "srd.q=0.5", "srd.multiplier=1e9",
                         "hac.level0.updates_per_step=0", "hac.level1.updates_per_step=0"}));
  auto& h = s.hier();
  std::vector<float> obs(s.env->spec().observation.dim()), action(s.env->spec().action.dim());
  auto first = s.env->reset(9);
  std::copy(first.begin(), first.end(), obs.begin());
  h.on_episode_start();
  h.act(obs, true, action);
  const StepResult st = s.env->step(action);
  std::vector<float> next(st.obs.begin(), st.obs.end());
  h.observe(Transition{obs, action, st.reward, st.terminated, st.truncated, next});
  EXPECT_EQ(h.threshold(0).pushes(), 1);  // the HL action ended at its first step: achieved under eps0
  for (double e : h.threshold(0).per_key()) EXPECT_LT(e, 1e3);  // now |d_1| per key, not eps0 (~1e8)
}

// The level-0 hindsight transitions of an ended HL action are labelled (reward, done) with the SRD in force
// while it ran, before its error is pushed. Two agents with the same seed and no learning differ only in the
// FIFO length N: with N = 1 the push after the first HL action replaces the tiny eps0 by that action's |error|,
// with N = 10^4 eps0 stays. After the first HL action (H = 100 steps, never reached under eps0) both must have
// stored exactly the same level-0 data; after the next one they must not (the new eps labels it), which shows
// that the setting sees the threshold. Labelling after the push makes the first comparison fail. HAC only: a
// HiTS hindsight goal counts only at its expiry, which for j > i lies after s'_i (t_j - t_i - u > 0), so the only
// goal it can reach is its own f(s'_i), at distance 0, under any threshold.
TEST(Hierarchy, AsrdLabelsTheEndedActionsHindsightGoalsWithTheThresholdBeforeThePush) {
  const auto base = with(kSmall, {"hac.budget=10", "srd.mode=asrd", "srd.q=0.5", "srd.multiplier=1e-9",
                                  "hac.level0.updates_per_step=0", "hac.level1.updates_per_step=0"});
  auto fresh = make("hac", "PendulumHAC", with(base, {"srd.window=1"}));
  auto kept = make("hac", "PendulumHAC", with(base, {"srd.window=10000"}));
  const auto level0 = [](auto& s) {  // level 0's replay (its optimisers' blobs are not byte-stable)
    Archive a;
    s.hier().learner(0).save(a);
    std::string bytes;
    for (const auto& k : a.keys())
      if (k.starts_with("agent/replay/")) bytes += k + "=" + a.get_bytes(k) + ";";
    return bytes;
  };
  // Steps both agents in lockstep (the same env seed and actions: nothing learns) until each has pushed
  // `pushes` errors.
  std::vector<float> obs_f(fresh.env->spec().observation.dim()), obs_k(obs_f.size()),
      act_f(fresh.env->spec().action.dim()), act_k(act_f.size());
  auto first_f = fresh.env->reset(4), first_k = kept.env->reset(4);
  std::copy(first_f.begin(), first_f.end(), obs_f.begin());
  std::copy(first_k.begin(), first_k.end(), obs_k.begin());
  fresh.agent->on_episode_start();
  kept.agent->on_episode_start();
  const auto step_until = [&](auto& s, std::vector<float>& obs, std::vector<float>& act, int64_t pushes) {
    while (s.hier().threshold(0).pushes() < pushes) {
      s.agent->act(obs, true, act);
      const StepResult st = s.env->step(act);
      std::vector<float> next(st.obs.begin(), st.obs.end());
      s.agent->observe(Transition{obs, act, st.reward, st.terminated, st.truncated, next});
      ASSERT_FALSE(st.terminated || st.truncated || s.agent->ended_episode());
      obs = next;
    }
  };
  step_until(fresh, obs_f, act_f, 1);
  step_until(kept, obs_k, act_k, 1);
  ASSERT_GT(fresh.hier().learner(0).replay_size(), 100);  // H = 100 steps and their hindsight goals
  EXPECT_NE(std::vector<double>(fresh.hier().threshold(0).per_key().begin(),
                                fresh.hier().threshold(0).per_key().end()),
            std::vector<double>(kept.hier().threshold(0).per_key().begin(),
                                kept.hier().threshold(0).per_key().end()));
  EXPECT_TRUE(level0(fresh) == level0(kept)) << "the first action's level-0 data differ";
  step_until(fresh, obs_f, act_f, 2);
  step_until(kept, obs_k, act_k, 2);
  EXPECT_FALSE(level0(fresh) == level0(kept)) << "the second action's level-0 data are the same";
}

TEST(Hierarchy, ThreeLevelHacRuns) {
  auto s = make("hac", "PendulumHAC",
                {"hac.levels=3", "hac.budget=10", "hac.horizon=[10, 10]", "srd.multiplier=1e-9",
                 "hac.level0.hidden=[8]", "hac.level1.hidden=[8]", "hac.level2.hidden=[8]",
                 "hac.level0.batch_size=16", "hac.level1.batch_size=16", "hac.level2.batch_size=16"});
  const auto r = train_episode(s, 1);
  EXPECT_EQ(r.steps, 1000);  // 10 x 10 x 10
  EXPECT_EQ(s.hier().learner(0).replay_size(), 100 * (10 + future_goals(10, 3)));
  EXPECT_GT(s.hier().learner(1).replay_size(), 100);  // 100 actions plus testing and hindsight transitions
  EXPECT_GE(s.hier().learner(2).replay_size(), 10 + future_goals(10, 3));
  EXPECT_TRUE(std::isfinite(r.stats.at("l0_critic_loss")));
  EXPECT_TRUE(std::isfinite(r.stats.at("l2_actor_loss")));
}

// The Trainer with a checkpoint mid-episode: a run killed between checkpoints and resumed writes the metrics of
// the uninterrupted run (every level's replay, the SRD FIFO, the controller mid-episode, the random streams).
std::string run_trainer(const std::string& algo, const std::string& dir, const std::vector<std::string>& sets,
                        bool resume) {
  auto s = make(algo, "PendulumHAC", sets, 4);
  TrainerOptions o = TrainerOptions::from(s.cfg, s.env->spec(), s.agent->schedule());
  o.total_steps = 3000;
  o.eval_every = 1000;
  o.eval_episodes = 1;
  o.checkpoint_every = 1000;
  o.seed = 4;
  o.out_dir = dir;
  o.progress = ProgressMode::None;
  o.algo = algo;
  o.env = "PendulumHAC";
  Trainer t(*s.env, *s.eval_env, *s.agent, o);
  if (resume) t.load_checkpoint(dir + "/checkpoints/latest.ckpt");
  t.run();
  return test::strip_wall_clock(test::read_file(dir + "/metrics.csv"));
}

void expect_exact_resume(const std::string& algo, const std::vector<std::string>& sets) {
  test::TempDir a("hrl-" + algo + "-a"), b("hrl-" + algo + "-b");
  const auto reference = run_trainer(algo, a.str(), sets, false);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // dies abruptly at step 2500, after the checkpoint of step 2000 (mid-episode)
    setenv("FINERL_ABORT_AT_STEP", "2500", 1);
    run_trainer(algo, b.str(), sets, false);
    std::_Exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 137);
  EXPECT_EQ(run_trainer(algo, b.str(), sets, true), reference);
  EXPECT_NE(reference.find("subgoal_success"), std::string::npos);
}

TEST(Hierarchy, HacResumesExactly) {
  // Episodes of 3 x 150 = 450 steps, so the checkpoint at step 2000 falls inside one.
  expect_exact_resume("hac",
                      with(kSmall, {"hac.budget=3", "hac.horizon=[150]", "srd.mode=asrd", "srd.window=4",
                                    "hac.level1.testing_fraction=0.5", "hac.level0.updates_per_step=0.1",
                                    "hac.level1.updates_per_step=0.1"}));
}

TEST(Hierarchy, HitsResumesExactly) {
  expect_exact_resume(
      "hits", {"hits.level0.hidden=[8, 8]", "hits.level1.hidden=[8, 8]", "hits.level0.batch_size=16",
               "hits.level1.batch_size=16", "hits.budget=7", "hits.delta_t_max=60", "hits.delta_t_weight=1",
               "srd.mode=asrd", "srd.window=4", "hits.level0.updates_per_step=0.1",
               "hits.level1.updates_per_step=0.1"});
}

template <class E>
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Hierarchy, BadInputGetsAClearError) {
  // Not a goal task.
  EXPECT_NE(error_of<UsageError>([] {
              Config c;
              auto env = make_env("Pendulum");
              make_agent("hac", AgentContext{env->spec(), c, 0});
            }).find("goal task"),
            std::string::npos);
  // The flat view of a goal task.
  EXPECT_NE(error_of<UsageError>([] {
              Config c;
              auto env = make_env("Drawbridge");
              make_agent("hits", AgentContext{env->spec(), c, 0});
            }).find("env.goal_view"),
            std::string::npos);
  auto config_error = [](const std::vector<std::string>& sets) {
    return error_of<ConfigError>([&] { make("hac", "Drawbridge", sets); });
  };
  EXPECT_NE(config_error({"srd.q=1.5"}).find("srd.q"), std::string::npos);
  EXPECT_NE(config_error({"srd.window=0"}).find("srd.window"), std::string::npos);
  EXPECT_NE(config_error({"srd.multiplier=-1"}).find("srd.multiplier"), std::string::npos);
  EXPECT_NE(config_error({"hac.horizon=[10, 10]"}).find("hac.horizon"), std::string::npos);
  EXPECT_NE(config_error({"hac.level0.hindsight=past"}).find("hac.level0.hindsight"), std::string::npos);
  EXPECT_NE(error_of<ConfigError>([] { make("hits", "Drawbridge", {"hits.levels=3"}); }).find("hits.levels"),
            std::string::npos);
}

}  // namespace
}  // namespace finerl
namespace finerl {
namespace {
TEST(Hierarchy, ALoadedCheckpointActsLikeTheOriginal) {
  const auto sets = with(kSmall, {"hac.budget=3", "hac.horizon=[150]", "srd.mode=asrd", "srd.window=4"});
  auto a = make("hac", "PendulumHAC", sets, 4);
  train_episode(a, 1);
  train_episode(a, 2);
  Archive ar;
  a.agent->save(ar);
  auto b = make("hac", "PendulumHAC", sets, 4);
  b.agent->load(ar);
  std::vector<float> obs(a.eval_env->spec().observation.dim()), x(1), y(1);
  auto first = a.eval_env->reset(7);
  std::copy(first.begin(), first.end(), obs.begin());
  a.agent->on_test_episode_start();
  b.agent->on_test_episode_start();
  for (int k = 0; k < 450; ++k) {
    a.agent->act(obs, false, x);
    b.agent->act(obs, false, y);
    ASSERT_EQ(x[0], y[0]) << k;
    const StepResult st = a.eval_env->step(x);
    std::copy(st.obs.begin(), st.obs.end(), obs.begin());
    const bool ea = a.agent->observe_test(obs, st.terminated, st.truncated);
    const bool eb = b.agent->observe_test(obs, st.terminated, st.truncated);
    ASSERT_EQ(ea, eb);
    if (ea) break;
  }
}
}  // namespace
}  // namespace finerl
