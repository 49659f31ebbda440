// The Slurm backend of `finerl grid` (see slurm.hpp and docs/cluster.md).
#include "slurm.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace finerl::slurm {
namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

std::string first_word(const std::string& s) {
  return s.substr(0, s.find(' '));
}

// Digits only, at most 9 of them (no overflow), else nullopt.
std::optional<int64_t> number(const std::string& s) {
  if (!all_digits(s) || s.size() > 9) return std::nullopt;
  return std::stoll(s);
}

bool one_line(const std::string& s) {
  return s.find_first_of("\n\r") == std::string::npos;
}

// "1234_5" -> ("1234", "5"); "1234_[0-3%2]" -> ("1234", "[0-3%2]"); "1234" -> ("1234", "").
std::pair<std::string, std::string> split_task_id(const std::string& id) {
  const size_t u = id.find('_');
  if (u == std::string::npos) return {id, ""};
  return {id.substr(0, u), id.substr(u + 1)};
}

// Adds one squeue/sacct row, expanding an unexpanded array ("1234_[1-3]") into its tasks.
void add_row(std::map<std::string, TaskState>& out, const std::string& id, TaskState st) {
  const auto [job, task] = split_task_id(trim(id));
  if (job.empty() || task.empty()) return;  // not an array task of ours, or a job step
  if (task.find('.') != std::string::npos) return;
  if (all_digits(task)) {
    out[job + "_" + task] = std::move(st);
    return;
  }
  std::vector<int> cells;
  try {
    cells = parse_array_spec(task);
  } catch (const Error&) {
    return;  // a format this parser does not know: the task reads as unknown
  }
  for (int c : cells) out[job + "_" + std::to_string(c)] = st;
}

}  // namespace

int64_t parse_time_limit(const std::string& text) {
  const std::string formats =
      "expected [D-]HH:MM:SS or another of Slurm's --time formats (M, M:S, H:M:S, D-H, D-H:M, D-H:M:S), "
      "e.g. 12:00:00 or 2-00:00:00";
  auto bad = [&](const std::string& why) {
    return UsageError("--time '" + text + "' " + why + ": " + formats);
  };
  if (text.empty()) throw bad("is empty");
  std::string rest = text;
  std::optional<int64_t> days;
  if (const size_t dash = text.find('-'); dash != std::string::npos) {
    days = number(text.substr(0, dash));
    if (!days) throw bad("has no day count before '-'");
    rest = text.substr(dash + 1);
  }
  const std::vector<std::string> parts = split(rest, ':');
  if (parts.size() > 3) throw bad("has more than three ':'-separated fields");
  // A fixed array rather than a vector: the compiler then sees that every read below is in bounds.
  std::array<int64_t, 3> v{};
  const size_t n = parts.size();
  for (size_t i = 0; i < n; ++i) {
    const auto x = number(parts[i]);
    if (!x) throw bad("has a field that is not a number ('" + parts[i] + "')");
    v[i] = *x;
  }
  int64_t seconds = 0;
  if (days) {  // D-H, D-H:M, D-H:M:S
    if (v[0] >= 24) throw bad("has hours >= 24 after a day count");
    if (v[1] >= 60 || v[2] >= 60) throw bad("has minutes or seconds >= 60");
    seconds = *days * 86400 + v[0] * 3600 + v[1] * 60 + v[2];
  } else if (n == 1) {  // M
    seconds = v[0] * 60;
  } else if (n == 2) {  // M:S
    if (v[1] >= 60) throw bad("has seconds >= 60");
    seconds = v[0] * 60 + v[1];
  } else {  // H:M:S
    if (v[1] >= 60 || v[2] >= 60) throw bad("has minutes or seconds >= 60");
    seconds = v[0] * 3600 + v[1] * 60 + v[2];
  }
  if (seconds <= 0) throw bad("is zero");
  return seconds;
}

void check_mem(const std::string& text) {
  std::string digits = text;
  if (!digits.empty() && std::string("KMGTkmgt").find(digits.back()) != std::string::npos) digits.pop_back();
  const auto n = number(digits);
  if (!n || *n == 0)
    throw UsageError("--mem '" + text +
                     "' is not a memory size: expected a positive integer with an optional unit K, M, G or T "
                     "(Slurm's default unit is M), e.g. 4G or 3500M");
}

