#include "finerl/train/trainer.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "finerl/core/error.hpp"
#include "finerl/train/evaluate.hpp"

namespace finerl {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// CPU time of this process so far: every thread (LibTorch's and BLAS's included), user and system.
double process_cpu_s() {
  timespec ts{};
  if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0) return std::nan("");
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

ProgressMode parse_progress(const std::string& s) {
  if (s == "auto") return ProgressMode::Auto;
  if (s == "tty") return ProgressMode::Tty;
  if (s == "plain") return ProgressMode::Plain;
  return ProgressMode::None;
}

std::string human_duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto t = static_cast<int64_t>(s);
  if (t >= 3600) return fmt::format("{}h{:02}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

// Test hook: FINERL_ABORT_AT_STEP=N ends the process abruptly (like kill -9) right after env step N.
int64_t abort_at_step() {
  const char* v = std::getenv("FINERL_ABORT_AT_STEP");
  return v ? std::atoll(v) : -1;
}

volatile std::sig_atomic_t g_stop = 0;  // the signal number; 0: no stop requested
extern "C" void on_stop_signal(int sig) {
  g_stop = sig;
}

void accumulate(std::vector<std::pair<std::string, double>>& sums, const UpdateStats& s) {
  for (const auto& [name, v] : s.values) {
    const std::string& key = name;  // clang < 16 cannot capture a structured binding
    auto it = std::find_if(sums.begin(), sums.end(), [&](const auto& p) { return p.first == key; });
    if (it == sums.end())
      sums.emplace_back(name, v);
    else
      it->second += v;
  }
}

// The schedule has one key per quantity, the agent's (<algo>.learning_starts, <algo>.update_every: base env
// steps, multiplied by d). train.learning_starts / train.update_every / train.updates_per_call were a second
// way to say the same in env steps; config.yaml files of older runs still record them with the agent's values,
// which is accepted, and any other value is an error that says which key to use instead.
void check_retired_schedule_keys(const Config& c, const UpdateSchedule& s) {
  const std::pair<const char*, int64_t> retired[] = {{"learning_starts", s.learning_starts},
                                                     {"update_every", s.update_every},
                                                     {"updates_per_call", s.updates_per_call}};
  for (const auto& [name, agent_value] : retired) {
    const std::string key = std::string("train.") + name;
    if (!c.has(key)) continue;
    if (c.get_int(key, agent_value) != agent_value)
      throw ConfigError(
          fmt::format("{} is no longer a config key (the schedule is the agent's): set <algo>.{} instead "
                      "(base env steps; "
                      "the agent multiplies them by the time divisor){}",
                      key, name, std::string(name) == "updates_per_call" ? " or <algo>.gradient_steps" : ""));
  }
}

std::string join_stats(const std::vector<std::pair<std::string, double>>& values) {
  std::string out;
  for (const auto& [n, v] : values) out += fmt::format("{}{}={:.4g}", out.empty() ? "" : ", ", n, v);
  return out.empty() ? "none" : out;
}

bool is_loss(const std::string& name) {
  return name.find("loss") != std::string::npos;
}

}  // namespace

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  // SA_RESTART: a signal arriving during a write of the run folder must not fail that write with EINTR.
  sa.sa_flags = SA_RESTART;
  for (int sig : {SIGINT, SIGTERM, SIGUSR1}) sigaction(sig, &sa, nullptr);
}
bool stop_requested() {
  return g_stop != 0;
}
int stop_signal() {
  return static_cast<int>(g_stop);
}
std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGUSR1:
      return "SIGUSR1";
    default:
      return "signal " + std::to_string(sig);
  }
}
void clear_stop_request() {
  g_stop = 0;
}

