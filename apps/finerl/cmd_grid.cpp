// finerl grid --plan PLAN.yaml [--jobs N] [--list] [--cell K] [--scale F] [--out DIR]
// Expands a plan into cells and runs them as child `finerl train` processes (src/train/grid.cpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "finerl/algo/presets.hpp"
#include "finerl/core/error.hpp"
#include "finerl/train/grid.hpp"
#include "finerl/train/plan.hpp"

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
    for (const auto& [k, v] : c.sets) set_by_plan = set_by_plan || k == key || k == "train.learning_starts";
    if (set_by_plan) continue;
    const Config preset = preset_config(c.preset, c.env, c.time_divisor);
    if (!preset.has(key)) continue;
    const double base = preset.get_double(key, 0.0);
    c.sets.emplace_back(key, std::to_string(static_cast<int64_t>(std::llround(base * plan.scale))));
  }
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
  if (a.list) {
    const int threads = opt.threads > 0 ? opt.threads : threads_per_job(opt.jobs, available_cores());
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

const CommandRegistrar reg{
    {"grid", "Run an experiment plan (algos x envs x divisors x seeds) as parallel, resumable train runs", 40,
     [](CLI::App& sub) {
       auto a = std::make_shared<GridArgs>();
       sub.add_option("--plan", a->plan, "Plan YAML (see plans/ and docs/reproduce.md)")->required();
       sub.add_option("--jobs,-j", a->jobs, "Cells run in parallel (threads per cell = cores / jobs)")
           ->check(CLI::Range(1, 1024));
       sub.add_option("--threads", a->threads, "Threads per cell (default: cores / jobs, at least 1)")
           ->check(CLI::Range(1, 1024));
       sub.add_flag("--list", a->list, "Print the cells (index, name, state, command) and exit");
       sub.add_option("--cell", a->cells, "Run only these cell indices (repeatable; for cluster array jobs)");
       sub.add_option("--scale", a->scale,
                      "Multiply every budget (steps, eval interval, learning start) by F")
           ->check(CLI::PositiveNumber);
       sub.add_option("--out", a->out, "Folder of the run folders (default runs/<plan name>[-scale<F>])");
       sub.add_flag("--retry-failed", a->retry_failed, "Rerun cells whose status is failed (from scratch)");
       return std::function<int()>([a] { return run(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
