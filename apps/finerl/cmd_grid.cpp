// finerl grid --plan PLAN.yaml [--jobs N] [--list] [--status] [--cell K] [--scale F] [--out DIR]
//             [--backend local|slurm [--partition X --time T --cpus-per-task C --mem M --max-parallel K
//              --sbatch-arg A --requeue --signal-before S --dry-run] | --resubmit]
// Expands a plan into cells, checks every cell's config by `finerl train`'s rules (run_setup.hpp: check_run),
// then runs them as child `finerl train` processes (src/train/grid.cpp), or submits them as one Slurm array job
// whose tasks run `finerl grid --cell K` (slurm.hpp, docs/cluster.md). --status reports every cell.
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "commands.hpp"
#include "finerl/algo/presets.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"
#include "finerl/train/grid.hpp"
#include "finerl/train/plan.hpp"
#include "help_text.hpp"
#include "run_setup.hpp"
#include "slurm.hpp"

namespace finerl::cli {
namespace {

struct GridArgs {
  std::string plan, out;
  int jobs = 1, threads = 0;
  bool list = false, retry_failed = false, status = false;
  std::vector<int> cells;
  double scale = 1.0;
  // Slurm backend. The "given" flags say which options were typed: --resubmit takes the others from the
  // record of the last submission.
  std::string backend = "local";
  bool resubmit = false, dry_run = false, requeue = false;
  std::string partition, time, mem;
  int cpus_per_task = 0, max_parallel = 0, signal_before = 0;
  std::vector<std::string> sbatch_args;
  bool jobs_given = false;
  std::vector<std::string> slurm_flags_given;
};

std::string default_out(const Plan& plan) {
  if (plan.scale == 1.0) return "runs/" + plan.name;
  std::ostringstream s;
  s << "runs/" << plan.name << "-scale" << plan.scale;
  return s.str();
}

std::string self_exe() {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw IoError("grid: cannot resolve /proc/self/exe: " + ec.message());
  return p.string();
}

// --scale also shrinks the learning start a cell's preset gives (e.g. acerac/tnnls: 1e4 base steps), unless
// the plan sets one itself: `--set <algo>.learning_starts=<base x scale>` (a base value; the agent multiplies
// by d).
void scale_preset_learning_starts(Plan& plan) {
  if (plan.scale == 1.0) return;
  for (auto& c : plan.cells) {
    if (c.preset.empty()) continue;
    const std::string key = c.algo + ".learning_starts";
    bool set_by_plan = false;
    for (const auto& [k, v] : c.sets) set_by_plan = set_by_plan || k == key;
    if (set_by_plan) continue;
    Config preset;
    try {
      preset = preset_config(c.preset, c.env, c.time_divisor);
    } catch (const Error&) {
      continue;  // an unknown preset: validate_cells reports it with the cell
    }
    if (!preset.has(key)) continue;
    const double base = preset.get_double(key, 0.0);
    c.sets.emplace_back(key, std::to_string(static_cast<int64_t>(std::llround(base * plan.scale))));
  }
}

// The flags of `finerl train` from the arguments train_args() gives a cell (what the child will be run with).
NewRunFlags train_flags(const std::vector<std::string>& args) {
  NewRunFlags f;
  if (args.size() % 2 != 0) throw std::logic_error("grid: train_args() gave an odd number of arguments");
  for (size_t i = 0; i < args.size(); i += 2) {
    const std::string &k = args[i], &v = args[i + 1];
    if (k == "--algo") {
      f.algo = v;
    } else if (k == "--env") {
      f.env = v;
    } else if (k == "--time-divisor") {
      f.time_divisor = v;
    } else if (k == "--seed") {
      f.seed = v;
    } else if (k == "--steps") {
      f.steps = v;
    } else if (k == "--threads") {
      f.threads = v;
    } else if (k == "--preset") {
      f.preset = v;
    } else if (k == "--set") {
      f.sets.push_back(v);
    } else if (k != "--out") {
      throw std::logic_error("grid: train_args() gave " + k + ", which train_flags() does not know");
    }
  }
  return f;
}

// Checks each cell's whole config by `finerl train`'s own rules (check_run: algo, preset, env, every key and
// range) before any cell runs; builds each cell's envs and agent but trains nothing. Every bad cell is listed
// in one ConfigError (exit code 2). Cells that differ only in their seed (and folder) share one check:
// nothing check_run reads depends on the seed except run.seed's range, which parse_plan enforces. Building an
// agent allocates its replay buffer (1-2 GB for d = 10 cells), so this saves most of the time on big plans.
void validate_cells(const Plan& plan, const std::vector<int>& cells, const std::string& out_dir, int threads,
                    const std::string& plan_path) {
  struct Check {
    const PlanCell* cell;
    std::string dir, key;  // key: the train arguments without the seed and the folder
    NewRunFlags flags;
  };
  std::vector<Check> checks;
  std::map<std::string, std::string> error_of;  // key -> error ("" = valid)
  for (int k : cells) {
    Check ch{&plan.cells[static_cast<size_t>(k)], "", "", {}};
    ch.dir = (std::filesystem::path(out_dir) / ch.cell->name).string();
    const std::vector<std::string> args = train_args(*ch.cell, ch.dir, threads);
    ch.flags = train_flags(args);
    for (size_t i = 0; i < args.size(); ++i)
      ch.key += (i > 0 && (args[i - 1] == "--seed" || args[i - 1] == "--out") ? "" : args[i]) + "\n";
    error_of.emplace(ch.key, "");
    checks.push_back(std::move(ch));
  }
  if (error_of.size() > 8)  // seconds to a minute (replay buffers): say what is going on
    std::fprintf(stderr, "[grid] checking the configs of %zu cells (%zu distinct up to the seed) ...\n",
                 cells.size(), error_of.size());
  std::set<std::string> done;
  std::vector<std::string> bad;
  for (const Check& ch : checks) {
    std::string& error = error_of[ch.key];
    if (done.insert(ch.key).second) {
      try {
        Config cfg = new_run_config(ch.flags);
        check_run(cfg, ch.dir);
      } catch (const std::exception& e) {
        error = e.what();
        if (error.empty()) error = "rejected (no message)";
      }
    }
    if (!error.empty())
      bad.push_back("cell " + std::to_string(ch.cell->index) + " " + ch.cell->name + ": " + error);
  }
  if (bad.empty()) return;
  std::string msg = "plan " + plan_path + ": " + std::to_string(bad.size()) + " of " +
                    std::to_string(cells.size()) +
                    " cells would be rejected by finerl train; nothing was run:";
  for (const auto& b : bad) msg += "\n  " + b;
  throw ConfigError(msg);
}

std::string now_iso() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S%z", &tm);
  return buf;
}

std::string absolute(const std::string& p) {
  return std::filesystem::absolute(p).lexically_normal().string();
}

std::string scale_text(double scale) {
  std::ostringstream s;
  s << scale;
  return s.str();
}

// The Slurm options of this submission: the record's (for --resubmit) overridden by the flags typed now.
slurm::Options submission_options(const GridArgs& a, const std::optional<slurm::Record>& rec) {
  slurm::Options o;
  if (a.resubmit && rec) o = rec->options;
  auto given = [&](const char* f) {
    return std::find(a.slurm_flags_given.begin(), a.slurm_flags_given.end(), f) != a.slurm_flags_given.end();
  };
  if (given("--partition")) o.partition = a.partition;
  if (given("--time")) o.time = a.time;
  if (given("--mem")) o.mem = a.mem;
  if (given("--cpus-per-task")) o.cpus_per_task = a.cpus_per_task;
  if (given("--max-parallel")) o.max_parallel = a.max_parallel;
  if (given("--signal-before")) o.signal_before_s = a.signal_before;
  if (given("--sbatch-arg")) o.sbatch_args = a.sbatch_args;
  if (a.requeue) o.requeue = true;
  if (a.threads > 0) {  // a Slurm cell runs with --threads = --cpus-per-task
    if (given("--cpus-per-task") && a.cpus_per_task != a.threads)
      throw UsageError("--threads " + std::to_string(a.threads) + " and --cpus-per-task " +
                       std::to_string(a.cpus_per_task) +
                       " differ: on Slurm a cell runs with as many threads as it has CPUs; give one of them");
    if (!given("--cpus-per-task")) o.cpus_per_task = a.threads;
  }
  if (o.partition) slurm::check_partition(*o.partition);
  if (o.time) slurm::parse_time_limit(*o.time);
  if (o.mem) slurm::check_mem(*o.mem);
  for (const auto& s : o.sbatch_args) slurm::check_sbatch_arg(s);
  slurm::signal_lead_s(o);  // --signal-before against --time
  return o;
}

// Slurm's view of the recorded jobs (empty without a record).
slurm::Query query_record(const std::optional<slurm::Record>& rec) {
  if (!rec) return {};
  std::vector<std::string> ids;
  for (const auto& s : rec->submissions)
    if (std::find(ids.begin(), ids.end(), s.job_id) == ids.end()) ids.push_back(s.job_id);
  return slurm::query_jobs(ids);
}

const slurm::TaskState* task_of(int cell, const std::map<int, std::string>& latest, const slurm::Query& q) {
  const auto it = latest.find(cell);
  if (it == latest.end()) return nullptr;
  const auto t = q.tasks.find(it->second);
  return t == q.tasks.end() ? nullptr : &t->second;
}

int submit_to_slurm(const GridArgs& a, const Plan& plan, const std::vector<int>& cells,
                    const std::string& out_dir) {
  const std::string out = absolute(out_dir);
  std::optional<slurm::Record> rec = slurm::load_record(out);
  if (a.resubmit && !rec)
    throw UsageError("--resubmit: " + slurm::record_path(out) +
                     " does not exist: nothing of this plan was submitted to " + out +
                     " yet (submit with --backend slurm; check --out and --scale)");
  if (rec && rec->scale != plan.scale)
    throw UsageError("--scale " + scale_text(plan.scale) + ": the cells in " + out +
                     " were submitted with --scale " + scale_text(rec->scale) +
                     "; give the same --scale (or another --out)");
  const slurm::Options opt = submission_options(a, rec);
  validate_cells(plan, cells, out, opt.cpus_per_task, a.plan);

  const slurm::Query q = query_record(rec);
  if (rec && !q.squeue_ok)
    throw IoError("cannot tell which cells are still queued: " + q.note +
                  "; --backend slurm needs Slurm's client commands (Debian package slurm-client)");
  const auto latest = rec ? slurm::latest_task_of_cells(*rec) : std::map<int, std::string>{};
  std::vector<int> todo;
  int done = 0, queued = 0, failed = 0, busy = 0;
  for (int k : cells) {
    const PlanCell& c = plan.cells[static_cast<size_t>(k)];
    const std::string dir = (std::filesystem::path(out) / c.name).string();
    const CellState st = inspect_cell(dir, c.steps);  // a folder of another budget is an error here already
    const slurm::TaskState* t = task_of(k, latest, q);
    if (st == CellState::finished) {
      ++done;
    } else if (st == CellState::failed && !a.retry_failed) {
      ++failed;
      std::printf("[grid] FAILED   %s (status.json; --retry-failed submits it again, from scratch)\n",
                  c.name.c_str());
    } else if (t && (slurm::is_queued(t->state) || slurm::is_running(t->state))) {
      ++queued;
    } else if (cell_lock_held(out, c.name)) {
      ++busy;
      std::printf("[grid] busy     %s (another grid process runs it)\n", c.name.c_str());
    } else {
      todo.push_back(k);
    }
  }
  std::printf(
      "[grid] %s: %zu cells: %d done, %d queued or running in Slurm, %d failed, %d busy, %zu to submit\n",
      plan.name.c_str(), cells.size(), done, queued, failed, busy, todo.size());
  if (todo.empty()) {
    std::printf("[grid] nothing to submit\n");
    return 0;
  }
  // The array index is the cell index, and Slurm refuses indices >= MaxArraySize (1001 by default).
  if (!a.dry_run) {
    const slurm::CommandResult cfg = slurm::run_command({"scontrol", "show", "config"});
    const size_t at = cfg.rc == 0 ? cfg.out.find("MaxArraySize") : std::string::npos;
    if (at != std::string::npos) {
      const size_t eq = cfg.out.find('=', at);
      const long max_size = eq == std::string::npos ? 0 : std::strtol(cfg.out.c_str() + eq + 1, nullptr, 10);
      if (max_size > 0 && todo.back() >= max_size)
        throw UsageError("cell " + std::to_string(todo.back()) +
                         " is beyond this cluster's MaxArraySize = " + std::to_string(max_size) +
                         " (array indices are cell indices): submit the cells below it, or ask for a larger "
                         "MaxArraySize");
    }
  }
  const std::filesystem::path log_dir = std::filesystem::path(out) / ".grid" / "slurm";
  std::filesystem::create_directories(log_dir);
  const size_t number = rec ? rec->submissions.size() + 1 : 1;
  const std::string script = (log_dir / ("submit-" + std::to_string(number) + ".sbatch")).string();
  slurm::ScriptInputs in;
  in.exe = self_exe();
  in.plan_path = absolute(a.plan);
  in.out_dir = out;
  in.plan_name = plan.name;
  in.scale = plan.scale;
  in.retry_failed = a.retry_failed;
  in.cells = todo;
  in.log_dir = log_dir.string();
  in.command = "finerl grid --plan " + shell_quote(in.plan_path) + " --out " + shell_quote(out) +
               (plan.scale != 1.0 ? " --scale " + scale_text(plan.scale) : "") +
               (a.resubmit ? " --resubmit" : " --backend slurm") + " (submission " + std::to_string(number) +
               ")";
  write_file_atomic(script, slurm::sbatch_script(in, opt));
  ::chmod(script.c_str(), 0755);
  if (a.dry_run) {
    std::printf("[grid] wrote %s (--dry-run: not submitted); submit it with: sbatch %s\n", script.c_str(),
                shell_quote(script).c_str());
    return 0;
  }
  const std::string job = slurm::submit(script);
  slurm::Record r = rec ? *rec : slurm::Record{};
  r.plan_path = in.plan_path;
  r.scale = plan.scale;
  r.options = opt;
  r.submissions.push_back({job, slurm::array_spec(todo), script, now_iso(), todo});
  slurm::save_record(out, r);
  std::printf(
      "[grid] submitted job %s: %zu cells (array %s), %d CPUs each; script %s, logs %s/%s_<cell>.out\n",
      job.c_str(), todo.size(), slurm::array_spec(todo).c_str(), opt.cpus_per_task, script.c_str(),
      log_dir.c_str(), job.c_str());
  std::printf("[grid] follow it with: finerl grid --plan %s --out %s%s --status\n",
              shell_quote(a.plan).c_str(), shell_quote(out_dir).c_str(),
              plan.scale != 1.0 ? (" --scale " + scale_text(plan.scale)).c_str() : "");
  return 0;
}

int print_status(const GridArgs& a, const Plan& plan, const std::vector<int>& cells, const std::string& out) {
  const std::optional<slurm::Record> rec = slurm::load_record(out);
  const slurm::Query q = query_record(rec);
  const auto latest = rec ? slurm::latest_task_of_cells(*rec) : std::map<int, std::string>{};
  size_t name_w = 4;
  for (int k : cells) name_w = std::max(name_w, plan.cells[static_cast<size_t>(k)].name.size());
  std::string backend = "local";
  if (rec) {
    backend = "slurm, " + std::to_string(rec->submissions.size()) + " submission(s), jobs";
    for (const auto& s : rec->submissions) backend += " " + s.job_id;
  }
  std::printf("# plan %s (%s): %zu cells, out %s, backend %s\n", plan.name.c_str(), a.plan.c_str(),
              cells.size(), out.c_str(), backend.c_str());
  std::printf("%-5s %-*s %-8s %-23s %-16s %s\n", "cell", static_cast<int>(name_w), "name", "state",
              "env step", rec ? "slurm task" : "", "reason");
  std::map<std::string, int> counts;
  for (int k : cells) {
    const PlanCell& c = plan.cells[static_cast<size_t>(k)];
    const std::string dir = (std::filesystem::path(out) / c.name).string();
    const RunStatus run = read_run_status(dir);
    const slurm::TaskState* t = task_of(k, latest, q);
    slurm::CellView v = slurm::classify_cell(run, cell_lock_held(out, c.name), t);
    if (run.exists && run.total_steps >= 0 && run.total_steps != c.steps) {
      v.state = "failed";
      v.reason = "a run of " + std::to_string(run.total_steps) + " steps, but the cell has " +
                 std::to_string(c.steps) + " (another --scale?)";
    }
    ++counts[v.state];
    const std::string step =
        (run.env_step >= 0 ? std::to_string(run.env_step) : std::string("-")) + "/" + std::to_string(c.steps);
    std::string task;
    if (const auto it = latest.find(k); it != latest.end()) task = it->second;
    char row[512];
    std::snprintf(row, sizeof row, "%-5d %-*s %-8s %-23s %-16s ", c.index, static_cast<int>(name_w),
                  c.name.c_str(), v.state.c_str(), step.c_str(), task.c_str());
    std::string text = row + v.reason;
    text.erase(text.find_last_not_of(' ') + 1);
    std::printf("%s\n", text.c_str());
  }
  std::string line;
  for (const auto& s : slurm::cell_states())
    line += (line.empty() ? "" : ", ") + std::to_string(counts[s]) + " " + s;
  std::printf("# %s\n", line.c_str());
  if (!q.note.empty()) std::printf("# note: %s\n", q.note.c_str());
  return 0;
}

int run(const GridArgs& a) {
  Plan plan = load_plan(a.plan, a.scale);
  scale_preset_learning_starts(plan);
  GridOptions opt;
  opt.out_dir = a.out.empty() ? default_out(plan) : a.out;
  opt.exe = self_exe();
  opt.jobs = a.jobs;
  opt.threads = a.threads;
  opt.retry_failed = a.retry_failed;
  std::vector<int> cells = a.cells;
  for (int k : cells)
    if (k < 0 || k >= static_cast<int>(plan.cells.size()))
      throw UsageError("--cell " + std::to_string(k) + " is out of range: the plan has cells 0.." +
                       std::to_string(plan.cells.size() - 1));
  if (cells.empty())
    for (const auto& c : plan.cells) cells.push_back(c.index);
  if (a.status) return print_status(a, plan, cells, opt.out_dir);
  if (a.backend == "slurm" || a.resubmit) return submit_to_slurm(a, plan, cells, opt.out_dir);
  const int threads = opt.threads > 0 ? opt.threads : threads_per_job(opt.jobs, available_cores());
  validate_cells(plan, cells, opt.out_dir, threads, a.plan);
#if defined(__GLIBC__)
  malloc_trim(0);  // the checks' freed heap (kept by nn::configure_allocator's trim threshold) goes back
#endif
  if (a.list) {
    std::printf("# plan %s (%s): %zu cells, out %s\n", plan.name.c_str(), a.plan.c_str(), plan.cells.size(),
                opt.out_dir.c_str());
    if (!plan.description.empty()) std::printf("# %s\n", plan.description.c_str());
    for (int k : cells) {
      const PlanCell& c = plan.cells[static_cast<size_t>(k)];
      const std::string dir = (std::filesystem::path(opt.out_dir) / c.name).string();
      std::string state;
      try {
        state = to_string(inspect_cell(dir, c.steps));
      } catch (const UsageError&) {
        state = "mismatch";
      }
      std::string cmd = "finerl train";
      for (const auto& s : train_args(c, dir, threads)) cmd += " " + shell_quote(s);
      std::printf("%d\t%s\t%s\t%s\n", c.index, c.name.c_str(), state.c_str(), cmd.c_str());
    }
    return 0;
  }
  return run_grid(plan, cells, opt).exit_code();
}

// Flags that do not go together, named in the message.
void check_flag_combinations(const GridArgs& a) {
  const bool slurm = a.backend == "slurm" || a.resubmit;
  if (a.status && (a.list || a.resubmit || a.backend == "slurm" || !a.slurm_flags_given.empty()))
    throw UsageError(
        "--status only reports: give it without --list, --backend, --resubmit and the Slurm options");
  if (a.list && slurm)
    throw UsageError(
        "--list prints the cells; submit without it (or --dry-run writes the sbatch script only)");
  if (slurm && a.jobs_given)
    throw UsageError(
        "--jobs is the local backend's parallelism; on Slurm use --max-parallel K (the array's %K)");
  if (!slurm && !a.slurm_flags_given.empty())
    throw UsageError(a.slurm_flags_given.front() + " applies to --backend slurm (or --resubmit)");
}

// --scale: a finite number > 0 (CLI::PositiveNumber names its range with 300-digit numbers and lets NaN
// through).
std::string check_scale(std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || !(v > 0.0))
    return text + " is out of range: must be a finite number > 0 (e.g. 0.1)";
  return {};
}