TrainerOptions TrainerOptions::from(const Config& c, const EnvSpec& spec,
                                    const UpdateSchedule& agent_schedule) {
  TrainerOptions o;
  const int d = std::max(1, spec.time_divisor);
  o.total_steps = c.get_int("train.steps", 100'000, Range::at_least(1));
  // Papers' protocol: every 30000 env steps at d = 1 (x d); short classic-control tasks: every 2000 (x d).
  const int64_t default_eval = (spec.max_episode_steps >= 1000 * d ? 30'000 : 2'000) * d;
  o.eval_every = c.get_int("train.eval_every", default_eval, Range::non_negative());
  o.eval_every_episodes = c.get_int("train.eval_every_episodes", 0, Range::non_negative());
  o.eval_episodes = static_cast<int>(c.get_int("train.eval_episodes", 5, Range::closed(1, 1000)));
  o.evaluate = c.get_bool("train.evaluate", true);
  o.checkpoint_every = c.get_int("train.checkpoint_every", o.eval_every, Range::non_negative());
  o.schedule = agent_schedule;
  check_retired_schedule_keys(c, agent_schedule);
  // The resolved cutoff is recorded in config.yaml; 0 (what older run folders recorded) means the default too.
  o.hf_cutoff_hz = c.get_double("train.hf_cutoff_hz", default_hf_cutoff_hz(spec), Range::non_negative());
  o.progress = parse_progress(c.get_string("train.progress", "auto", {"auto", "tty", "plain", "none"}));
  o.log_every_s = c.get_double("train.log_every_s", 30.0, Range::positive());
  o.loss_warning = c.get_double("train.loss_warning", o.loss_warning, Range::non_negative());
  return o;
}

Trainer::Trainer(Env& env, Env& eval_env, Agent& agent, TrainerOptions opts)
    : env_(env), eval_env_(eval_env), agent_(agent), opts_(std::move(opts)) {
  const auto& spec = env_.spec();
  if (eval_env_.spec().observation.dim() != spec.observation.dim() ||
      eval_env_.spec().action.dim() != spec.action.dim())
    throw UsageError("Trainer: the evaluation env does not match the training env");
  state_.reset_rng = Rng::derive(opts_.seed, "trainer/env_reset");
  state_.eval_rng = Rng::derive(opts_.seed, "trainer/eval_reset");
  action_.assign(spec.action.dim(), 0.0f);
  next_obs_.assign(spec.observation.dim(), 0.0f);
  state_.obs.assign(spec.observation.dim(), 0.0f);
  const int64_t max_len = spec.max_episode_steps > 0 ? spec.max_episode_steps : 1000;
  eval_actions_.reserve(static_cast<size_t>(max_len) * spec.action.dim());
  if (opts_.hf_cutoff_hz <= 0.0) {
    opts_.hf_cutoff_hz = default_hf_cutoff_hz(spec);
  }
  identity_ = run_identity(opts_.algo, opts_.env, spec, opts_.config_yaml);
  tty_ = opts_.progress == ProgressMode::Tty ||
         (opts_.progress == ProgressMode::Auto && ::isatty(STDERR_FILENO));
  if (opts_.progress == ProgressMode::None) tty_ = false;
}

bool Trainer::step_once() {
  if (!state_.in_episode) {
    const auto o = env_.reset(state_.reset_rng.next_u64());
    std::copy(o.begin(), o.end(), state_.obs.begin());
    agent_.on_episode_start();
    state_.in_episode = true;
    state_.episode_return = 0.0;
    state_.episode_length = 0;
  }
  agent_.act(state_.obs, /*explore=*/true, action_);
  check_action();
  const StepResult r = env_.step(action_);
  for (size_t i = 0; i < r.obs.size(); ++i) {
    if (!std::isfinite(r.obs[i]))
      throw EnvError(fmt::format("env {} returned a non-finite observation at env step {} (obs[{}] = {})",
                                 env_.spec().id, state_.env_step + 1, i, r.obs[i]));
    next_obs_[i] = r.obs[i];
  }
  agent_.observe(Transition{state_.obs, action_, r.reward, r.terminated, r.truncated, next_obs_});
  // An agent that ends episodes itself (a hierarchy whose top level spent its subgoal budget): a truncation
  // here, the env is reset before the next step.
  const bool agent_ended = agent_.ended_episode();
  ++state_.env_step;
  state_.episode_return += r.reward;
  ++state_.episode_length;
  const bool episode_ended = r.terminated || r.truncated || agent_ended;
  if (episode_ended) {
    ++state_.episodes;
    state_.train_return_sum += state_.episode_return;
    ++state_.train_returns;
    state_.in_episode = false;
  } else {
    std::swap(state_.obs, next_obs_);
  }
  const auto& sch = opts_.schedule;
  if (state_.env_step >= sch.learning_starts && state_.env_step % sch.update_every == 0) {
    for (int64_t k = 0; k < sch.updates_per_call; ++k) {
      UpdateStats st = agent_.update();
      ++state_.updates;
      check_losses(st);
      // Averages over the calls that reported something (a hierarchy learns, and reports, once per episode).
      if (!st.values.empty()) {
        accumulate(state_.stat_sums, st);
        ++state_.stat_count;
      }
      last_update_ = std::move(st);
    }
  }
  return episode_ended;
}

std::string Trainer::last_losses() const {
  return state_.updates == 0 ? "no update yet" : "last update: " + join_stats(last_update_.values);
}

void Trainer::check_action() const {
  for (size_t i = 0; i < action_.size(); ++i)
    if (!std::isfinite(action_[i]))
      throw DivergedError(
          fmt::format("training diverged at env step {}: the agent's action[{}] = {} is not finite after {} "
                      "updates ({}); "
                      "a smaller learning rate usually helps",
                      state_.env_step + 1, i, action_[i], state_.updates, last_losses()));
}

void Trainer::check_losses(const UpdateStats& st) const {
  for (const auto& [name, v] : st.values)
    if (is_loss(name) && !std::isfinite(v))
      throw DivergedError(fmt::format(
          "training diverged at env step {} (update {}): {} = {} ({}; {}); a smaller learning rate usually "
          "helps",
          state_.env_step, state_.updates, name, v, "this update: " + join_stats(st.values), last_losses()));
}

void Trainer::warn_large_losses(const MetricRow& row) const {
  if (opts_.loss_warning <= 0) return;
  for (const auto& [name, v] : row.stats)
    if (is_loss(name) && std::abs(v) > opts_.loss_warning)
      log_line(
          fmt::format("warning: mean {} = {:.4g} since the last evaluation exceeds train.loss_warning = "
                      "{:.4g} in magnitude at env step {}: training may be diverging",
                      name, v, opts_.loss_warning, row.env_step));
}

void Trainer::record_row() {
  MetricRow row;
  row.env_step = state_.env_step;
  row.physical_time = static_cast<double>(state_.env_step) * env_.spec().dt;
  row.episodes = state_.episodes;
  row.updates = state_.updates;
  if (opts_.evaluate) {
    const auto ev = evaluate_policy(eval_env_, agent_, opts_.eval_episodes, state_.eval_rng,
                                    opts_.hf_cutoff_hz, eval_actions_);
    row.eval_return_mean = ev.return_mean;
    row.eval_return_std = ev.return_std;
    row.eval_length_mean = ev.length_mean;
    row.eval_success_rate = ev.success_rate;
    row.action_smoothness = ev.smoothness;
    row.action_hf_share = ev.hf_share;
  } else {
    row.eval_return_mean = row.eval_return_std = row.eval_length_mean = row.eval_success_rate = std::nan("");
    row.action_smoothness = row.action_hf_share = std::nan("");
  }
  row.train_return_mean = state_.train_returns
                              ? state_.train_return_sum / static_cast<double>(state_.train_returns)
                              : std::nan("");
  for (const auto& [name, sum] : state_.stat_sums)
    row.stats.emplace_back(name, sum / static_cast<double>(std::max<int64_t>(1, state_.stat_count)));
  const double elapsed = now_s() - session_start_;
  row.wall_time_s = wall_at_session_start_ + elapsed;
  row.steps_per_s =
      elapsed > 0 ? static_cast<double>(state_.env_step - steps_at_session_start_) / elapsed : 0.0;
  state_.train_return_sum = 0;
  state_.train_returns = 0;
  state_.stat_sums.clear();
  state_.stat_count = 0;
  ++state_.evaluations;
  state_.metrics.add(row);
  warn_large_losses(row);
  std::string stats;
  for (const auto& [n, v] : row.stats) stats += fmt::format(" {}={:.4g}", n, v);
  log_line(fmt::format("eval step={} return={:.2f}±{:.2f} len={:.0f} train_return={:.2f}{}", row.env_step,
                       row.eval_return_mean, row.eval_return_std, row.eval_length_mean, row.train_return_mean,
                       stats));
  if (!opts_.out_dir.empty()) {
    state_.metrics.write(opts_.out_dir);
    if (opts_.evaluate && row.eval_return_mean > state_.best_eval) {
      state_.best_eval = row.eval_return_mean;
      Archive ar;
      ar.put_string("meta/kind", "policy");
      ar.put_string("meta/algo", opts_.algo);
      ar.put_string("meta/env", opts_.env);
      ar.put("meta/env_step", row.env_step);
      ar.put("meta/eval_return", row.eval_return_mean);
      put_identity(ar, identity_);
      agent_.save_policy(ar);
      ar.write_file(opts_.out_dir + "/checkpoints/best.ckpt");
    }
  }
  if (opts_.on_row && !opts_.on_row(state_.metrics.rows().back())) row_callback_stop_ = true;
}

void Trainer::set_total_steps(int64_t total_steps) {
  if (total_steps < std::max<int64_t>(1, state_.env_step))
    throw UsageError("train.steps = " + std::to_string(total_steps) +
                     " is below the env step the run has reached (" + std::to_string(state_.env_step) + ")");
  opts_.total_steps = total_steps;
}

void Trainer::save_checkpoint(const std::string& path) const {
  Archive ar;
  ar.put_string("meta/kind", "checkpoint");
  ar.put_string("meta/algo", opts_.algo);
  ar.put_string("meta/env", opts_.env);
  ar.put_string("meta/config", opts_.config_yaml);
  ar.put<uint64_t>("meta/obs_dim", env_.spec().observation.dim());
  ar.put<uint64_t>("meta/act_dim", env_.spec().action.dim());
  put_identity(ar, identity_);
  const auto& s = state_;
  for (const auto& [k, v] : {std::pair{"env_step", s.env_step},
                             {"episodes", s.episodes},
                             {"updates", s.updates},
                             {"evaluations", s.evaluations},
                             {"episode_length", s.episode_length},
                             {"train_returns", s.train_returns},
                             {"stat_count", s.stat_count}})
    ar.put(std::string("trainer/") + k, v);
  ar.put_rng("trainer/reset_rng", s.reset_rng);
  ar.put_rng("trainer/eval_rng", s.eval_rng);
  ar.put_vector("trainer/obs", s.obs);
  ar.put<uint8_t>("trainer/in_episode", s.in_episode ? 1 : 0);
  ar.put("trainer/episode_return", s.episode_return);
  ar.put("trainer/train_return_sum", s.train_return_sum);
  ar.put("trainer/best_eval", s.best_eval);
  ar.put("trainer/wall_time_s", wall_time_now());
  ar.put("trainer/cpu_time_s", cpu_time_now());
  nlohmann::json names = nlohmann::json::array();
  std::vector<double> sums;
  for (const auto& [n, v] : s.stat_sums) names.push_back(n), sums.push_back(v);
  ar.put_string("trainer/stat_names", names.dump());
  ar.put_vector("trainer/stat_sums", sums);
  s.metrics.save(ar, "trainer/metrics");
  ar.put_vector("env/state", env_.get_state());
  // The test env too: an env whose reset depends on its past (PendulumHAC steps once with the previous
  // episode's control, as its reference does) must continue from the same past after a resume.
  ar.put_vector("env/eval_state", eval_env_.get_state());
  agent_.save(ar);
  agent_.save_policy(ar);
  ar.write_file(path);
}

void Trainer::load_checkpoint(const std::string& path) {
  const Archive ar = Archive::read_file(path);
  if (ar.get_string("meta/kind") != "checkpoint")
    throw CheckpointError("'" + path +
                          "' is a policy file, not a full checkpoint; it cannot resume training");
  check_identity(ar, identity_, path);
  auto& s = state_;
  s.env_step = ar.get<int64_t>("trainer/env_step");
  s.episodes = ar.get<int64_t>("trainer/episodes");
  s.updates = ar.get<int64_t>("trainer/updates");
  s.evaluations = ar.get<int64_t>("trainer/evaluations");
  s.episode_length = ar.get<int64_t>("trainer/episode_length");
  s.train_returns = ar.get<int64_t>("trainer/train_returns");
  s.stat_count = ar.get<int64_t>("trainer/stat_count");
  ar.get_rng("trainer/reset_rng", s.reset_rng);
  ar.get_rng("trainer/eval_rng", s.eval_rng);
  ar.get_into<float>("trainer/obs", s.obs);
  s.in_episode = ar.get<uint8_t>("trainer/in_episode") != 0;
  s.episode_return = ar.get<double>("trainer/episode_return");
  s.train_return_sum = ar.get<double>("trainer/train_return_sum");
  s.best_eval = ar.get<double>("trainer/best_eval");
  s.wall_time_s = ar.get<double>("trainer/wall_time_s");
  s.cpu_time_s = ar.has("trainer/cpu_time_s") ? ar.get<double>("trainer/cpu_time_s") : std::nan("");  // older
  std::vector<std::string> names;  // a JSON list of strings
  try {
    const auto j = nlohmann::json::parse(ar.get_string("trainer/stat_names"));
    if (!j.is_array()) throw CheckpointError("checkpoint '" + path + "': trainer/stat_names is not a list");
    for (const auto& n : j) names.push_back(n.get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw CheckpointError("checkpoint '" + path + "': malformed trainer/stat_names: " + e.what());
  }
  const auto sums = ar.get_vector<double>("trainer/stat_sums");
  if (names.size() != sums.size())
    throw CheckpointError("checkpoint '" + path + "': inconsistent trainer stats");
  s.stat_sums.clear();
  for (size_t i = 0; i < sums.size(); ++i) s.stat_sums.emplace_back(names[i], sums[i]);
  s.metrics.load(ar, "trainer/metrics");
  const auto env_state = ar.get_vector<double>("env/state");
  if (s.in_episode) env_.set_state(env_state);
  if (ar.has("env/eval_state")) eval_env_.set_state(ar.get_vector<double>("env/eval_state"));  // older: none
  agent_.load(ar);
  wall_at_session_start_ = s.wall_time_s;
  cpu_at_session_start_ = s.cpu_time_s;
}

double Trainer::wall_time_now() const {
  return wall_at_session_start_ + (session_start_ > 0 ? now_s() - session_start_ : 0.0);
}
double Trainer::cpu_time_now() const {
  return cpu_at_session_start_ + (session_start_ > 0 ? process_cpu_s() - cpu_session_start_ : 0.0);
}

void Trainer::write_checkpoint() {
  if (opts_.out_dir.empty()) return;
  save_checkpoint(opts_.out_dir + "/checkpoints/latest.ckpt");
  write_status(state_.env_step >= opts_.total_steps ? "finished" : "running");
}

void Trainer::write_status(const std::string& st, const std::string& error, int signal) const {
  if (opts_.out_dir.empty()) return;
  nlohmann::ordered_json j = {{"state", st},
                              {"env_step", state_.env_step},
                              {"total_steps", opts_.total_steps},
                              {"algo", opts_.algo},
                              {"env", opts_.env},
                              {"wall_time_s", wall_time_now()},
                              {"cpu_time_s", cpu_time_now()}};  // null: resumed from an older checkpoint
  if (!error.empty()) j["error"] = error;
  if (signal != 0) j["signal"] = signal_name(signal);
  write_file_atomic(opts_.out_dir + "/status.json", j.dump(2) + "\n");
}

// Best effort: the disk may be what failed, so each part is tried on its own.
void Trainer::mark_failed(const std::string& error) noexcept {
  try {
    if (tty_) std::fputs("\n", stderr);
    // log.txt only: the caller reports the exception on stderr itself.
    append_log(fmt::format("error at env step {}: {}", state_.env_step, error));
  } catch (...) {
  }
  if (opts_.out_dir.empty()) return;
  try {
    write_status("failed", error);
  } catch (...) {
  }
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& dir : {fs::path(opts_.out_dir), fs::path(opts_.out_dir) / "checkpoints"})
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".tmp") fs::remove(it->path(), ec);
}

