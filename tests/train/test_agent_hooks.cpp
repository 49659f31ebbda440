// The agent hooks of goal-conditioned hierarchies (algo/agent.hpp) in the trainer and the test protocol, with
// a torch-free fake agent that ends training episodes after k steps (ended_episode) and test episodes after m
// steps (observe_test); and the episode-based test schedule (train.eval_every_episodes), resumed exactly.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "finerl/algo/random_agent.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/train/evaluate.hpp"
#include "finerl/train/trainer.hpp"
#include "test_util.hpp"

using namespace finerl;
using finerl::test::read_file;
using finerl::test::strip_wall_clock;
using finerl::test::TempDir;

namespace {

// Uniform-random actions in training, the box centre in tests (like the random agent); ends each training
// episode itself after `train_len` steps and each test episode after `test_len` steps.
class EpisodeEndingAgent final : public Agent {
 public:
  EpisodeEndingAgent(const EnvSpec& spec, int train_len, int test_len, uint64_t seed)
      : act_dim_(spec.action.dim()), train_len_(train_len), test_len_(test_len) {
    s_.explore = Rng::derive(seed, "episode-ending/explore");
  }
  std::string name() const override { return "episode-ending"; }
  UpdateSchedule schedule() const override { return {100, 10, 1}; }
  void act(std::span<const float>, bool explore, std::span<float> action) override {
    for (size_t i = 0; i < act_dim_; ++i)
      action[i] = explore ? static_cast<float>(s_.explore.uniform(-1.0, 1.0)) : 0.0f;
  }
  void on_episode_start() override {
    ++s_.starts;
    s_.step_in_episode = 0;
    s_.episode_return = 0.0;
    s_.ended = false;
  }
  void observe(const Transition& t) override {
    ++s_.step_in_episode;
    s_.episode_return += t.reward;
    s_.ended = s_.step_in_episode == train_len_;
    if (s_.ended || t.terminated || t.truncated) {
      train_lengths.push_back(s_.step_in_episode);
      train_returns.push_back(s_.episode_return);
    }
  }
  bool ended_episode() const override { return s_.ended; }
  UpdateStats update() override {
    UpdateStats st;
    st.add("step_in_episode", static_cast<double>(s_.step_in_episode));  // resume must restore it
    return st;
  }
  void on_test_episode_start() override {
    ++test_starts;
    test_step = 0;
  }
  bool observe_test(std::span<const float> next_obs, bool, bool truncated) override {
    ++test_step;
    ++observe_test_calls;
    last_test_truncated = truncated;
    last_test_obs.assign(next_obs.begin(), next_obs.end());
    return test_step >= test_len_;
  }
  std::vector<std::vector<float>> test_subgoals() const override { return {{static_cast<float>(test_step)}}; }
  void save(Archive& ar) const override {
    ar.put_rng("agent/rng/explore", s_.explore);
    ar.put("agent/starts", s_.starts);
    ar.put("agent/step_in_episode", s_.step_in_episode);
    ar.put("agent/episode_return", s_.episode_return);
    ar.put<uint8_t>("agent/ended", s_.ended ? 1 : 0);
  }
  void load(const Archive& ar) override {
    ar.get_rng("agent/rng/explore", s_.explore);
    s_.starts = ar.get<int64_t>("agent/starts");
    s_.step_in_episode = ar.get<int64_t>("agent/step_in_episode");
    s_.episode_return = ar.get<double>("agent/episode_return");
    s_.ended = ar.get<uint8_t>("agent/ended") != 0;
  }
  void save_policy(Archive& ar) const override { ar.put<uint64_t>("policy/act_dim", act_dim_); }
  void load_policy(const Archive&) override {}

  int64_t starts() const { return s_.starts; }
  // Observed from outside (not part of the checkpointed state).
  std::vector<int64_t> train_lengths;
  std::vector<double> train_returns;
  int64_t test_starts = 0, test_step = 0, observe_test_calls = 0;
  bool last_test_truncated = false;
  std::vector<float> last_test_obs;

