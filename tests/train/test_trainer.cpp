// Trainer end to end with the random agent on Pendulum: run folder, schedules, determinism, exact resume
// after SIGINT and after an abrupt kill between checkpoints, mismatched / truncated checkpoints, evaluation
// isolation.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "finerl/algo/random_agent.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"
#include "finerl/train/evaluate.hpp"
#include "finerl/train/trainer.hpp"
#include "test_util.hpp"

using namespace finerl;
using finerl::test::read_file;
using finerl::test::strip_wall_clock;
using finerl::test::TempDir;

namespace {

// Wraps the random agent; raises a signal inside its n-th update (as a user pressing Ctrl-C would, mid-run, or
// Slurm signalling a job before its time limit).
class InterruptingAgent final : public Agent {
 public:
  InterruptingAgent(Agent& inner, int64_t interrupt_at_update, int sig = SIGINT)
      : inner_(inner), at_(interrupt_at_update), sig_(sig) {}
  std::string name() const override { return inner_.name(); }
  UpdateSchedule schedule() const override { return inner_.schedule(); }
  void act(std::span<const float> o, bool e, std::span<float> a) override { inner_.act(o, e, a); }
  void observe(const Transition& t) override { inner_.observe(t); }
  void on_episode_start() override { inner_.on_episode_start(); }
  UpdateStats update() override {
    if (++count_ == at_) std::raise(sig_);
    return inner_.update();
  }
  void save(Archive& ar) const override { inner_.save(ar); }
  void load(const Archive& ar) override { inner_.load(ar); }
  void save_policy(Archive& ar) const override { inner_.save_policy(ar); }
  void load_policy(const Archive& ar) override { inner_.load_policy(ar); }