void check_partition(const std::string& text) {
  if (text.empty() || text.find_first_of(" \t\n\r'\"\\$`") != std::string::npos)
    throw UsageError("--partition '" + text +
                     "' is not a partition name: expected one word (comma-separated names allowed)");
}

void check_sbatch_arg(const std::string& text) {
  if (text.size() < 2 || text[0] != '-' || !one_line(text))
    throw UsageError("--sbatch-arg '" + text +
                     "' is not an sbatch option: expected one option on one line starting with '-', e.g. "
                     "--sbatch-arg=--account=myproj or --sbatch-arg=--qos=long");
}

int signal_lead_s(const Options& o) {
  const std::optional<int64_t> limit = o.time ? std::optional(parse_time_limit(*o.time)) : std::nullopt;
  if (o.signal_before_s) {
    const int s = *o.signal_before_s;
    if (limit && s >= *limit)
      throw UsageError("--signal-before " + std::to_string(s) + " is out of range: must be less than the " +
                       "--time limit (" + std::to_string(*limit) + " s)");
    return s;
  }
  if (limit && *limit < 1200) return static_cast<int>(std::max<int64_t>(10, *limit / 4));
  return 300;
}

std::string array_spec(std::vector<int> cells) {
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  std::string out;
  for (size_t i = 0; i < cells.size();) {
    size_t j = i;
    while (j + 1 < cells.size() && cells[j + 1] == cells[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(cells[i]);
    if (j > i) {  // appended piecewise: `"-" + std::to_string()` trips GCC 12's -Wrestrict false positive
      out += '-';
      out += std::to_string(cells[j]);
    }
    i = j + 1;
  }
  return out;
}

std::vector<int> parse_array_spec(const std::string& spec) {
  std::string s = spec;
  if (!s.empty() && s.front() == '[') s.erase(0, 1);
  if (!s.empty() && s.back() == ']') s.pop_back();
  s = s.substr(0, s.find('%'));
  std::vector<int> out;
  auto bad = [&] { return UsageError("not a Slurm array task list: '" + spec + "'"); };
  for (const std::string& part : split(s, ',')) {
    const auto colon = split(part, ':');
    if (colon.size() > 2) throw bad();
    const auto range = split(colon[0], '-');
    if (range.size() > 2) throw bad();
    const auto a = number(range[0]);
    const auto b = range.size() == 2 ? number(range[1]) : a;
    const auto step = colon.size() == 2 ? number(colon[1]) : std::optional<int64_t>(1);
    if (!a || !b || !step || *step == 0 || *b < *a || *b - *a > 10'000'000) throw bad();
    for (int64_t k = *a; k <= *b; k += *step) out.push_back(static_cast<int>(k));
  }
  return out;
}

std::string sbatch_script(const ScriptInputs& in, const Options& o) {
  if (in.cells.empty()) throw std::logic_error("slurm: a script needs at least one cell");
  const int lead = signal_lead_s(o);
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# finerl grid, plan " << in.plan_name << ": " << in.cells.size()
    << " cells as one Slurm array job (array index = cell index).\n"
    << "# Written by: " << in.command << "\n"
    << "# Each task runs its cell through `finerl grid --cell`, which starts it, resumes it from its "
       "checkpoint,\n"
    << "# or skips it when it is finished. The SIGUSR1 that --signal asks for ahead of the time limit "
       "reaches\n"
    << "# this shell only (B:); it is passed on, the trainer checkpoints and stops (exit 130).\n";
  s << "#SBATCH --job-name=" << shell_quote("finerl-" + in.plan_name) << "\n"
    << "#SBATCH --array=" << array_spec(in.cells);
  if (o.max_parallel) s << "%" << *o.max_parallel;
  s << "\n"
    << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n"
    << "#SBATCH --output=" << in.log_dir << "/%A_%a.out\n"
    << "#SBATCH --open-mode=append\n"
    << "#SBATCH --signal=B:USR1@" << lead << "\n"
    << "#SBATCH " << (o.requeue ? "--requeue" : "--no-requeue") << "\n";
  if (o.time) s << "#SBATCH --time=" << *o.time << "\n";
  if (o.partition) s << "#SBATCH --partition=" << *o.partition << "\n";
  if (o.mem) s << "#SBATCH --mem=" << *o.mem << "\n";
  for (const auto& a : o.sbatch_args) s << "#SBATCH " << a << "\n";
  std::string cmd = shell_quote(in.exe) + " grid --plan " + shell_quote(in.plan_path) + " --out " +
                    shell_quote(in.out_dir) + " --cell \"$cell\" --threads " +
                    std::to_string(o.cpus_per_task);
  if (in.scale != 1.0) {
    char buf[64];  // the shortest text that reads back as the same double
    const auto end = std::to_chars(buf, buf + sizeof buf, in.scale).ptr;
    cmd += " --scale " + std::string(buf, end);
  }
  if (in.retry_failed) cmd += " --retry-failed";
  s << "\nset -u\n"
    << "requeue=" << (o.requeue ? 1 : 0) << "\n"
    << "cell=${SLURM_ARRAY_TASK_ID:?this is a Slurm array job script: submit it with sbatch}\n"
    << "echo \"[slurm] job ${SLURM_ARRAY_JOB_ID}_${cell} on $(hostname), restart ${SLURM_RESTART_COUNT:-0}, "
       "$(date '+%F %T')\"\n"
    << cmd << " &\n"
    << "pid=$!\n"
    << "warned=0\n"
    << "trap 'warned=1; kill -USR1 \"$pid\" 2>/dev/null' USR1\n"
    << "trap 'kill -TERM \"$pid\" 2>/dev/null' TERM\n"
    << "trap 'kill -INT \"$pid\" 2>/dev/null' INT\n"
    << "# A trap interrupts `wait` (status > 128) while the cell is still writing its checkpoint: wait "
       "again.\n"
    << "while :; do\n"
    << "  wait \"$pid\"; rc=$?\n"
    << "  if [ \"$rc\" -gt 128 ] && kill -0 \"$pid\" 2>/dev/null; then continue; fi\n"
    << "  if [ \"$rc\" -gt 128 ]; then wait \"$pid\" 2>/dev/null; r=$?; [ \"$r\" -ne 127 ] && rc=$r; fi\n"
    << "  break\n"
    << "done\n"
    << "# Stopped ahead of the time limit with its checkpoint: back into the queue, to resume there.\n"
    << "if [ \"$rc\" -eq 130 ] && [ \"$warned\" -eq 1 ] && [ \"$requeue\" -eq 1 ]; then\n"
    << "  echo \"[slurm] cell $cell checkpointed ahead of the time limit: requeueing "
       "${SLURM_ARRAY_JOB_ID}_${cell}\"\n"
    << "  scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${cell}\"\n"
    << "fi\n"
    << "echo \"[slurm] cell $cell exit $rc, $(date '+%F %T')\"\n"
    << "exit \"$rc\"\n";
  return s.str();
}

std::string record_path(const std::string& out_dir) {
  return (fs::path(out_dir) / ".grid" / "slurm.json").string();
}

std::optional<Record> load_record(const std::string& out_dir) {
  const std::string path = record_path(out_dir);
  std::ifstream in(path);
  if (!in) return std::nullopt;
  Record r;
  try {
    const auto j = nlohmann::json::parse(in);
    r.plan_path = j.at("plan").get<std::string>();
    r.scale = j.value("scale", 1.0);
    const auto& o = j.at("options");
    if (o.contains("partition")) r.options.partition = o["partition"].get<std::string>();
    if (o.contains("time")) r.options.time = o["time"].get<std::string>();
    if (o.contains("mem")) r.options.mem = o["mem"].get<std::string>();
    if (o.contains("max_parallel")) r.options.max_parallel = o["max_parallel"].get<int>();
    if (o.contains("signal_before_s")) r.options.signal_before_s = o["signal_before_s"].get<int>();
    r.options.cpus_per_task = o.value("cpus_per_task", 1);
    r.options.requeue = o.value("requeue", false);
    r.options.sbatch_args = o.value("sbatch_args", std::vector<std::string>{});
    for (const auto& s : j.at("submissions"))
      r.submissions.push_back({s.at("job_id").get<std::string>(), s.value("array", ""), s.value("script", ""),
                               s.value("submitted_at", ""), s.at("cells").get<std::vector<int>>()});
  } catch (const nlohmann::json::exception& e) {
    throw IoError(path + " is not a finerl Slurm record (" + e.what() +
                  "); move it away to start the bookkeeping afresh");
  }
  return r;
}

void save_record(const std::string& out_dir, const Record& r) {
  nlohmann::ordered_json o;
  if (r.options.partition) o["partition"] = *r.options.partition;
  if (r.options.time) o["time"] = *r.options.time;
  if (r.options.mem) o["mem"] = *r.options.mem;
  if (r.options.max_parallel) o["max_parallel"] = *r.options.max_parallel;
  if (r.options.signal_before_s) o["signal_before_s"] = *r.options.signal_before_s;
  o["cpus_per_task"] = r.options.cpus_per_task;
  o["requeue"] = r.options.requeue;
  o["sbatch_args"] = r.options.sbatch_args;
  nlohmann::ordered_json subs = nlohmann::ordered_json::array();
  for (const auto& s : r.submissions)
    subs.push_back({{"job_id", s.job_id},
                    {"array", s.array},
                    {"cells", s.cells},
                    {"script", s.script},
                    {"submitted_at", s.submitted_at}});
  nlohmann::ordered_json j = {
      {"plan", r.plan_path}, {"scale", r.scale}, {"options", o}, {"submissions", subs}};
  write_file_atomic(record_path(out_dir), j.dump(2) + "\n");
}

std::map<int, std::string> latest_task_of_cells(const Record& r) {
  std::map<int, std::string> out;
  for (const auto& s : r.submissions)
    for (int c : s.cells) out[c] = s.job_id + "_" + std::to_string(c);
  return out;
}

std::map<std::string, TaskState> parse_squeue(const std::string& text) {
  std::map<std::string, TaskState> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto f = split(trim(line), '|');
    if (f.size() < 3) continue;
    add_row(out, f[0], TaskState{trim(f[1]), trim(f[2]) == "None" ? "" : trim(f[2]), "", "squeue"});
  }
  return out;
}

std::map<std::string, TaskState> parse_sacct(const std::string& text) {
  std::map<std::string, TaskState> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto f = split(trim(line), '|');
    if (f.size() < 3) continue;
    add_row(out, f[0], TaskState{trim(f[1]), "", trim(f[2]), "sacct"});
  }
  return out;
}