 private:
  struct State {
    Rng explore;
    int64_t starts = 0, step_in_episode = 0;
    double episode_return = 0.0;
    bool ended = false;
  };
  size_t act_dim_;
  int train_len_, test_len_;
  State s_;
};

struct HookRun {
  std::unique_ptr<Env> env = make_env("Pendulum");  // 200-step episodes, never terminal
  std::unique_ptr<Env> eval_env = make_env("Pendulum");
  EpisodeEndingAgent agent;
  TrainerOptions opts;
  explicit HookRun(const std::string& out, int train_len = 70, int test_len = 37)
      : agent(env->spec(), train_len, test_len, 3) {
    opts.total_steps = 3000;
    opts.eval_every = 1000;
    opts.eval_episodes = 2;
    opts.checkpoint_every = 1000;
    opts.schedule = agent.schedule();
    opts.seed = 3;
    opts.out_dir = out;
    opts.progress = ProgressMode::None;
    opts.algo = "episode-ending";
    opts.env = "Pendulum";
  }
};

int csv_rows(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  int n = -1;  // the header
  while (std::getline(in, line)) ++n;
  return n;
}

}  // namespace

TEST(AgentHooks, TrainerEndsTheEpisodesTheAgentEnds) {
  HookRun r("");
  Trainer t(*r.env, *r.eval_env, r.agent, r.opts);
  ASSERT_EQ(t.run(), TrainOutcome::Finished);
  // 3000 steps = 42 episodes of 70 steps + 60: every one 70 long, so the env was reset after each (Pendulum
  // itself would have cut the third at 200 env steps).
  ASSERT_EQ(r.agent.train_lengths.size(), 42u);
  for (int64_t len : r.agent.train_lengths) EXPECT_EQ(len, 70);
  EXPECT_EQ(r.agent.starts(), 43);
  EXPECT_EQ(t.state().episodes, 42);
  EXPECT_TRUE(t.state().in_episode);
  EXPECT_EQ(t.state().episode_length, 60);
  const auto& rows = t.state().metrics.rows();
  ASSERT_EQ(rows.size(), 4u);
  size_t first = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(rows[i].env_step, 1000 * static_cast<int64_t>(i));
    EXPECT_EQ(rows[i].episodes, rows[i].env_step / 70);
    // Test episodes end after the agent's 37 steps.
    EXPECT_EQ(rows[i].eval_length_mean, 37.0);
    // The training return is the mean over the episodes the agent ended since the previous row.
    const auto last = static_cast<size_t>(rows[i].episodes);
    if (last == first) {
      EXPECT_TRUE(std::isnan(rows[i].train_return_mean));
      continue;
    }
    double sum = 0;
    for (size_t k = first; k < last; ++k) sum += r.agent.train_returns[k];
    EXPECT_DOUBLE_EQ(rows[i].train_return_mean, sum / static_cast<double>(last - first));
    first = last;
  }
  EXPECT_EQ(r.agent.test_starts, 4 * 2);
  EXPECT_EQ(r.agent.observe_test_calls, 4 * 2 * 37);
}

TEST(AgentHooks, EvaluatePolicyHonoursTheTestHooks) {
  auto env = make_env("Pendulum");
  std::vector<float> scratch;
  {
    EpisodeEndingAgent agent(env->spec(), 70, 25, 1);
    Rng seeds(9);
    const auto res = evaluate_policy(*env, agent, 3, seeds, 1.0, scratch);
    EXPECT_EQ(res.returns.size(), 3u);
    EXPECT_EQ(res.length_mean, 25.0);
    EXPECT_EQ(agent.test_starts, 3);
    EXPECT_EQ(agent.observe_test_calls, 75);
    EXPECT_FALSE(agent.last_test_truncated);
    EXPECT_EQ(agent.last_test_obs.size(), env->spec().observation.dim());
    // The same episodes cut at 25 steps by the env have the same returns.
    auto short_env = make_env("Pendulum", {.max_episode_steps = 25});
    RandomAgent flat(short_env->spec(), {}, 1);
    Rng same(9);
    const auto ref = evaluate_policy(*short_env, flat, 3, same, 1.0, scratch);
    EXPECT_EQ(res.returns, ref.returns);
  }
  {
    // An agent that would go on longer: the env's truncation still ends the episode, and observe_test sees it.
    EpisodeEndingAgent agent(env->spec(), 70, 1000, 1);
    Rng seeds(9);
    const auto res = evaluate_policy(*env, agent, 3, seeds, 1.0, scratch);
    EXPECT_EQ(res.length_mean, 200.0);
    EXPECT_EQ(agent.observe_test_calls, 600);
    EXPECT_TRUE(agent.last_test_truncated);
  }
  {
    // A flat agent keeps the defaults: whole episodes.
    RandomAgent flat(env->spec(), {}, 1);
    Rng seeds(9);
    EXPECT_EQ(evaluate_policy(*env, flat, 2, seeds, 1.0, scratch).length_mean, 200.0);
  }
}

