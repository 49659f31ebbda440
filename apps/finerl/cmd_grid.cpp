// finerl grid --plan PLAN.yaml [--jobs N] [--list] [--cell K] [--scale F] [--out DIR]
// Expands a plan into cells, checks every cell's config by `finerl train`'s rules (run_setup.hpp: check_run),
// then runs them as child `finerl train` processes (src/train/grid.cpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "commands.hpp"
#include "finerl/algo/presets.hpp"
#include "finerl/core/error.hpp"
#include "finerl/train/grid.hpp"
#include "finerl/train/plan.hpp"
#include "run_setup.hpp"

namespace finerl::cli {
namespace {

struct GridArgs {
  std::string plan, out;
  int jobs = 1, threads = 0;
  bool list = false, retry_failed = false;
  std::vector<int> cells;
  double scale = 1.0;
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
       return std::function<int()>([a] { return run(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