 private:
  Agent& inner_;
  int64_t at_, count_ = 0;
  int sig_;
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
  // status.json keeps the run's cost: wall and CPU time, summed over its sessions.
  const auto cost = [&] {
    const auto j = nlohmann::json::parse(read_file(b.path / "status.json"));
    EXPECT_TRUE(j["wall_time_s"].is_number() && j["cpu_time_s"].is_number()) << j.dump();
    return std::pair{j.value("wall_time_s", -1.0), j.value("cpu_time_s", -1.0)};
  };
  const auto [wall1, cpu1] = cost();
  EXPECT_GT(wall1, 0.0);
  EXPECT_GT(cpu1, 0.0);
  RunSetup s(b.str());
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  t.load_checkpoint(b.str() + "/checkpoints/latest.ckpt");
  EXPECT_EQ(t.state().env_step, 1696);
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  EXPECT_EQ(strip_wall_clock(read_file(b.path / "metrics.csv")), reference);
  const auto [wall2, cpu2] = cost();
  EXPECT_GT(wall2, wall1);
  EXPECT_GT(cpu2, cpu1);
}

// SIGTERM (kill, scancel, a preemption, the time limit) and SIGUSR1 (what a Slurm batch script asks for ahead of
// the time limit) stop the run like Ctrl-C: the step finishes, a checkpoint of that step is written between two
// checkpoint_every checkpoints, status.json names the signal, and the resumed run writes the same metrics.
TEST(Trainer, ResumeAfterSigtermOrSigusr1EqualsUninterruptedRun) {
  TempDir a("term-a");
  const auto reference = strip_wall_clock(run_to_end(a.str()));
  for (const int sig : {SIGTERM, SIGUSR1}) {
    TempDir b("term-b-" + std::to_string(sig));
    {
      RunSetup s(b.str());
      InterruptingAgent agent(s.agent, 400, sig);  // update 400 at env step 500 + 399 * 4 = 2096
      Trainer t(*s.env, *s.eval_env, agent, s.opts);
      install_signal_handlers();
      EXPECT_EQ(t.run(), TrainOutcome::Interrupted);
      EXPECT_EQ(stop_signal(), sig);
      clear_stop_request();
      EXPECT_FALSE(stop_requested());
      EXPECT_EQ(t.state().env_step, 2096);
      const auto status = nlohmann::json::parse(read_file(b.path / "status.json"));
      EXPECT_EQ(status.value("state", ""), "interrupted");
      EXPECT_EQ(status.value("signal", ""), signal_name(sig));
      EXPECT_EQ(status.value("env_step", 0), 2096);
      EXPECT_FALSE(std::filesystem::exists(b.path / "checkpoints" / "latest.ckpt.tmp"));
      EXPECT_NE(
          read_file(b.path / "log.txt").find("interrupted by " + signal_name(sig) + " at env step 2096"),
          std::string::npos);
    }
    RunSetup s(b.str());
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    t.load_checkpoint(b.str() + "/checkpoints/latest.ckpt");
    EXPECT_EQ(t.state().env_step, 2096);  // the signal's checkpoint, not the one of step 2000
    EXPECT_EQ(t.run(), TrainOutcome::Finished);
    EXPECT_EQ(strip_wall_clock(read_file(b.path / "metrics.csv")), reference) << signal_name(sig);
  }
  EXPECT_EQ(signal_name(SIGHUP), "signal " + std::to_string(SIGHUP));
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
  // The checkpoint as a build before the CPU-time record wrote it: the run resumes, and its CPU time is
  // unknown (null), not this session's alone.
  const std::string ck = b.str() + "/checkpoints/latest.ckpt";
  const Archive full = Archive::read_file(ck);
  ASSERT_TRUE(full.has("trainer/cpu_time_s"));
  Archive older;
  for (const auto& k : full.keys())
    if (k != "trainer/cpu_time_s") older.put_bytes(k, full.get_bytes(k));
  older.write_file(ck);
  RunSetup s(b.str());
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  t.load_checkpoint(ck);
  EXPECT_EQ(t.state().env_step, 2000);
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  EXPECT_EQ(strip_wall_clock(read_file(b.path / "metrics.csv")), reference);
  const auto st = nlohmann::json::parse(read_file(b.path / "status.json"));
  EXPECT_TRUE(st["cpu_time_s"].is_null()) << st.dump();
  EXPECT_TRUE(st["wall_time_s"].is_number()) << st.dump();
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

// An input the `checkpoint` fuzz target found (docs/testing.md, "Fuzzing"): malformed trainer statistics names
// escaped load_checkpoint as a JSON library exception instead of a CheckpointError.
TEST(Trainer, MalformedStatNamesInACheckpointAreACheckpointError) {
  TempDir d("stat-names");
  run_to_end(d.str(), 7, 1000);
  const Archive good = Archive::read_file(d.str() + "/checkpoints/latest.ckpt");
  for (const char* names : {"]", "{\"a\": 1}", "[1]", "[\"x\"]"}) {
    Archive bad = good;
    bad.put_string("trainer/stat_names", names);
    bad.put_vector<double>("trainer/stat_sums", {1.0});
    const std::string path = d.str() + "/bad.ckpt";
    bad.write_file(path);
    RunSetup s(d.str());
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    if (std::string(names) == "[\"x\"]") {
      EXPECT_NO_THROW(t.load_checkpoint(path));  // well-formed: one statistic, one sum
      continue;
    }
    try {
      t.load_checkpoint(path);
      ADD_FAILURE() << names << ": accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("trainer/stat_names"), std::string::npos) << e.what();
    }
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
  NanEnv() { spec_ = EnvSpec{"NanEnv", Box::uniform(2, -1, 1), Box::uniform(1, -1, 1), 0.1, 10, 1, {}}; }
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

// ---- failures: the run folder says `failed`, with the error, and keeps no partial files ----

namespace {
// The random agent, made to diverge: a non-finite action from env step `nan_action_at`, or a non-finite
// (or huge) loss reported by update `bad_loss_at`.
class DivergingAgent final : public Agent {
 public:
  DivergingAgent(Agent& inner, int64_t nan_action_at, int64_t bad_loss_at, double bad_loss)
      : inner_(inner), nan_action_at_(nan_action_at), bad_loss_at_(bad_loss_at), bad_loss_(bad_loss) {}
  std::string name() const override { return inner_.name(); }
  UpdateSchedule schedule() const override { return inner_.schedule(); }
  void act(std::span<const float> o, bool e, std::span<float> a) override {
    inner_.act(o, e, a);
    if (e && ++acts_ >= nan_action_at_) a[0] = std::nanf("");
  }
  void observe(const Transition& t) override { inner_.observe(t); }
  void on_episode_start() override { inner_.on_episode_start(); }
  UpdateStats update() override {
    UpdateStats s = inner_.update();
    ++updates_;
    s.add("critic_loss", updates_ >= bad_loss_at_ ? bad_loss_ : 1.5);
    s.add("actor_loss", -0.25);
    return s;
  }
  void save(Archive& ar) const override { inner_.save(ar); }
  void load(const Archive& ar) override { inner_.load(ar); }
  void save_policy(Archive& ar) const override { inner_.save_policy(ar); }
  void load_policy(const Archive& ar) override { inner_.load_policy(ar); }

 private:
  Agent& inner_;
  int64_t nan_action_at_, bad_loss_at_;
  double bad_loss_;
  int64_t acts_ = 0, updates_ = 0;
};

nlohmann::json status_of(const TempDir& d) {
  return nlohmann::json::parse(read_file(d.path / "status.json"));
}

bool has_tmp_files(const std::filesystem::path& dir) {
  for (const auto& p : std::filesystem::recursive_directory_iterator(dir))
    if (p.path().extension() == ".tmp") return true;
  return false;
}
}  // namespace

TEST(Trainer, NonFiniteActionFailsTheRunNamingStepAndLosses) {
  TempDir d("nan-action");
  RunSetup s(d.str());
  DivergingAgent agent(s.agent, /*nan_action_at=*/1234, /*bad_loss_at=*/1 << 30, 0.0);
  Trainer t(*s.env, *s.eval_env, agent, s.opts);
  std::string msg;
  try {
    t.run();
    FAIL() << "expected DivergedError";
  } catch (const DivergedError& e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("training diverged at env step 1234"), std::string::npos) << msg;
  EXPECT_NE(msg.find("action[0] = nan"), std::string::npos) << msg;
  EXPECT_NE(msg.find("critic_loss=1.5"), std::string::npos) << msg;  // the last losses
  const auto st = status_of(d);
  EXPECT_EQ(st["state"], "failed");
  EXPECT_EQ(st["env_step"], 1233);
  EXPECT_EQ(st["error"], msg);
  EXPECT_NE(read_file(d.path / "log.txt").find("error at env step 1233: " + msg), std::string::npos);
}

TEST(Trainer, NonFiniteLossFailsTheRun) {
  for (double bad : {std::nan(""), -std::numeric_limits<double>::infinity()}) {
    TempDir d("nan-loss");
    RunSetup s(d.str());
    DivergingAgent agent(s.agent, 1 << 30, /*bad_loss_at=*/10, bad);
    Trainer t(*s.env, *s.eval_env, agent, s.opts);
    try {
      t.run();
      FAIL() << "expected DivergedError";
    } catch (const DivergedError& e) {
      const std::string msg = e.what();
      // update 10 happens at env step 500 + 9 * 4
      EXPECT_NE(msg.find("training diverged at env step 536 (update 10): critic_loss = "), std::string::npos)
          << msg;
      EXPECT_NE(msg.find("actor_loss=-0.25"), std::string::npos) << msg;
    }
    EXPECT_EQ(status_of(d)["state"], "failed");
  }
}

TEST(Trainer, HugeLossesWarnInTheLog) {
  TempDir d("huge-loss");
  RunSetup s(d.str(), 7, 2000);
  DivergingAgent agent(s.agent, 1 << 30, /*bad_loss_at=*/1, -3e20);
  Trainer t(*s.env, *s.eval_env, agent, s.opts);
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  const std::string log = read_file(d.path / "log.txt");
  EXPECT_NE(
      log.find("warning: mean critic_loss = -3e+20 since the last evaluation exceeds train.loss_warning"),
      std::string::npos)
      << log;
  EXPECT_EQ(log.find("actor_loss = "), std::string::npos) << log;  // small losses do not warn
}

TEST(Trainer, FullDiskFailsTheRunWithoutLeavingTempFiles) {
  TempDir d("full-disk");
  // The file size limit stands in for a full disk: writes past it fail (EFBIG) like writes to a full one.
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit old{};
  getrlimit(RLIMIT_FSIZE, &old);
  rlimit small = old;
  small.rlim_cur = 16 * 1024;  // status.json, log.txt and metrics fit; the checkpoint does not
  RunSetup s(d.str());
  s.opts.eval_every = 0;                                                       // one metrics row, at step 0
  s.opts.config_yaml = "# " + std::string(64 * 1024, 'x') + "\nrandom: {}\n";  // recorded in the checkpoint
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string msg;
  try {
    t.run();
  } catch (const IoError& e) {
    msg = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  ASSERT_FALSE(msg.empty()) << "expected an IoError";
  EXPECT_NE(msg.find("latest.ckpt.tmp"), std::string::npos) << msg;
  EXPECT_EQ(status_of(d)["state"], "failed");
  EXPECT_EQ(status_of(d)["error"], msg);
  EXPECT_FALSE(has_tmp_files(d.path));
  EXPECT_FALSE(std::filesystem::exists(d.path / "checkpoints/latest.ckpt"));
}

TEST(Trainer, WarnsWhenARunPerformedNoUpdate) {
  TempDir d("no-update");
  RunSetup s(d.str(), 7, 400);  // the agent's first update is at step 500
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  EXPECT_NE(read_file(d.path / "log.txt").find("warning: the run performed no update"), std::string::npos);
  TempDir e("some-update");
  run_to_end(e.str(), 7, 1000);
  EXPECT_EQ(read_file(e.path / "log.txt").find("no update"), std::string::npos);
}

TEST(Trainer, RefusesACheckpointOfAnotherTimeDivisorOrNetwork) {
  TempDir d("identity");
  const std::string cfg_a = "env:\n  time_divisor: 2\nrandom:\n  learning_starts: 500\n";
  {
    RunSetup s(d.str(), 7, 1000);
    s.env = make_env("Pendulum", {.time_divisor = 2});
    s.eval_env = make_env("Pendulum", {.time_divisor = 2});
    s.opts.config_yaml = cfg_a;
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    t.run();
  }
  const std::string ck = d.str() + "/checkpoints/latest.ckpt";
  auto error_of = [&](RunSetup& s) {
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    try {
      t.load_checkpoint(ck);
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  {
    RunSetup s(d.str());  // d = 1, same config text apart from the divisor
    s.opts.config_yaml = "env:\n  time_divisor: 1\nrandom:\n  learning_starts: 500\n";
    EXPECT_EQ(error_of(s), "checkpoint '" + ck +
                               "' does not belong to this run: time divisor is '2' in the checkpoint, '1' in "
                               "this run");
  }
  {
    RunSetup s(d.str());
    s.env = make_env("Pendulum", {.time_divisor = 2});
    s.eval_env = make_env("Pendulum", {.time_divisor = 2});
    s.opts.config_yaml =
        "env:\n  time_divisor: 2\nrandom:\n  learning_starts: 700\n";  // a sizing key differs
    EXPECT_EQ(error_of(s), "checkpoint '" + ck +
                               "' does not belong to this run: config random.learning_starts is '500' in the "
                               "checkpoint, '700' in this run");
    // Keys that may change between sessions of one run, and keys of a later finerl version, are not compared.
    s.opts.config_yaml = cfg_a + "train:\n  steps: 9000\n  new_key: 1\nrun:\n  threads: 2\n";
    EXPECT_EQ(error_of(s), "loaded");
  }
}

TEST(TrainerOptions, RecordsTheResolvedHfCutoffAndRetiresTheTrainerScheduleKeys) {
  auto env = make_env("Pendulum", {.time_divisor = 2});
  const UpdateSchedule agent{1000, 2, 1};
  Config c;
  const auto o = TrainerOptions::from(c, env->spec(), agent);
  EXPECT_EQ(o.hf_cutoff_hz, default_hf_cutoff_hz(env->spec()));
  EXPECT_GT(o.hf_cutoff_hz, 0.0);
  EXPECT_EQ(c.raw("train.hf_cutoff_hz"), format_double(default_hf_cutoff_hz(env->spec())));
  EXPECT_EQ(o.schedule.learning_starts, 1000);
  // An old run folder's config.yaml recorded the agent's own values under train.*: accepted.
  Config old;
  old.set("train.learning_starts", "1000");
  old.set("train.update_every", "2");
  EXPECT_EQ(TrainerOptions::from(old, env->spec(), agent).schedule.update_every, 2);
  Config other;
  other.set("train.learning_starts", "50");
  try {
    TrainerOptions::from(other, env->spec(), agent);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("train.learning_starts is no longer a config key"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("<algo>.learning_starts"), std::string::npos) << e.what();
  }
}

TEST(Trainer, RowCallbackSeesEveryRowAndStopsTheRunWhenItReturnsFalse) {
  TempDir a("cb-a"), b("cb-b");
  const auto reference = strip_wall_clock(run_to_end(a.str()));
  std::vector<int64_t> seen;
  {
    RunSetup s(b.str());
    s.opts.on_row = [&](const MetricRow& row) {
      seen.push_back(row.env_step);
      return row.env_step < 1000;  // stop after the row at step 1000
    };
    Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
    EXPECT_EQ(t.run(), TrainOutcome::Interrupted);
    EXPECT_EQ(t.state().env_step, 1000);
    EXPECT_NE(read_file(b.path / "status.json").find("\"interrupted\""), std::string::npos);
  }
  EXPECT_EQ(seen, (std::vector<int64_t>{0, 1000}));
  RunSetup s(b.str());
  s.opts.on_row = [&](const MetricRow& row) {
    seen.push_back(row.env_step);
    return true;
  };
  Trainer t(*s.env, *s.eval_env, s.agent, s.opts);
  t.load_checkpoint(b.str() + "/checkpoints/latest.ckpt");
  EXPECT_EQ(t.run(), TrainOutcome::Finished);
  EXPECT_EQ(seen, (std::vector<int64_t>{0, 1000, 2000, 3000}));
  EXPECT_EQ(strip_wall_clock(read_file(b.path / "metrics.csv")), reference);
}
