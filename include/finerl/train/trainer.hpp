#pragma once
// The Trainer: runs an agent on an env for a budget of env steps with the papers' evaluation protocol
// (deterministic test episodes on a separate env instance at step 0 and every `eval_every` steps, or after
// every `eval_every_episodes`-th training episode), writes the run folder (docs/usage.md, "The run folder"),
// checkpoints atomically every `checkpoint_every` steps and on SIGINT/SIGTERM/SIGUSR1, and resumes exactly:
// everything the loop mutates lives in TrainerState, which the checkpoint serialises whole together with the
// agent's and the env's state, so a resumed run writes the same metrics as an uninterrupted one.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "finerl/algo/agent.hpp"
#include "finerl/core/config.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/train/metrics.hpp"
#include "finerl/train/run_identity.hpp"

namespace finerl {

enum class ProgressMode { Auto, Tty, Plain, None };

struct TrainerOptions {
  int64_t total_steps = 100'000;
  int64_t eval_every = 10'000;  // 0: evaluate only at the start and the end
  // > 0: evaluate after every K-th finished training episode instead of every `eval_every` env steps (still
  // at step 0 and at the end): a test schedule counted in training episodes, for goal-conditioned hierarchies,
  // whose episodes have no fixed length.
  int64_t eval_every_episodes = 0;
  int eval_episodes = 5;
  bool evaluate = true;          // false: no evaluation at all (metrics rows carry NaN returns)
  int64_t checkpoint_every = 0;  // 0: checkpoint only at the end and on signals
  UpdateSchedule schedule{};     // when to call agent.update()
  double hf_cutoff_hz = 0.0;     // action_hf_share cutoff; 0: a quarter of the Nyquist frequency of the env
  uint64_t seed = 0;             // run seed: env reset and evaluation streams derive from it
  std::string out_dir;           // empty: write nothing (library use / tests)
  ProgressMode progress = ProgressMode::Auto;
  double log_every_s = 30.0;  // plain-mode progress lines
  double loss_warning = 1e8;  // |mean loss| above this at an evaluation: a warning in log.txt (0 = never)
  std::string algo, env;      // recorded in checkpoints; a checkpoint of another algo/env is rejected
  std::string config_yaml;    // resolved config, recorded in checkpoints
  std::string machine;        // threads and SIMD kernels, logged at each session start (bit-identical
                              // numbers need the same setting)
  // Library use (the Python bindings' learn(callback)): called with every metrics row once it is recorded
  // and written. Returning false stops the run as a signal does (checkpoint, status `interrupted`, run()
  // returns Interrupted); an exception it throws fails the run like any other.
  std::function<bool(const MetricRow&)> on_row;
  static TrainerOptions from(const Config& c, const EnvSpec& spec, const UpdateSchedule& agent_schedule);
};

enum class TrainOutcome { Finished, Interrupted };
// run() ends in one of these; an exception (a diverged agent, a full disk, an env error) first marks the run
// folder `failed`: status.json gets the error and the env step, log.txt the error, and no *.tmp file is left.

struct TrainerState {
  int64_t env_step = 0, episodes = 0, updates = 0, evaluations = 0;
  Rng reset_rng, eval_rng;  // train-env reset seeds; evaluation-env seeds (never shared)
  std::vector<float> obs;   // current observation of the training env
  bool in_episode = false;
  double episode_return = 0.0;
  int64_t episode_length = 0;
  double train_return_sum = 0.0;  // training episodes finished since the last row
  int64_t train_returns = 0;
  std::vector<std::pair<std::string, double>> stat_sums;  // agent stats since the last row
  int64_t stat_count = 0;
  double best_eval = -std::numeric_limits<double>::infinity();
  double wall_time_s = 0.0;  // accumulated over sessions (informational)
  // CPU time of the training process over its sessions (all threads; informational). NaN when the run was
  // resumed from a checkpoint of a build that did not record it.
  double cpu_time_s = 0.0;
  MetricsTable metrics;
};

class Trainer {
 public:
  // `eval_env` is a separate instance of the same task (make_env twice).
  Trainer(Env& env, Env& eval_env, Agent& agent, TrainerOptions opts);
  TrainOutcome run();

  void save_checkpoint(const std::string& path) const;
  void load_checkpoint(const std::string& path);
  const TrainerState& state() const { return state_; }
  const TrainerOptions& options() const { return opts_; }
  // A new budget for the next run() (>= the current env step): training continues where it stopped, as
  // `finerl train --resume RUN --steps N` does (train.steps is not part of the run's identity).
  void set_total_steps(int64_t total_steps);

 private:
  TrainOutcome run_loop();
  bool step_once();  // true when a training episode ended at this step
  void check_action() const;
  void check_losses(const UpdateStats& s) const;
  std::string last_losses() const;
  void warn_large_losses(const MetricRow& row) const;
  void record_row();
  void write_checkpoint();
  void write_status(const std::string& state, const std::string& error = "", int signal = 0) const;
  void mark_failed(const std::string& error) noexcept;
  void log_line(const std::string& line) const;    // log.txt and stderr (unless progress is none)
  void append_log(const std::string& line) const;  // log.txt only
  void show_progress(bool force);
  double wall_time_now() const;  // wall and CPU time over all sessions so far
  double cpu_time_now() const;

  Env& env_;
  Env& eval_env_;
  Agent& agent_;
  TrainerOptions opts_;
  TrainerState state_;
  RunIdentity identity_;            // recorded in every checkpoint and policy file, compared on load
  bool row_callback_stop_ = false;  // opts_.on_row returned false
  UpdateStats last_update_;         // the latest update's statistics, for the divergence message
  // scratch buffers (no per-step allocation)
  std::vector<float> action_, next_obs_, eval_actions_;
  double session_start_ = 0.0, last_progress_ = 0.0, wall_at_session_start_ = 0.0;
  double cpu_session_start_ = 0.0, cpu_at_session_start_ = 0.0;  // process CPU time at run(); the total then
  int64_t steps_at_session_start_ = 0;
  bool tty_ = false;
};

// SIGINT, SIGTERM and SIGUSR1 set a flag (a sig_atomic_t: the handler does nothing else) that the trainer polls
// after every env step: it finishes that step (and an evaluation or checkpoint due at it), writes
// checkpoints/latest.ckpt atomically, marks status.json "interrupted" with the signal's name, and returns
// Interrupted; `finerl train` then exits with kStopExitCode. SIGTERM is what `kill`, Slurm's scancel, a
// preemption and the time limit send; SIGUSR1 is what a batch script asks Slurm for ahead of the time limit
// (`--signal`), so that the checkpoint is written before the SIGTERM/SIGKILL of the limit.
inline constexpr int kStopExitCode = 130;
void install_signal_handlers();
bool stop_requested();
int stop_signal();                 // the signal that requested the stop (the last one, if several), 0 if none
std::string signal_name(int sig);  // "SIGINT", "SIGTERM", "SIGUSR1"; "signal N" for others
void clear_stop_request();

}  // namespace finerl
