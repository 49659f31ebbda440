// Trainer end to end with the random agent on Pendulum: run folder, schedules, determinism, exact resume
// after SIGINT and after an abrupt kill between checkpoints, mismatched / truncated checkpoints, evaluation
// isolation.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>

#include "finerl/algo/random_agent.hpp"
#include "finerl/core/error.hpp"
#include "finerl/train/trainer.hpp"
#include "test_util.hpp"

using namespace finerl;
using finerl::test::read_file;
using finerl::test::strip_wall_clock;
using finerl::test::TempDir;

namespace {

// Wraps the random agent; raises SIGINT inside its n-th update (as a user pressing Ctrl-C would, mid-run).
class InterruptingAgent final : public Agent {
 public:
  InterruptingAgent(Agent& inner, int64_t interrupt_at_update) : inner_(inner), at_(interrupt_at_update) {}
  std::string name() const override { return inner_.name(); }
  UpdateSchedule schedule() const override { return inner_.schedule(); }
  void act(std::span<const float> o, bool e, std::span<float> a) override { inner_.act(o, e, a); }
  void observe(const Transition& t) override { inner_.observe(t); }
  void on_episode_start() override { inner_.on_episode_start(); }
  UpdateStats update() override {
    if (++count_ == at_) std::raise(SIGINT);
    return inner_.update();
  }
  void save(Archive& ar) const override { inner_.save(ar); }
  void load(const Archive& ar) override { inner_.load(ar); }
  void save_policy(Archive& ar) const override { inner_.save_policy(ar); }
  void load_policy(const Archive& ar) override { inner_.load_policy(ar); }

 private:
  Agent& inner_;
  int64_t at_, count_ = 0;
};

struct RunSetup {
  std::unique_ptr<Env> env = make_env("Pendulum");
  std::unique_ptr<Env> eval_env = make_env("Pendulum");
  RandomAgent agent;
  TrainerOptions opts;
  explicit RunSetup(const std::string& out, uint64_t seed = 7, int64_t steps = 3000)
      : agent(env->spec(), RandomAgentConfig{.learning_starts = 500, .update_every = 4}, seed) {
    opts.total_steps = steps;
    opts.eval_every = 1000;
    opts.eval_episodes = 2;
    opts.checkpoint_every = 1000;
    opts.schedule = agent.schedule();
    opts.seed = seed;
    opts.out_dir = out;
    opts.progress = ProgressMode::None;
    opts.algo = "random";
    opts.env = "Pendulum";
  }
};

std::string run_to_end(const std::string& dir, uint64_t seed = 7, int64_t steps = 3000) {
  RunSetup s(dir, seed, steps);
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  return read_file(std::filesystem::path(dir) / "metrics.csv");
}

}  // namespace

TEST(Trainer, WritesTheRunFolder) {
  TempDir d("folder");
  const std::string csv = run_to_end(d.str());
  namespace fs = std::filesystem;
  for (const char* f : {"metrics.csv", "metrics.jsonl", "log.txt", "status.json", "checkpoints/latest.ckpt",
                        "checkpoints/best.ckpt"})
    EXPECT_TRUE(fs::exists(d.path / f)) << f;
  EXPECT_FALSE(fs::exists(d.path / "checkpoints/latest.ckpt.tmp"));
  EXPECT_NE(read_file(d.path / "status.json").find("\"finished\""), std::string::npos);
  // Rows at 0, 1000, 2000, 3000; a random policy on Pendulum scores far below -500 per 200-step episode.
  int rows = 0;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("env_step,physical_time,episodes,updates,eval_return_mean", 0), 0u);
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 4);
  RunSetup s(d.str());
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  t.load_checkpoint(d.str() + "/checkpoints/latest.ckpt");
  const auto& last = t.state().metrics.rows().back();
  EXPECT_EQ(last.env_step, 3000);
  EXPECT_EQ(last.episodes, 15);  // 3000 steps / 200-step episodes
  EXPECT_NEAR(last.physical_time, 150.0, 1e-9);
  // updates at steps 500, 504, ..., 3000 = (3000 - 500) / 4 + 1
  EXPECT_EQ(last.updates, 626);
  EXPECT_LT(last.eval_return_mean, -100.0);
  EXPECT_GT(last.action_smoothness, -1e-12);
}

TEST(Trainer, SameSeedGivesByteIdenticalMetrics) {
  TempDir a("det-a"), b("det-b"), c("det-c");
  const auto ma = strip_wall_clock(run_to_end(a.str(), 11));
  const auto mb = strip_wall_clock(run_to_end(b.str(), 11));
  const auto mc = strip_wall_clock(run_to_end(c.str(), 12));
  EXPECT_EQ(ma, mb);
  EXPECT_NE(ma, mc);
}

