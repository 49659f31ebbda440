#pragma once
// Experiment reports (finerl report): read run folders, group them, resample their evaluation curves to a
// common step grid, and write curves (PNG via Debian's python3-matplotlib), Markdown/CSV tables and
// report.md. docs/report.md describes the output; the definitions follow the authors'
// tools/visualise.py (lychanl/acer-release):
//
//  * Groups: runs with equal (run.algo, run.env, env.time_divisor) and equal resolved config apart from seeds
//    and bookkeeping keys (threads, output folder ...). Of the keys whose values differ inside an (algo, env,
//    d) bucket, the variant names the fewest needed to tell the bucket's groups apart (the preset first, then
//    the keys with the most values), e.g. "e0=2, t_e=3e4"; config_diff lists all of them.
//  * Step grid of a group: g_k = k * delta, delta = the most common interval between evaluations. The value
//  of a
//    run at g_k is its last evaluation with env_step in (g_k - delta, g_k] (an evaluation at step x lands on
//    ceil(x / delta) * delta, as in visualise.py); missing (NaN) if there is none.
//  * Curve: mean and population std (ddof = 0, numpy's nanstd) over the runs present at each grid point.
//  * Final result: mean +- std over runs of the value at the group's last grid point (runs that reach it).
//  * AULC of a run: mean over consecutive grid pairs of the trapezoid (v_k + v_{k+1}) / 2 (pairs with both
//    values present), i.e. the average return over training; the group's AULC is mean +- std over runs.
//  * Smoothness (mean ||a_t - a_{t-1}||^2, high-frequency share) and success rate: the metrics.csv columns
//    action_smoothness, action_hf_share, eval_success_rate at the final grid point, mean +- std over runs.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace finerl {

struct RunData {
  std::string dir;
  std::string algo, env, state;  // state from status.json ("" if none)
  int time_divisor = 1;
  int64_t seed = 0;
  std::map<std::string, std::string> config;                  // flattened resolved config.yaml
  std::vector<std::string> columns;                           // metrics.csv header
  std::vector<std::vector<double>> rows;                      // metrics.csv values (NaN for nan / empty)
  std::vector<double> column(const std::string& name) const;  // all NaN if the column is absent
};

// Loads one run folder (config.yaml, metrics.csv, status.json). Throws IoError naming the file and problem.
RunData load_run(const std::string& dir);
// Every folder at or below the given roots holding config.yaml and metrics.csv, sorted, deduplicated.
std::vector<std::string> find_runs(const std::vector<std::string>& roots);

// Resampling rule above: n_points values at 0, delta, ..., (n_points - 1) * delta.
std::vector<double> resample(const std::vector<double>& steps, const std::vector<double>& values,
                             double delta, size_t n_points);
// Per-run AULC of a resampled curve (NaN if no value is present).
double aulc(const std::vector<double>& curve);

struct Stat {
  double mean = 0.0, std = 0.0;  // NaN when n = 0
  int n = 0;                     // runs with a finite value
};
Stat stat_of(const std::vector<double>& per_run);  // population std over the finite entries

struct GroupResult {
  std::string algo, env;
  std::string variant;      // "e0=2, t_e=3e4": the differing keys needed to tell the groups apart ("" if one)
  std::string config_diff;  // every key that differs inside the bucket, with this group's values
  int time_divisor = 1;
  std::vector<std::string> run_dirs;
  int finished = 0;           // runs whose status is "finished"
  double delta = 0.0;         // grid step (env steps)
  double dt = 0.0;            // physical seconds per env step (NaN if unknown)
  std::vector<double> steps;  // grid
  std::vector<double> curve_mean, curve_std;
  std::vector<int> curve_n;
  Stat final_return, aulc, smoothness, hf_share, success;
  std::string label() const;  // "acerac" or "susacer (e0=2, te=3e4)"
  std::string task() const;   // "Hopper-d3"
};

// Groups and analyses runs; results sorted by (env, d, algo, variant).
std::vector<GroupResult> analyse_runs(const std::vector<RunData>& runs);

struct ReportOptions {
  std::string out_dir;
  bool plots = true;   // run python3 + matplotlib
  std::string python;  // interpreter; default /usr/bin/python3 if present, else python3 on PATH
  std::string title = "finerl report";
};
struct ReportFiles {
  std::vector<std::string> pngs;  // written figures (relative to out_dir)
  std::string plot_error;         // why figures are missing ("" if fine)
};
// Throws UsageError (naming the path) when opt.out_dir is a run folder or lies inside one (a folder with
// config.yaml and metrics.csv, status.json or checkpoints/), or when opt.python is given and is not an
// executable file (a path) or not on PATH (a bare name). write_report() checks this before writing anything.
void check_report_options(const ReportOptions& opt);
// The interpreter to run: opt.python checked as above, or the default.
std::string python_interpreter(const std::string& python);
ReportFiles write_report(const std::vector<GroupResult>& groups, const ReportOptions& opt);

// The plotting script that write_report() saves as <out>/plot.py and runs (embedded, so it works installed).
const char* report_plot_script();

}  // namespace finerl
