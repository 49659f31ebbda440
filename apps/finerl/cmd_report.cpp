// finerl report --runs DIR... --out REPORT_DIR: curves (PNG), final/AULC tables (Markdown, CSV), report.md;
// for goal tasks also success-rate tables and curves, SRD curves and subgoal-distance histograms
// (docs/report.md, "Goal tasks").
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "finerl/core/error.hpp"
#include "finerl/train/report.hpp"
#include "help_text.hpp"

namespace finerl::cli {
namespace {

struct ReportArgs {
  std::vector<std::string> runs;
  std::string out, python, title = "finerl report";
  bool no_plots = false;
};

int run(const ReportArgs& a) {
  ReportOptions opt;
  opt.out_dir = a.out;
  opt.plots = !a.no_plots;
  opt.python = a.python;
  opt.title = a.title;
  check_report_options(opt);  // --out inside a run folder, a missing --python: before reading anything
  const auto dirs = find_runs(a.runs);
  if (dirs.empty())
    throw UsageError("--runs: no run folders (config.yaml + metrics.csv) found below the given paths");
  std::vector<RunData> runs;
  for (const auto& d : dirs) {
    try {
      runs.push_back(load_run(d));
    } catch (const IoError& e) {
      std::fprintf(stderr, "finerl report: skipping %s\n", e.what());
    }
  }
  if (runs.empty())
    throw UsageError("--runs: none of the " + std::to_string(dirs.size()) + " run folders could be read");
  const auto groups = analyse_runs(runs);
  const ReportFiles files = write_report(groups, opt);
  std::printf("report: %zu runs, %zu groups -> %s/report.md (%zu figures)\n", runs.size(), groups.size(),
              a.out.c_str(), files.pngs.size());
  if (!files.plot_error.empty())
    std::fprintf(stderr, "finerl report: warning: %s\n", files.plot_error.c_str());
  return 0;
}

const CommandRegistrar reg{
    {"report", "Learning curves (PNG) and final/AULC/success tables (Markdown, CSV) of runs", 50,
     [](CLI::App& sub) {
       auto a = std::make_shared<ReportArgs>();
       sub.add_option("--runs", a->runs, "Run folders or folders containing them")
           ->required()
           ->expected(1, -1);
       sub.add_option("--out", a->out, "Report folder (created; not inside a run folder)")->required();
       sub.add_option("--title", a->title, with_default("Title of report.md", a->title));
       sub.add_option("--python", a->python,
                      "Python with matplotlib, a path or a name on PATH [default: /usr/bin/python3 if it "
                      "exists, else python3 on PATH]");
       sub.add_flag("--no-plots", a->no_plots,
                    "Write tables and curves.json only (no figures) [default: off]");
       return std::function<int()>([a] { return run(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
