#pragma once
// Experiment reports (finerl report): read run folders, group them, resample their evaluation curves to a
// common step grid, and write curves (PNG via Debian's python3-matplotlib), Markdown/CSV tables and
// report.md. docs/report.md describes the output; the definitions follow the authors'
// tools/visualise.py (lychanl/acer-release):
//
//  * Groups: runs with equal (run.algo, run.env, env.time_divisor) and equal resolved config apart from seeds
//    and bookkeeping keys (threads, output folder ...). Of the keys whose values differ inside an (algo, env,
//    d) bucket, the variant names the fewest needed to tell the bucket's groups apart (the preset first, then
//    the keys with the most values), e.g. "e0=2, t_e=3e4"; config_diff lists all of them. Runs that `finerl grid`
//    made (folders named "<env>-d<d>-<algo>[-<variant>]-s<seed>") take the plan's variant name instead, unless
//    two runs of one name differ in a resolved key other than run.preset.
//  * Step grid of a group: g_k = k * delta, delta = the most common interval between evaluations. The value
//    of a run at g_k is its last evaluation with env_step in (g_k - delta, g_k] (an evaluation at step x lands on
//    ceil(x / delta) * delta, as in visualise.py); missing (NaN) if there is none. A grid is at most
//    kMaxGridPoints long: runs whose steps span more intervals get a coarser delta (the span / (max - 1)).
//  * Curve: mean and population std (ddof = 0, numpy's nanstd) over the runs present at each grid point.
//  * Final result: mean +- std over runs of the value at the group's last grid point (runs that reach it).
//  * AULC of a run: mean over consecutive grid pairs of the trapezoid (v_k + v_{k+1}) / 2 (pairs with both
//    values present), i.e. the average return over training; the group's AULC is mean +- std over runs.
//  * Smoothness (mean ||a_t - a_{t-1}||^2, high-frequency share): the metrics.csv columns action_smoothness,
//    action_hf_share at the final grid point, mean +- std over runs.
//
// Goal tasks ("Subgoal Reachability in Goal Conditioned Hierarchical Reinforcement Learning", the ASRD paper;
// docs/report.md, "Goal tasks"), only where the runs have the columns:
//  * Final success (the paper's Table 1): per run, the mean eval_success_rate over the evaluations with
//    env_step >= 0.9 * the run's total steps (its last row if none lies there); mean +- std over runs.
//    Success AULC: the AULC above of the resampled success-rate curve.
//  * Success-rate and SRD (srd_l<l>_<key>) curves on the group's grid, mean +- std over runs.
//  * The HL actions' ||g - f(s_end)|| / ||eps_task|| histogram (the paper's Fig. 5) per third of training:
//    the counts of a row are dist_hist_<k> * (its episodes - the previous row's), summed over the rows of a
//    third and over the runs.
#include <array>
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
  std::map<std::string, std::string> config;  // flattened resolved config.yaml
  std::vector<std::string> columns;           // metrics.csv header
  std::vector<std::vector<double>> rows;      // metrics.csv values (NaN for nan / empty)
  double total_steps = 0.0;  // train.steps of the config, else status.json's total_steps, else the last step
  // Cost: env steps done (status.json, else the last metrics row), wall time (status.json, else the last
  // row's wall_time_s) and CPU time (status.json only: NaN for runs of builds that did not record it).
  double env_steps = 0.0, wall_time_s = 0.0, cpu_time_s = 0.0;
  std::vector<double> column(const std::string& name) const;  // all NaN if the column is absent
  bool has_values(const std::string& name) const;             // the column exists and has a finite value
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

// The ASRD paper's Table 1 metric of one run: the mean of eval_success_rate over the evaluations (rows with a
// finite success rate) whose env_step >= 0.9 * total_steps; the last evaluation if none lies there; NaN if
// the run has no success rate.
double final_success(const RunData& run);

// The HL-action distance histogram of the ASRD paper's Fig. 5, in units of ||eps_task||_2 (the columns
// dist_hist_00 .. dist_hist_17 of a hierarchy's metrics.csv): bin 0 = [0, 2^-8), bin k = [2^(k-9), 2^(k-8))
// for k = 1 .. 16, bin 17 = [2^8, inf).
constexpr int kDistBins = 18;
constexpr size_t kMaxGridPoints = 100000;  // step-grid points per group (see the top)
using DistCounts = std::array<double, kDistBins>;
std::string dist_bin_column(int k);  // "dist_hist_07"
std::string dist_bin_label(int k);   // "[2^-2, 2^-1)", "[0, 2^-8)", "[2^8, inf)"
// Which third of training the row at env step x of a run of total_steps steps belongs to: 0 for x in
// [0, T/3], 1 for (T/3, 2T/3], 2 above (a row covers the steps since the previous row).
int training_third(double env_step, double total_steps);
// Per third of training (training_third(env_step, total_steps)), the counts of HL actions per bin: row i
// adds dist_hist_k[i] * (episodes[i] - episodes[i-1]) (episodes[-1] = 0; rows with a missing bin, such as
// those before any training, add nothing). All zero when the run lacks the columns.
std::array<DistCounts, 3> dist_histogram(const RunData& run, double total_steps);

struct Stat {
  double mean = 0.0, std = 0.0;  // NaN when n = 0
  int n = 0;                     // runs with a finite value
};
Stat stat_of(const std::vector<double>& per_run);  // population std over the finite entries

// What one run cost (docs/report.md, "Cost").
struct RunCost {
  std::string dir, state;
  int64_t seed = 0;
  double env_steps = 0.0, wall_time_s = 0.0, cpu_time_s = 0.0;  // NaN where unknown
};

struct GroupResult {
  std::string algo, env;
  std::string variant;      // "e0=2, t_e=3e4": the differing keys needed to tell the groups apart ("" if one)
  std::string config_diff;  // every key that differs inside the bucket, with this group's values
  int time_divisor = 1;
  std::vector<std::string> run_dirs;
  std::vector<RunCost> costs;  // one per run, in run_dirs' order
  int finished = 0;            // runs whose status is "finished"
  double delta = 0.0;          // grid step (env steps)
  double dt = 0.0;             // physical seconds per env step (NaN if unknown)
  std::vector<double> steps;   // grid
  std::vector<double> curve_mean, curve_std;
  std::vector<int> curve_n;
  Stat final_return, aulc, smoothness, hf_share;
  // Goal tasks (empty / n = 0 where the runs lack the columns): final success (last 10 % of training) and
  // the AULC of the success rate; the success-rate curve on the grid.
  Stat success, success_aulc;
  std::vector<double> success_mean, success_std;
  std::vector<int> success_n;
  // SRD curves: metrics.csv column (srd_l0_ship_pos ...) -> mean and std over runs on the grid.
  struct Curve {
    std::vector<double> mean, std;
    std::vector<int> n;
  };
  std::map<std::string, Curve> srd;
  // Fig. 5 histogram: counts per third of training (steps [0, T/3], (T/3, 2T/3], (2T/3, T], T = the
  // largest total_steps of the group's runs), summed over runs; has_dist when the runs have the columns.
  bool has_dist = false;
  double dist_total_steps = 0.0;
  std::array<DistCounts, 3> dist{};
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