const CommandRegistrar reg{
    {"grid", "Run an experiment plan (algos x envs x divisors x seeds) as parallel, resumable train runs", 40,
     [](CLI::App& sub) {
       auto a = std::make_shared<GridArgs>();
       const GridArgs def;
       std::ostringstream scale_default;
       scale_default << def.scale;
       sub.add_option("--plan", a->plan, "Plan YAML (see plans/ and docs/reproduce.md)")->required();
       sub.add_option("--jobs,-j", a->jobs,
                      "Cells run in parallel (threads per cell = cores / jobs) [default: " +
                          std::to_string(def.jobs) + "]")
           ->check(CLI::Range(1, 1024));
       sub.add_option("--threads", a->threads, "Threads per cell [default: cores / jobs, at least 1]")
           ->check(CLI::Range(1, 1024));
       sub.add_flag("--list", a->list,
                    "Check every cell's config, print the cells (index, name, state, command) and exit");
       sub.add_option(
           "--cell", a->cells,
           "Run only these cell indices (repeatable; for cluster array jobs) [default: all cells]");
       sub.add_option(
              "--scale", a->scale,
              "Multiply every budget (steps, eval interval, learning start) by F, a finite number > 0 "
              "[default: " +
                  scale_default.str() + "]")
           ->check(CLI::Validator(check_scale, ""));
       sub.add_option("--out", a->out, "Folder of the run folders [default: runs/<plan name>[-scale<F>]]");
       sub.add_flag("--retry-failed", a->retry_failed, "Rerun cells whose status is failed (from scratch)");
       sub.add_flag("--status", a->status,
                    "Print every cell's state (done, running, pending, stopped, failed, new) with the reason "
                    "and the counts, from the run folders and, for Slurm submissions, squeue and sacct");
       sub.add_option(
              "--backend", a->backend,
              with_default("Where the cells run: local (child processes, --jobs) or slurm (one sbatch "
                           "array job, one task per cell; docs/cluster.md)",
                           def.backend))
           ->check(CLI::IsMember({"local", "slurm"}));
       sub.add_flag("--resubmit", a->resubmit,
                    "Slurm: submit again every cell that is not done, queued, running or failed, with the "
                    "options of the last submission (flags given now override them); the cells resume");
       std::vector<CLI::Option*> slurm_opts{
           sub.add_option("--partition", a->partition,
                          "Slurm: partition (sbatch --partition) [default: "
                          "the cluster's]"),
           sub.add_option("--time", a->time,
                          "Slurm: time limit per cell, [D-]HH:MM:SS or Slurm's M, M:S, D-H, D-H:M "
                          "(sbatch --time) [default: the partition's]"),
           sub.add_option("--cpus-per-task", a->cpus_per_task,
                          "Slurm: CPUs per cell, also its --threads [default: --threads, else 1]")
               ->check(CLI::Range(1, 1024)),
           sub.add_option("--mem", a->mem,
                          "Slurm: memory per cell, e.g. 4G (sbatch --mem) [default: the "
                          "cluster's]"),
           sub.add_option("--max-parallel", a->max_parallel,
                          "Slurm: at most K cells at once (the array's %K) [default: no limit]")
               ->check(CLI::Range(1, 1000000)),
           sub.add_option(
                  "--signal-before", a->signal_before,
                  "Slurm: seconds before the time limit at which a cell is told to checkpoint and stop "
                  "(SIGUSR1) [default: 300, or a quarter of a --time under 20 min]")
               ->check(CLI::Range(10, 65535)),
           sub.add_option("--sbatch-arg", a->sbatch_args,
                          "Slurm: one more sbatch option for the script, e.g. --sbatch-arg=--account=proj "
                          "(repeatable)"),
           sub.add_flag("--requeue", a->requeue,
                        "Slurm: let Slurm requeue preempted cells, and requeue a cell that checkpointed "
                        "ahead of its time limit (sbatch --requeue)"),
           sub.add_flag("--dry-run", a->dry_run,
                        "Slurm: write the sbatch script and print it, submit nothing")};
       sub.footer(grid_help_footer());
       CLI::Option* jobs_opt = sub.get_option("--jobs");
       return std::function<int()>([a, slurm_opts, jobs_opt] {
         a->jobs_given = jobs_opt->count() > 0;
         a->slurm_flags_given.clear();
         for (const CLI::Option* o : slurm_opts)
           if (o->count() > 0) a->slurm_flags_given.push_back(o->get_name());
         check_flag_combinations(*a);
         return run(*a);
       });
     }}};

}  // namespace
}  // namespace finerl::cli