void Trainer::append_log(const std::string& line) const {
  if (opts_.out_dir.empty()) return;
  std::ofstream f(opts_.out_dir + "/log.txt", std::ios::app);
  f << line << "\n";
}

void Trainer::log_line(const std::string& line) const {
  append_log(line);
  if (opts_.progress != ProgressMode::None) {
    if (tty_) std::fputs("\r\033[K", stderr);
    std::fprintf(stderr, "[finerl] %s\n", line.c_str());
  }
}

void Trainer::show_progress(bool force) {
  if (opts_.progress == ProgressMode::None) return;
  const double t = now_s();
  const double interval = tty_ ? 0.25 : opts_.log_every_s;
  if (!force && t - last_progress_ < interval) return;
  last_progress_ = t;
  const double elapsed = t - session_start_;
  const double sps =
      elapsed > 0 ? static_cast<double>(state_.env_step - steps_at_session_start_) / elapsed : 0;
  const double eta = sps > 0 ? static_cast<double>(opts_.total_steps - state_.env_step) / sps : -1;
  const auto& rows = state_.metrics.rows();
  const std::string last_eval = rows.empty() ? "-" : fmt::format("{:.1f}", rows.back().eval_return_mean);
  const std::string line = fmt::format(
      "step {}/{} ({:.0f}%) | {:.0f} steps/s | last eval {} | ETA {}", state_.env_step, opts_.total_steps,
      100.0 * static_cast<double>(state_.env_step) / opts_.total_steps, sps, last_eval, human_duration(eta));
  if (tty_) {
    std::fprintf(stderr, "\r\033[K[finerl] %s", line.c_str());
    std::fflush(stderr);
  } else {
    log_line(line);
  }
}