TEST(Trainer, ResumeAfterSigintEqualsUninterruptedRun) {
  TempDir a("sig-a"), b("sig-b");
  const auto reference = strip_wall_clock(run_to_end(a.str()));
  {
    RunSetup s(b.str());
    InterruptingAgent agent(s.agent, 300);  // update 300 happens at env step 500 + 299 * 4 = 1696
    Trainer t(*s.env, *s.eval_env, agent, s.opts);
    install_signal_handlers();
    EXPECT_EQ(t.run(), TrainOutcome::Interrupted);
    clear_stop_request();
    EXPECT_EQ(t.state().env_step, 1696);
    EXPECT_NE(read_file(b.path / "status.json").find("\"interrupted\""), std::string::npos);
  }
  RunSetup s(b.str());
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  t.load_checkpoint(b.str() + "/checkpoints/latest.ckpt");
  EXPECT_EQ(t.state().env_step, 1696);
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  EXPECT_EQ(strip_wall_clock(read_file(b.path / "metrics.csv")), reference);
}

TEST(Trainer, ResumeAfterKillBetweenCheckpointsEqualsUninterruptedRun) {
  TempDir a("kill-a"), b("kill-b");
  const auto reference = strip_wall_clock(run_to_end(a.str()));
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // child: dies abruptly at step 2500, after the row/checkpoint of step 2000
    setenv("FINERL_ABORT_AT_STEP", "2500", 1);
    RunSetup s(b.str());
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    t.run();
    std::_Exit(0);  // not reached
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 137);
  RunSetup s(b.str());
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  t.load_checkpoint(b.str() + "/checkpoints/latest.ckpt");
  EXPECT_EQ(t.state().env_step, 2000);
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  EXPECT_EQ(strip_wall_clock(read_file(b.path / "metrics.csv")), reference);
}

TEST(Trainer, RejectsCheckpointsOfAnotherAlgorithmOrEnvAndTruncatedFiles) {
  TempDir d("mismatch");
  run_to_end(d.str(), 7, 1000);
  const std::string ck = d.str() + "/checkpoints/latest.ckpt";
  {
    RunSetup s(d.str());
    s.opts.algo = "sac";
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    try {
      t.load_checkpoint(ck);
      FAIL() << "expected CheckpointError";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("'random'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("'sac'"), std::string::npos) << e.what();
    }
  }
  {
    RunSetup s(d.str());
    s.opts.env = "Hopper";
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    EXPECT_THROW(t.load_checkpoint(ck), CheckpointError);
  }
  {
    const std::string bytes = read_file(ck);
    const std::string cut = d.str() + "/cut.ckpt";
    write_file_atomic(cut, std::string_view(bytes).substr(0, bytes.size() / 2));
    RunSetup s(d.str());
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    try {
      t.load_checkpoint(cut);
      FAIL() << "expected CheckpointError";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
    EXPECT_THROW(t.load_checkpoint(d.str() + "/checkpoints/best.ckpt"), CheckpointError);  // a policy file
  }
}

TEST(Trainer, EvaluationNeverDisturbsTraining) {
  TempDir a("eval-on"), b("eval-off");
  RunSetup on(a.str());
  RunSetup off(b.str());
  off.opts.evaluate = false;
  Trainer ta(*on.env, *on.eval_env, on.agent, on.opts);
  Trainer tb(*off.env, *off.eval_env, off.agent, off.opts);
  ta.run();
  tb.run();
  const auto& ra = ta.state().metrics.rows();
  const auto& rb = tb.state().metrics.rows();
  ASSERT_EQ(ra.size(), rb.size());
  for (size_t i = 0; i < ra.size(); ++i) {
    EXPECT_EQ(ra[i].episodes, rb[i].episodes);
    EXPECT_EQ(ra[i].updates, rb[i].updates);
    if (!std::isnan(ra[i].train_return_mean)) {
      EXPECT_EQ(ra[i].train_return_mean, rb[i].train_return_mean);
    }
    EXPECT_TRUE(std::isnan(rb[i].eval_return_mean));
  }
}

namespace {
// Returns a NaN observation at its third step.
class NanEnv final : public Env {
 public:
  NanEnv() { spec_ = EnvSpec{"NanEnv", Box::uniform(2, -1, 1), Box::uniform(1, -1, 1), 0.1, 10, 1}; }
  const EnvSpec& spec() const override { return spec_; }
  std::span<const float> reset(uint64_t) override {
    t_ = 0;
    obs_ = {0.f, 0.f};
    return obs_;
  }
  StepResult step(std::span<const float>) override {
    ++t_;
    if (t_ == 3) obs_[1] = std::nanf("");
    return {obs_, 0.0, false, t_ >= 10};
  }
  std::vector<double> get_state() const override { return {static_cast<double>(t_)}; }
  void set_state(std::span<const double> s) override { t_ = static_cast<int>(s[0]); }

 private:
  EnvSpec spec_;
  std::vector<float> obs_;
  int t_ = 0;
};
}  // namespace

TEST(Trainer, NonFiniteObservationIsAClearError) {
  NanEnv env, eval_env;
  RandomAgent agent(env.spec(), {}, 1);
  TrainerOptions o;
  o.total_steps = 100;
  o.evaluate = false;
  o.progress = ProgressMode::None;
  Trainer t(env, eval_env, agent, o);
  try {
    t.run();
    FAIL();
  } catch (const EnvError& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite observation at env step 3 (obs[1] = nan)"),
              std::string::npos)
        << e.what();
  }
}
