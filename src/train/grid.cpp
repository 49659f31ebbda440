// Grid runner: parallel `finerl train` child processes over the cells of a plan (see grid.hpp).
#include "finerl/train/grid.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "finerl/core/error.hpp"

namespace fs = std::filesystem;

namespace finerl {
namespace {

volatile sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) {
  g_signal = sig;
}

struct Running {
  const PlanCell* cell;
  int lock_fd;
  std::chrono::steady_clock::time_point start;
  std::string log;
};

std::string tail_lines(const std::string& path, int n) {
  std::ifstream in(path);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
    if (static_cast<int>(lines.size()) > n) lines.pop_front();
  }
  std::string out;
  for (const auto& l : lines) out += "    | " + l + "\n";
  return out;
}

// Forks `exe train <args>` with stdout/stderr to `log`; returns the pid. The lock fd is inherited on purpose:
// the lock then lives as long as the child, even if this grid process dies.
pid_t spawn(const std::string& exe, const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv_s{exe, "train"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (out < 0) throw IoError("grid: cannot open " + log + ": " + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw IoError(std::string("grid: fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    // Own process group: a terminal Ctrl-C reaches only the grid, which forwards it once to every child.
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);  // grid killed -> children checkpoint and stop
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::dup2(out, 1);
    ::dup2(out, 2);
    ::execv(exe.c_str(), argv.data());
    std::fprintf(stderr, "grid: cannot execute %s: %s\n", exe.c_str(), std::strerror(errno));
    ::_exit(127);
  }
  ::close(out);
  return pid;
}

}  // namespace

const char* to_string(CellState s) {
  switch (s) {
    case CellState::fresh:
      return "fresh";
    case CellState::finished:
      return "finished";
    case CellState::resume:
      return "resume";
    case CellState::restart:
      return "restart";
    case CellState::failed:
      return "failed";
  }
  return "?";
}

CellState inspect_cell(const std::string& run_dir, int64_t expected_steps) {
  if (!fs::exists(run_dir)) return CellState::fresh;
  std::string state;
  int64_t total = -1;
  std::ifstream in(fs::path(run_dir) / "status.json");
  if (in) {
    try {
      const auto j = nlohmann::json::parse(in);
      state = j.value("state", "");
      total = j.value("total_steps", int64_t{-1});
    } catch (const nlohmann::json::exception&) {
      state.clear();  // a torn status file: decide from the checkpoint
    }
  }
  if (total >= 0 && total != expected_steps)
    throw UsageError("grid: " + run_dir + " is a run of " + std::to_string(total) +
                     " steps but this plan cell has " + std::to_string(expected_steps) +
                     " (another --scale or budget?); use another --out or remove the folder");
  if (state == "finished") return CellState::finished;
  if (state == "failed") return CellState::failed;
  if (fs::exists(fs::path(run_dir) / "checkpoints" / "latest.ckpt")) return CellState::resume;
  return CellState::restart;
}

RunStatus read_run_status(const std::string& run_dir) {
  RunStatus r;
  std::error_code ec;
  r.exists = fs::is_directory(run_dir, ec);
  if (!r.exists) return r;
  r.checkpoint = fs::exists(fs::path(run_dir) / "checkpoints" / "latest.ckpt", ec);
  std::ifstream in(fs::path(run_dir) / "status.json");
  if (!in) return r;
  try {
    const auto j = nlohmann::json::parse(in);
    r.state = j.value("state", "");
    r.error = j.value("error", "");
    r.signal = j.value("signal", "");
    r.env_step = j.value("env_step", int64_t{-1});
    r.total_steps = j.value("total_steps", int64_t{-1});
  } catch (const nlohmann::json::exception&) {
    r.state.clear();  // torn: the caller decides from the checkpoint
  }
  return r;
}

bool cell_lock_held(const std::string& out_dir, const std::string& cell_name) {
  const std::string path = (fs::path(out_dir) / ".grid" / (cell_name + ".lock")).string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;  // never run by a grid
  const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  return held;
}

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

int threads_per_job(int jobs, int cores) {
  return std::max(1, cores / std::max(1, jobs));
}

GridSummary run_grid(const Plan& plan, const std::vector<int>& cells, const GridOptions& opt) {
  if (opt.jobs < 1) throw UsageError("--jobs = " + std::to_string(opt.jobs) + " must be >= 1");
  const fs::path out = opt.out_dir;
  const fs::path meta = out / ".grid";
  std::error_code ec;
  fs::create_directories(meta, ec);
  if (ec) throw IoError("grid: cannot create " + meta.string() + ": " + ec.message());
  const int threads = opt.threads > 0 ? opt.threads : threads_per_job(opt.jobs, available_cores());
  // Budget mismatches (a folder of another --scale) are errors: find them before any child starts.
  for (int k : cells) {
    const PlanCell& c = plan.cells.at(static_cast<size_t>(k));
    inspect_cell((out / c.name).string(), c.steps);
  }

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  // SIGUSR1: what a Slurm batch script passes on ahead of the time limit (docs/cluster.md).
  struct sigaction old_int {
  }, old_term{}, old_usr1{};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  sigaction(SIGUSR1, &sa, &old_usr1);
  g_signal = 0;

  GridSummary sum;
  std::map<pid_t, Running> running;
  size_t next = 0;
  const int total = static_cast<int>(cells.size());
  int started = 0;
  std::printf("[grid] %s: %d cells, %d jobs x %d threads, out %s\n", plan.name.c_str(), total, opt.jobs,
              threads, out.c_str());
  std::fflush(stdout);
  bool forwarded = false;
  while (true) {
    if (g_signal && !forwarded) {
      std::printf("[grid] signal %d: stopping %zu running cells (they checkpoint)\n",
                  static_cast<int>(g_signal), running.size());
      std::fflush(stdout);
      for (const auto& [pid, r] : running) ::kill(pid, static_cast<int>(g_signal));
      forwarded = true;
    }
    while (!g_signal && static_cast<int>(running.size()) < opt.jobs && next < cells.size()) {
      const PlanCell& c = plan.cells.at(static_cast<size_t>(cells[next++]));
      const std::string dir = (out / c.name).string();
      const std::string lock_path = (meta / (c.name + ".lock")).string();
      const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT, 0644);
      if (fd < 0) throw IoError("grid: cannot open " + lock_path + ": " + std::strerror(errno));
      // A few tries: `finerl grid --status` takes the lock shared for an instant to see whether a cell runs,
      // which must not make a starting grid skip the cell as busy.
      bool locked = false;
      for (int attempt = 0; attempt < 3 && !locked; ++attempt) {
        if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        locked = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
      }
      if (!locked) {
        std::printf("[grid] busy     %s (another grid process runs it)\n", c.name.c_str());
        ::close(fd);
        ++sum.busy;
        continue;
      }
      CellState st;
      try {
        st = inspect_cell(dir, c.steps);
      } catch (...) {
        ::close(fd);
        throw;
      }
      if (st == CellState::finished || (st == CellState::failed && !opt.retry_failed)) {
        std::printf("[grid] %-8s %s\n", st == CellState::finished ? "done" : "FAILED", c.name.c_str());
        st == CellState::finished ? ++sum.skipped : ++sum.failed;
        ::close(fd);
        continue;
      }
      std::vector<std::string> args;
      if (st == CellState::resume) {
        args = {"--resume", dir, "--threads", std::to_string(threads)};
      } else {
        args = train_args(c, dir, threads);
        if (st != CellState::fresh) args.push_back("--force");
      }
      const std::string log = (meta / (c.name + ".out")).string();
      const pid_t pid = spawn(opt.exe, args, log);
      running[pid] = {&c, fd, std::chrono::steady_clock::now(), log};
      std::printf("[grid] start    %s (%s) [%d/%d]\n", c.name.c_str(), to_string(st), ++started, total);
      std::fflush(stdout);
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid <= 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // interrupted by signals, polled again
      continue;
    }
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    ::close(r.lock_fd);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code == 0) {
      ++sum.finished;
      std::printf("[grid] finished %s in %.1f s\n", r.cell->name.c_str(), secs);
    } else if (code == 130 ||
               (g_signal && (code == 128 + SIGINT || code == 128 + SIGTERM || code == 128 + SIGUSR1))) {
      // 128 + signal: the signal reached the child before it had installed its handlers (still starting)
      ++sum.interrupted;
      std::printf("[grid] stopped  %s after %.1f s (resumable)\n", r.cell->name.c_str(), secs);
    } else {
      ++sum.failed;
      std::printf("[grid] FAILED   %s (exit %d after %.1f s); last lines of %s:\n%s", r.cell->name.c_str(),
                  code, secs, r.log.c_str(), tail_lines(r.log, 8).c_str());
    }
    std::fflush(stdout);
  }
  sum.signalled = g_signal != 0;
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  sigaction(SIGUSR1, &old_usr1, nullptr);
  std::printf("[grid] %d finished now, %d already done, %d failed, %d busy, %d stopped\n", sum.finished,
              sum.skipped, sum.failed, sum.busy, sum.interrupted);
  std::fflush(stdout);
  return sum;
}

}  // namespace finerl