TrainOutcome Trainer::run() {
  try {
    return run_loop();
  } catch (const std::exception& e) {
    mark_failed(e.what());
    throw;
  }
}

TrainOutcome Trainer::run_loop() {
  session_start_ = now_s();
  cpu_session_start_ = process_cpu_s();
  row_callback_stop_ = false;
  last_progress_ = session_start_;
  steps_at_session_start_ = state_.env_step;
  const int64_t abort_step = abort_at_step();
  if (!opts_.out_dir.empty()) write_status("running");
  if (!opts_.machine.empty())
    log_line(fmt::format("session start at env step {}: {}", state_.env_step, opts_.machine));
  if (state_.evaluations == 0) record_row();  // evaluation at step 0
  while (state_.env_step < opts_.total_steps) {
    const bool episode_ended = step_once();
    if (state_.env_step == abort_step) std::_Exit(137);
    if (opts_.eval_every_episodes > 0) {
      if (episode_ended && state_.episodes % opts_.eval_every_episodes == 0) record_row();
    } else if (opts_.eval_every > 0 && state_.env_step % opts_.eval_every == 0) {
      record_row();
    }
    if (opts_.checkpoint_every > 0 && state_.env_step % opts_.checkpoint_every == 0) write_checkpoint();
    if (stop_requested() || row_callback_stop_) {
      if (tty_) std::fputs("\n", stderr);
      const int sig = stop_signal();
      write_checkpoint();
      write_status("interrupted", "", sig);
      log_line(fmt::format("interrupted{} at env step {}; checkpoint written; continue with --resume",
                           sig != 0 ? " by " + signal_name(sig) : std::string(), state_.env_step));
      return TrainOutcome::Interrupted;
    }
    show_progress(false);
  }
  const auto& rows = state_.metrics.rows();
  if (rows.empty() || rows.back().env_step != state_.env_step) record_row();
  if (tty_) std::fputs("\n", stderr);
  write_checkpoint();
  if (!opts_.out_dir.empty()) agent_.export_policy(opts_.out_dir + "/policy.pt");
  if (state_.updates == 0)
    log_line(
        fmt::format("warning: the run performed no update: the agent's first update is at env step {} "
                    "(<algo>.learning_starts x d) and the run ended at env step {}",
                    opts_.schedule.learning_starts, state_.env_step));
  write_status("finished");
  return TrainOutcome::Finished;
}

}  // namespace finerl