bool is_queued(const std::string& state) {
  static const std::set<std::string> q{"PENDING", "REQUEUED", "REQUEUE_HOLD", "REQUEUE_FED", "RESV_DEL_HOLD"};
  return q.count(first_word(state)) > 0;
}

bool is_running(const std::string& state) {
  static const std::set<std::string> r{"RUNNING", "COMPLETING", "CONFIGURING", "SUSPENDED",
                                       "STOPPED", "SIGNALING",  "STAGE_OUT",   "RESIZING"};
  return r.count(first_word(state)) > 0;
}

CommandResult run_command(const std::vector<std::string>& argv) {
  CommandResult r;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw IoError(std::string("slurm: pipe failed: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
  std::vector<std::string> copy = argv;
  std::vector<char*> args;
  for (auto& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[1]);
  if (err != 0) {
    ::close(fds[0]);
    r.rc = 127;
    r.missing = err == ENOENT;
    r.out = argv[0] + ": " + std::strerror(err);
    return r;
  }
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    r.out.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

Query query_jobs(const std::vector<std::string>& job_ids) {
  Query q;
  if (job_ids.empty()) return q;
  std::vector<std::string> notes;
  // One squeue per job: for a single job id that slurmctld no longer knows (ended more than MinJobAge ago)
  // squeue fails with "Invalid job id", which only means: ask sacct.
  q.squeue_ok = true;
  for (const auto& id : job_ids) {
    const CommandResult r = run_command({"squeue", "-h", "-r", "-t", "all", "-j", id, "-o", "%i|%T|%r"});
    if (r.rc == 0) {
      for (auto& [k, v] : parse_squeue(r.out)) q.tasks[k] = v;
    } else if (r.out.find("Invalid job id") == std::string::npos) {
      q.squeue_ok = false;
      notes.push_back(r.missing ? "squeue not found on PATH"
                                : "squeue failed (" + trim(r.out.substr(0, r.out.find('\n'))) + ")");
      break;
    }
  }
  std::string ids;
  for (const auto& id : job_ids) ids += (ids.empty() ? "" : ",") + id;
  const CommandResult r = run_command({"sacct", "-n", "-P", "-X", "-j", ids, "-o", "JobID,State,ExitCode"});
  if (r.rc == 0) {
    q.sacct_ok = true;
    for (auto& [k, v] : parse_sacct(r.out)) q.tasks.emplace(k, v);  // squeue's live view wins
  } else {
    const std::string why = r.missing ? "not found on PATH" : trim(r.out.substr(0, r.out.find('\n')));
    notes.push_back("sacct is unavailable (" + why +
                    "): the states of ended tasks come from squeue while slurmctld still lists them "
                    "(MinJobAge) and from each run folder's status.json");
  }
  for (const auto& n : notes) q.note += (q.note.empty() ? "" : "; ") + n;
  return q;
}

CellView classify_cell(const RunStatus& run, bool lock_held, const TaskState* task) {
  const std::string slurm = task ? task->state + (task->exit_code.empty() || task->exit_code == "0:0"
                                                      ? ""
                                                      : " (exit " + task->exit_code + ")")
                                 : "";
  auto with_slurm = [&](std::string why) {
    if (slurm.empty()) return why;
    return why.empty() ? "Slurm: " + slurm : "Slurm: " + slurm + "; " + why;
  };
  auto at_step = [&] { return run.env_step >= 0 ? " at env step " + std::to_string(run.env_step) : ""; };
  if (run.state == "finished") return {"done", ""};
  if (task && is_running(task->state))
    return {"running", first_word(task->state) == "RUNNING" ? "" : "Slurm: " + task->state};
  if (task && is_queued(task->state)) {
    std::string why = first_word(task->state) == "PENDING" ? "" : task->state;
    if (!task->reason.empty()) why += (why.empty() ? "" : ", ") + task->reason;
    return {"pending", why};
  }
  if (lock_held) return {"running", task ? "its lock is held (outside the recorded Slurm jobs)" : ""};
  if (run.state == "failed") {
    std::string err = run.error;
    if (err.size() > 160) err = err.substr(0, 157) + "...";
    return {"failed", with_slurm(err + at_step() + "; --retry-failed reruns it from scratch")};
  }
  static const std::set<std::string> failures{"FAILED",    "OUT_OF_MEMORY", "NODE_FAIL",
                                              "BOOT_FAIL", "DEADLINE",      "SPECIAL_EXIT"};
  const bool slurm_failed = task && failures.count(first_word(task->state)) > 0 && run.state != "interrupted";
  if (slurm_failed && task->exit_code != "130:0")
    return {"failed", with_slurm(run.checkpoint ? "the next submission resumes it from its checkpoint"
                                                : "no checkpoint: the next submission restarts it")};
  if (run.exists) {
    std::string why;
    if (run.state == "interrupted")
      why = "stopped by " + (run.signal.empty() ? std::string("a signal") : run.signal) + at_step() +
            " with a checkpoint";
    else if (run.checkpoint)
      why = "ended without a clean stop; resumes from its last checkpoint" + at_step();
    else
      why = "no checkpoint yet: restarts from scratch";
    return {"stopped", with_slurm(why)};
  }
  return {"new", with_slurm("")};
}

std::string submit(const std::string& script_path) {
  const CommandResult r = run_command({"sbatch", "--parsable", script_path});
  if (r.missing)
    throw IoError(
        "sbatch not found on PATH: --backend slurm needs Slurm's client commands (sbatch, squeue, scontrol; "
        "Debian package slurm-client) on the machine that submits");
  if (r.rc != 0)
    throw IoError("sbatch " + script_path + " failed (exit " + std::to_string(r.rc) + "): " + trim(r.out));
  // --parsable: "<job id>[;<cluster>]" on the last line (warnings may come before it).
  std::string last;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (!trim(line).empty()) last = trim(line);
  const std::string id = last.substr(0, last.find(';'));
  if (!all_digits(id)) throw IoError("sbatch " + script_path + ": no job id in its output: " + trim(r.out));
  return id;
}

}  // namespace finerl::slurm