TEST(AgentHooks, EvalEveryEpisodesTestsAfterEveryKthTrainingEpisode) {
  {
    HookRun r("");
    r.opts.eval_every_episodes = 4;  // eval_every (1000) no longer applies
    Trainer t(*r.env, *r.eval_env, r.agent, r.opts);
    ASSERT_EQ(t.run(), TrainOutcome::Finished);
    // Step 0, after episodes 4, 8, ..., 40 (env steps 280, ..., 2800), and the end (3000).
    const auto& rows = t.state().metrics.rows();
    ASSERT_EQ(rows.size(), 12u);
    EXPECT_EQ(rows.front().env_step, 0);
    for (size_t j = 1; j <= 10; ++j) {
      EXPECT_EQ(rows[j].env_step, 280 * static_cast<int64_t>(j));
      EXPECT_EQ(rows[j].episodes, 4 * static_cast<int64_t>(j));
    }
    EXPECT_EQ(rows.back().env_step, 3000);
    EXPECT_EQ(rows.back().episodes, 42);
  }
  {
    // A flat agent on Pendulum's 200-step episodes, every 2nd: steps 0, 400, ..., 2800, and 3000.
    auto env = make_env("Pendulum");
    auto eval_env = make_env("Pendulum");
    RandomAgent agent(env->spec(), {}, 1);
    TrainerOptions o;
    o.total_steps = 3000;
    o.eval_every_episodes = 2;
    o.eval_episodes = 1;
    o.progress = ProgressMode::None;
    Trainer t(*env, *eval_env, agent, o);
    t.run();
    std::vector<int64_t> steps;
    for (const auto& row : t.state().metrics.rows()) steps.push_back(row.env_step);
    EXPECT_EQ(steps, (std::vector<int64_t>{0, 400, 800, 1200, 1600, 2000, 2400, 2800, 3000}));
  }
}

// The kill-and-resume pattern of the trainer tests under the episode schedule and agent-ended episodes: the
// child dies at step 2500, after the checkpoint of step 2000 (mid-episode: 28 episodes + 40 steps) and after
// rows it wrote past it; the resumed run's metrics equal the uninterrupted run's.
TEST(AgentHooks, ResumeUnderEvalEveryEpisodesEqualsUninterruptedRun) {
  TempDir a("hooks-a"), b("hooks-b");
  std::string reference;
  {
    HookRun r(a.str());
    r.opts.eval_every_episodes = 3;
    Trainer t(*r.env, *r.eval_env, r.agent, r.opts);
    ASSERT_EQ(t.run(), TrainOutcome::Finished);
    reference = strip_wall_clock(read_file(a.path / "metrics.csv"));
  }
  EXPECT_EQ(csv_rows(reference), 1 + 14 + 1);  // step 0, episodes 3, 6, ..., 42 (2940), the end
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    setenv("FINERL_ABORT_AT_STEP", "2500", 1);
    HookRun r(b.str());
    r.opts.eval_every_episodes = 3;
    Trainer t(*r.env, *r.eval_env, r.agent, r.opts);
    t.run();
    std::_Exit(0);  // not reached
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 137);
  HookRun r(b.str());
  r.opts.eval_every_episodes = 3;
  Trainer t(*r.env, *r.eval_env, r.agent, r.opts);
  t.load_checkpoint(b.str() + "/checkpoints/latest.ckpt");
  EXPECT_EQ(t.state().env_step, 2000);
  EXPECT_EQ(t.state().episodes, 28);
  EXPECT_EQ(t.state().episode_length, 40);
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  EXPECT_EQ(strip_wall_clock(read_file(b.path / "metrics.csv")), reference);
}

TEST(AgentHooks, EvalEveryEpisodesConfigKey) {
  auto env = make_env("Pendulum");
  Config c;
  EXPECT_EQ(TrainerOptions::from(c, env->spec(), {}).eval_every_episodes, 0);
  EXPECT_EQ(c.raw("train.eval_every_episodes"), "0");
  c.set("train.eval_every_episodes", "10");
  EXPECT_EQ(TrainerOptions::from(c, env->spec(), {}).eval_every_episodes, 10);
  c.set("train.eval_every_episodes", "-1");
  EXPECT_THROW(TrainerOptions::from(c, env->spec(), {}), ConfigError);
}
