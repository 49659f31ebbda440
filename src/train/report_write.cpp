// Report output: Markdown and CSV tables, curves.json + plot.py (run with python3-matplotlib), report.md.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

#include "finerl/core/error.hpp"
#include "finerl/train/plan.hpp"
#include "finerl/train/report.hpp"

namespace fs = std::filesystem;

namespace finerl {
namespace {

std::string fmt_num(double v, const char* f) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// "12.3 ± 4.5"; "12.3" from a single run (no spread to show); "–" when no run has the value.
std::string fmt_stat(const Stat& s, const char* f) {
  if (s.n == 0) return "–";
  if (s.n == 1) return fmt_num(s.mean, f);
  return fmt_num(s.mean, f) + " ± " + fmt_num(s.std, f);
}

// CSV text field: quoted, inner quotes doubled.
std::string csv_text(const std::string& v) {
  std::string out = "\"";
  for (char c : v) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// CSV number: full precision, empty when missing.
std::string csv_num(double v) {
  if (!std::isfinite(v)) return "";
  return fmt_num(v, "%.10g");
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p);
  if (!out) throw IoError("report: cannot write " + p.string());
  out << text;
  if (!out) throw IoError("report: write to " + p.string() + " failed");
}

struct Metric {
  const char* header;
  std::function<Stat(const GroupResult&)> get;
  const char* fmt;
  bool higher_is_better;
};

const std::vector<Metric>& metrics() {
  static const std::vector<Metric> m{
      {"Final return", [](const GroupResult& g) { return g.final_return; }, "%.1f", true},
      {"AULC", [](const GroupResult& g) { return g.aulc; }, "%.1f", true},
      {"mean ‖Δa‖²", [](const GroupResult& g) { return g.smoothness; }, "%.4f", false},
      {"HF energy share", [](const GroupResult& g) { return g.hf_share; }, "%.3f", false},
      {"Success rate", [](const GroupResult& g) { return g.success; }, "%.2f", true},
  };
  return m;
}

// Best mean among the given stats; NaN (nothing to bold) unless at least two of them have data.
double best_of(const std::vector<Stat>& stats, bool higher) {
  double best = std::nan("");
  int with_data = 0;
  for (const auto& s : stats) {
    if (s.n == 0) continue;
    ++with_data;
    if (std::isnan(best) || (higher ? s.mean > best : s.mean < best)) best = s.mean;
  }
  return with_data >= 2 ? best : std::nan("");
}

// A table cell: fmt_stat, " (n=k)" appended when k == mark_n, bold when the mean is the column's best.
std::string cell(const Stat& s, const char* f, double best, int mark_n) {
  std::string t = fmt_stat(s, f);
  if (s.n > 0 && s.mean == best) t = "**" + t + "**";
  if (s.n > 0 && s.n == mark_n) t += " (n=" + std::to_string(s.n) + ")";
  return t;
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// Rows = group labels, columns = tasks; one metric.
std::string matrix_md(const std::vector<GroupResult>& gs, const std::vector<std::string>& tasks,
                      const std::vector<std::string>& labels, const Metric& m) {
  std::map<std::pair<std::string, std::string>, const GroupResult*> at;
  for (const auto& g : gs) at[{g.label(), g.task()}] = &g;
  std::string md = "| Algorithm |";
  for (const auto& t : tasks) md += " " + t + " |";
  md += "\n|---|";
  for (size_t i = 0; i < tasks.size(); ++i) md += "---|";
  md += "\n";
  std::map<std::string, double> best;
  for (const auto& t : tasks) {
    std::vector<Stat> col;
    for (const auto& l : labels)
      if (at.count({l, t})) col.push_back(m.get(*at[{l, t}]));
    best[t] = best_of(col, m.higher_is_better);
  }
  for (const auto& l : labels) {
    md += "| " + md_escape(l) + " |";
    for (const auto& t : tasks) {
      md += ' ';
      if (at.count({l, t})) md += cell(m.get(*at[{l, t}]), m.fmt, best[t], /*mark_n=*/1);
      md += " |";
    }
    md += "\n";
  }
  return md;
}

std::string matrix_csv(const std::vector<GroupResult>& gs, const std::vector<std::string>& tasks,
                       const std::vector<std::string>& labels, const Metric& m) {
  std::map<std::pair<std::string, std::string>, const GroupResult*> at;
  for (const auto& g : gs) at[{g.label(), g.task()}] = &g;
  std::string csv = "algorithm";
  for (const auto& t : tasks) csv += "," + t + "_mean," + t + "_std," + t + "_n";
  csv += "\n";
  for (const auto& l : labels) {
    csv += csv_text(l);
    for (const auto& t : tasks) {
      if (!at.count({l, t})) {
        csv += ",,,0";
        continue;
      }
      const Stat s = m.get(*at[{l, t}]);
      for (const std::string& v : {csv_num(s.mean), csv_num(s.std), std::to_string(s.n)}) {
        csv += ',';
        csv += v;
      }
    }
    csv += "\n";
  }
  return csv;
}

std::string task_md(const std::vector<const GroupResult*>& gs) {
  std::string md = "| Algorithm |";
  for (const auto& m : metrics()) md += std::string(" ") + m.header + " |";
  md += " Seeds (finished) | Final step |\n|---|";
  for (size_t i = 0; i < metrics().size(); ++i) md += "---|";
  md += "---|---|\n";
  std::vector<double> best;
  for (const auto& m : metrics()) {
    std::vector<Stat> col;
    for (const auto* g : gs) col.push_back(m.get(*g));
    best.push_back(best_of(col, m.higher_is_better));
  }
  for (const auto* g : gs) {
    md += "| " + md_escape(g->label()) + " |";
    for (size_t i = 0; i < metrics().size(); ++i) {
      md += ' ';
      // The seed count column gives n; a cell from fewer runs (unfinished ones) says how many.
      const Stat s = metrics()[i].get(*g);
      const int seeds = static_cast<int>(g->run_dirs.size());
      md += cell(s, metrics()[i].fmt, best[i], s.n != seeds ? s.n : -1);
      md += " |";
    }
    md += " " + std::to_string(g->run_dirs.size()) + " (" + std::to_string(g->finished) + ") | " +
          fmt_num(g->steps.empty() ? 0.0 : g->steps.back(), "%.0f") + " |\n";
  }
  return md;
}

std::string results_csv(const std::vector<GroupResult>& gs, bool with_success) {
  std::string csv =
      "env,time_divisor,algo,variant,runs,finished,final_step,final_mean,final_std,final_n,aulc_mean,aulc_"
      "std,"
      "smoothness_mean,smoothness_std,hf_share_mean,hf_share_std,success_mean,success_std,";
  if (with_success) csv += "success_n,success_aulc_mean,success_aulc_std,success_aulc_n,";
  csv += "config_diff\n";
  for (const auto& g : gs) {
    csv += g.env + "," + std::to_string(g.time_divisor) + "," + g.algo + "," + csv_text(g.variant) + "," +
           std::to_string(g.run_dirs.size()) + "," + std::to_string(g.finished) + "," +
           csv_num(g.steps.empty() ? 0.0 : g.steps.back()) + "," + csv_num(g.final_return.mean) + "," +
           csv_num(g.final_return.std) + "," + std::to_string(g.final_return.n) + "," + csv_num(g.aulc.mean) +
           "," + csv_num(g.aulc.std) + "," + csv_num(g.smoothness.mean) + "," + csv_num(g.smoothness.std) +
           "," + csv_num(g.hf_share.mean) + "," + csv_num(g.hf_share.std) + "," + csv_num(g.success.mean) +
           "," + csv_num(g.success.std) + ",";
    if (with_success)
      for (const std::string& v : {std::to_string(g.success.n), csv_num(g.success_aulc.mean),
                                   csv_num(g.success_aulc.std), std::to_string(g.success_aulc.n)}) {
        csv += v;
        csv += ',';
      }
    csv += csv_text(g.config_diff) + "\n";
  }
  return csv;
}

nlohmann::json curve_json(const GroupResult& g, const std::string& label) {
  nlohmann::json j;
  j["label"] = label;
  j["runs"] = g.run_dirs.size();
  auto nums = [](const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
    return a;
  };
  std::vector<double> secs;
  for (double s : g.steps) secs.push_back(s * g.dt);
  j["steps"] = nums(g.steps);
  j["seconds"] = nums(secs);
  j["mean"] = nums(g.curve_mean);
  j["std"] = nums(g.curve_std);
  j["n"] = g.curve_n;
  return j;
}

nlohmann::json nums_json(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return a;
}

// One mean +- std line over env steps (the success-rate and SRD figures).
nlohmann::json band_json(const GroupResult& g, const std::string& label, const std::vector<double>& mean,
                         const std::vector<double>& sd, const std::vector<int>& n) {
  nlohmann::json j;
  j["label"] = label;
  j["runs"] = g.run_dirs.size();
  j["steps"] = nums_json(g.steps);
  j["mean"] = nums_json(mean);
  j["std"] = nums_json(sd);
  j["n"] = n;
  return j;
}

bool has_success(const GroupResult& g) {
  return !g.success_n.empty();
}

// "srd_l0_ship_pos" -> "ship_pos"; other levels keep theirs: "srd_l1_ship_pos" -> "l1_ship_pos".
std::string srd_key(const std::string& column) {
  if (column.rfind("srd_l0_", 0) == 0) return column.substr(7);
  return column.substr(4);
}

// 33333.3 -> "33.3k": step counts in figure legends.
std::string fmt_steps(double v) {
  if (std::abs(v) >= 1e6) return fmt_num(v / 1e6, "%.3g") + "M";
  if (std::abs(v) >= 1e3) return fmt_num(v / 1e3, "%.3g") + "k";
  return fmt_num(v, "%.3g");
}

// A file-name part from a group label: letters, digits, '.', '-' kept, runs of anything else -> '_'.
std::string file_slug(const std::string& label) {
  std::string out;
  for (char c : label) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-';
    if (keep)
      out += c;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? std::string("group") : out;
}

// Legend labels of one figure: what tells its groups apart. When all groups share one algorithm, the
// algorithm goes to the title (common = ", acerac") and the legend names the variant (and d) only.
struct FigureLabels {
  std::vector<std::string> labels;
  std::string common;
};
FigureLabels figure_labels(const std::vector<const GroupResult*>& gs, bool with_d) {
  std::set<std::string> algos;
  for (const auto* g : gs) algos.insert(g->algo);
  const bool one_algo = algos.size() == 1 && gs.size() > 1;
  FigureLabels fl;
  if (one_algo) fl.common = ", " + gs.front()->algo;
  for (const auto* g : gs) {
    std::string l = one_algo ? g->variant : g->label();
    if (with_d) l += (l.empty() ? "" : " ") + std::string("d=") + std::to_string(g->time_divisor);
    fl.labels.push_back(l.empty() ? g->algo : l);
  }
  return fl;
}

// The groups of one env as the env's figures label them (figure_labels without d), each with its groups in
// d order: the lines of the final return / AULC against d figure and the rows of its table.
struct VsDLine {
  std::string label;                     // legend label (the all-d figure's, without "d=")
  std::string row;                       // table row: the full group label, as in final.md
  std::vector<const GroupResult*> at_d;  // one per divisor the group was run at, increasing d
};
std::vector<VsDLine> vs_d_lines(const std::vector<const GroupResult*>& gs, const FigureLabels& fl) {
  std::map<std::string, VsDLine> by_row;    // sorted by label, as the rows of final.md
  for (size_t i = 0; i < gs.size(); ++i) {  // gs is sorted by (d, algo, variant)
    VsDLine& l = by_row[gs[i]->label()];
    l.label = fl.labels[i];
    l.row = gs[i]->label();
    l.at_d.push_back(gs[i]);
  }
  std::vector<VsDLine> out;
  for (auto& [row, l] : by_row) out.push_back(std::move(l));
  return out;
}

nlohmann::json vs_d_json(const VsDLine& l) {
  nlohmann::json j;
  j["label"] = l.label;
  std::vector<int> ds, runs, final_n, aulc_n;
  std::vector<double> final_mean, final_std, aulc_mean, aulc_std;
  for (const auto* g : l.at_d) {
    ds.push_back(g->time_divisor);
    runs.push_back(static_cast<int>(g->run_dirs.size()));
    final_mean.push_back(g->final_return.mean);
    final_std.push_back(g->final_return.std);
    final_n.push_back(g->final_return.n);
    aulc_mean.push_back(g->aulc.mean);
    aulc_std.push_back(g->aulc.std);
    aulc_n.push_back(g->aulc.n);
  }
  j["d"] = ds;
  j["runs"] = runs;
  j["final_mean"] = nums_json(final_mean);  // null where no run has the value
  j["final_std"] = nums_json(final_std);
  j["final_n"] = final_n;
  j["aulc_mean"] = nums_json(aulc_mean);
  j["aulc_std"] = nums_json(aulc_std);
  j["aulc_n"] = aulc_n;
  return j;
}

// Rows = group labels, columns = d; cells "final / AULC", each part as in final.md / aulc.md (bold: the
// column's best of that metric, "(n=1)" for a single run).
std::string vs_d_md(const std::vector<VsDLine>& lines, const std::set<int>& ds) {
  std::string md = "| Algorithm |";
  for (int d : ds) md += " d=" + std::to_string(d) + " |";
  md += "\n|---|";
  for (size_t i = 0; i < ds.size(); ++i) md += "---|";
  md += "\n";
  auto at = [](const VsDLine& l, int d) -> const GroupResult* {
    for (const auto* g : l.at_d)
      if (g->time_divisor == d) return g;
    return nullptr;
  };
  const Metric& final_m = metrics()[0];
  const Metric& aulc_m = metrics()[1];
  std::map<int, std::pair<double, double>> best;  // d -> (final, AULC)
  for (int d : ds) {
    std::vector<Stat> finals, aulcs;
    for (const auto& l : lines)
      if (const auto* g = at(l, d)) finals.push_back(final_m.get(*g)), aulcs.push_back(aulc_m.get(*g));
    best[d] = {best_of(finals, final_m.higher_is_better), best_of(aulcs, aulc_m.higher_is_better)};
  }
  for (const auto& l : lines) {
    md += "| " + md_escape(l.row) + " |";
    for (int d : ds) {
      md += ' ';
      if (const auto* g = at(l, d))
        md += cell(final_m.get(*g), final_m.fmt, best[d].first, /*mark_n=*/1) + " / " +
              cell(aulc_m.get(*g), aulc_m.fmt, best[d].second, /*mark_n=*/1);
      md += " |";
    }
    md += "\n";
  }
  return md;
}

std::string default_python() {
  if (fs::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

bool executable_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// A run folder as the trainer leaves it: config.yaml plus metrics.csv, status.json or checkpoints/.
bool is_run_folder(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p / "config.yaml", ec) &&
         (fs::exists(p / "metrics.csv", ec) || fs::exists(p / "status.json", ec) ||
          fs::is_directory(p / "checkpoints", ec));
}

std::string read_tail(const fs::path& p, size_t max_chars) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  return s.size() > max_chars ? s.substr(s.size() - max_chars) : s;
}

}  // namespace

void check_report_options(const ReportOptions& opt) {
  if (opt.out_dir.empty()) throw UsageError("--out: the report folder is empty");
  std::error_code ec;
  fs::path abs = fs::weakly_canonical(fs::absolute(opt.out_dir), ec);
  if (ec) abs = fs::absolute(opt.out_dir).lexically_normal();
  for (fs::path p = abs;; p = p.parent_path()) {
    if (is_run_folder(p))
      throw UsageError("--out " + opt.out_dir + ": " + p.string() +
                       " is a run folder (it holds config.yaml); write the report outside run folders");
    if (p == p.parent_path()) break;
  }
  if (!opt.python.empty()) (void)python_interpreter(opt.python);
}

std::string python_interpreter(const std::string& python) {
  if (python.empty()) return default_python();
  if (python.find('/') != std::string::npos) {
    std::error_code ec;
    if (!fs::exists(python, ec)) throw UsageError("--python " + python + ": no such file");
    if (!executable_file(python)) throw UsageError("--python " + python + ": not an executable file");
    return python;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && executable_file(fs::path(d) / python)) return python;
  throw UsageError("--python " + python + ": not found on PATH");
}

// What the runs cost (docs/report.md, "Cost"): one row per run, ordered as the groups (task, label) and by seed
// inside a group, then the totals. Env steps/s = the run's env steps over its wall time (all sessions).
struct CostRow {
  const GroupResult* group;
  const RunCost* run;
};
std::vector<CostRow> cost_rows(const std::vector<GroupResult>& groups) {
  std::vector<CostRow> rows;
  for (const auto& g : groups) {
    const size_t first = rows.size();
    for (const auto& c : g.costs) rows.push_back({&g, &c});
    std::stable_sort(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end(),
                     [](const CostRow& a, const CostRow& b) { return a.run->seed < b.run->seed; });
  }
  return rows;
}
struct CostTotals {
  double env_steps = 0.0, wall_s = 0.0, cpu_s = 0.0;
  size_t runs = 0, without_cpu = 0;
};
CostTotals cost_totals(const std::vector<CostRow>& rows) {
  CostTotals t;
  for (const auto& r : rows) {
    ++t.runs;
    if (std::isfinite(r.run->env_steps)) t.env_steps += r.run->env_steps;
    if (std::isfinite(r.run->wall_time_s)) t.wall_s += r.run->wall_time_s;
    if (std::isfinite(r.run->cpu_time_s))
      t.cpu_s += r.run->cpu_time_s;
    else
      ++t.without_cpu;
  }
  return t;
}
double steps_per_s(const RunCost& c) {
  return c.wall_time_s > 0 ? c.env_steps / c.wall_time_s : std::nan("");
}
std::string hours(double s) {
  return std::isfinite(s) ? fmt_num(s / 3600.0, "%.2f") : std::string("–");
}
std::string cpu_hours(const CostTotals& t) {  // "–" when no run recorded its CPU time
  return t.without_cpu == t.runs ? std::string("–") : hours(t.cpu_s);
}

std::string cost_md(const std::vector<GroupResult>& groups) {
  const auto rows = cost_rows(groups);
  std::string md = "| Task | Algorithm | Seed | State | Env steps | Wall (h) | CPU (h) | Env steps/s |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const RunCost& c = *r.run;
    md += "| " + r.group->task() + " | " + md_escape(r.group->label()) + " | " + std::to_string(c.seed) +
          " | " + (c.state.empty() ? std::string("–") : c.state) + " | " +
          (std::isfinite(c.env_steps) ? fmt_num(c.env_steps, "%.0f") : std::string("–")) + " | " +
          hours(c.wall_time_s) + " | " + hours(c.cpu_time_s) + " | " +
          (std::isfinite(steps_per_s(c)) ? fmt_num(steps_per_s(c), "%.0f") : std::string("–")) + " |\n";
  }
  const CostTotals t = cost_totals(rows);
  md += "| **total** | " + std::to_string(t.runs) + " runs | | | " + fmt_num(t.env_steps, "%.0f") + " | " +
        hours(t.wall_s) + " | " + cpu_hours(t) +
        (t.without_cpu ? " (" + std::to_string(t.without_cpu) + " runs without CPU time)" : std::string()) +
        " | |\n";
  return md;
}

std::string cost_csv(const std::vector<GroupResult>& groups) {
  std::string csv =
      "env,time_divisor,algo,variant,seed,state,env_steps,wall_time_s,cpu_time_s,env_steps_per_s,"
      "run_dir\n";
  for (const auto& r : cost_rows(groups)) {
    const RunCost& c = *r.run;
    csv += r.group->env + "," + std::to_string(r.group->time_divisor) + "," + r.group->algo + "," +
           csv_text(r.group->variant) + "," + std::to_string(c.seed) + "," + c.state + "," +
           csv_num(c.env_steps) + "," + csv_num(c.wall_time_s) + "," + csv_num(c.cpu_time_s) + "," +
           csv_num(steps_per_s(c)) + "," + csv_text(c.dir) + "\n";
  }
  return csv;
}

ReportFiles write_report(const std::vector<GroupResult>& groups, const ReportOptions& opt) {
  check_report_options(opt);
  const fs::path out = opt.out_dir;
  std::error_code ec;
  fs::create_directories(out / "tables", ec);
  if (!ec) fs::create_directories(out / "curves", ec);
  if (ec) throw IoError("report: cannot create " + out.string() + ": " + ec.message());

  std::vector<std::string> tasks, labels;
  std::set<std::string> seen_t, seen_l;
  std::map<std::string, std::vector<const GroupResult*>> by_task;
  std::map<std::string, std::set<int>> divisors_of_env;
  size_t n_runs = 0;
  for (const auto& g : groups) {  // groups are sorted by (env, d, algo, variant)
    if (seen_t.insert(g.task()).second) tasks.push_back(g.task());
    by_task[g.task()].push_back(&g);
    divisors_of_env[g.env].insert(g.time_divisor);
    n_runs += g.run_dirs.size();
  }
  for (const auto& g : groups) seen_l.insert(g.label());
  labels.assign(seen_l.begin(), seen_l.end());

  const Metric& final_m = metrics()[0];
  const Metric& aulc_m = metrics()[1];
  write_file(out / "tables" / "final.md", matrix_md(groups, tasks, labels, final_m));
  write_file(out / "tables" / "aulc.md", matrix_md(groups, tasks, labels, aulc_m));
  write_file(out / "tables" / "final.csv", matrix_csv(groups, tasks, labels, final_m));
  write_file(out / "tables" / "aulc.csv", matrix_csv(groups, tasks, labels, aulc_m));
  // Goal tasks (the ASRD paper's Table 1): final success and success AULC, only when some run has a success
  // rate (docs/report.md, "Goal tasks").
  const bool any_success = std::any_of(groups.begin(), groups.end(), has_success);
  const Metric& success_m = metrics()[4];
  const Metric success_aulc_m{"Success AULC", [](const GroupResult& g) { return g.success_aulc; }, "%.2f",
                              true};
  // Their tables: the tasks and algorithms with a success rate only.
  std::vector<std::string> success_tasks, success_labels;
  std::set<std::string> with_success_t, with_success_l;
  for (const auto& g : groups)
    if (has_success(g)) with_success_t.insert(g.task()), with_success_l.insert(g.label());
  for (const auto& t : tasks)
    if (with_success_t.count(t)) success_tasks.push_back(t);
  success_labels.assign(with_success_l.begin(), with_success_l.end());
  if (any_success) {
    write_file(out / "tables" / "success.md", matrix_md(groups, success_tasks, success_labels, success_m));
    write_file(out / "tables" / "success_aulc.md",
               matrix_md(groups, success_tasks, success_labels, success_aulc_m));
    write_file(out / "tables" / "success.csv", matrix_csv(groups, success_tasks, success_labels, success_m));
    write_file(out / "tables" / "success_aulc.csv",
               matrix_csv(groups, success_tasks, success_labels, success_aulc_m));
  }
  write_file(out / "results.csv", results_csv(groups, any_success));
  write_file(out / "tables" / "cost.md", cost_md(groups));
  write_file(out / "tables" / "cost.csv", cost_csv(groups));
  for (const auto& [t, gs] : by_task) write_file(out / "tables" / (t + ".md"), task_md(gs));

  // Curves: one figure per task, one per env with several divisors (physical time axis).
  nlohmann::json cj;
  cj["tasks"] = nlohmann::json::array();
  cj["envs"] = nlohmann::json::array();
  for (const auto& t : tasks) {
    nlohmann::json tj;
    const auto& gs = by_task[t];
    const FigureLabels fl = figure_labels(gs, /*with_d=*/false);
    tj["title"] = gs.front()->env + ", time divisor d = " + std::to_string(gs.front()->time_divisor) +
                  fl.common + " (mean ± 1 std over seeds)";
    tj["file"] = "curves/" + t + ".png";
    tj["groups"] = nlohmann::json::array();
    for (size_t i = 0; i < gs.size(); ++i) tj["groups"].push_back(curve_json(*gs[i], fl.labels[i]));
    cj["tasks"].push_back(tj);
  }
  std::vector<std::string> env_figs;
  for (const auto& [env, ds] : divisors_of_env) {
    if (ds.size() < 2) continue;
    nlohmann::json ej;
    std::vector<const GroupResult*> gs;
    for (const auto& g : groups)
      if (g.env == env) gs.push_back(&g);
    const FigureLabels fl = figure_labels(gs, /*with_d=*/true);
    ej["title"] = env + fl.common + ": all time divisors over physical time (mean ± 1 std)";
    ej["file"] = "curves/" + env + "-all-d.png";
    ej["groups"] = nlohmann::json::array();
    for (size_t i = 0; i < gs.size(); ++i) ej["groups"].push_back(curve_json(*gs[i], fl.labels[i]));
    cj["envs"].push_back(ej);
    env_figs.push_back(env);
  }
  // Final return and AULC against d, for the same envs: one line per group label, one point per divisor the
  // group was run at; its table tables/<env>-vs-d.md.
  std::map<std::string, std::string> vs_d_table_of;  // env -> Markdown table
  for (const auto& [env, ds] : divisors_of_env) {
    if (ds.size() < 2) continue;
    std::vector<const GroupResult*> gs;
    for (const auto& g : groups)
      if (g.env == env) gs.push_back(&g);
    const FigureLabels fl = figure_labels(gs, /*with_d=*/false);
    const std::vector<VsDLine> lines = vs_d_lines(gs, fl);
    nlohmann::json vj;
    vj["title"] = env + fl.common + ": final return and AULC against the time divisor d (mean ± 1 std)";
    vj["file"] = "curves/" + env + "-vs-d.png";
    vj["groups"] = nlohmann::json::array();
    for (const auto& l : lines) vj["groups"].push_back(vs_d_json(l));
    cj["vs_d"].push_back(vj);
    vs_d_table_of[env] = vs_d_md(lines, ds);
    write_file(out / "tables" / (env + "-vs-d.md"), vs_d_table_of[env]);
  }
  // Goal tasks, where the columns exist: per env the success rate and the level-0 SRD per key over env
  // steps; per group the HL-action distance histogram per third of training (the ASRD paper's Fig. 5).
  // These keys are absent from curves.json otherwise.
  std::map<std::string, std::vector<std::string>> goal_figs_of_env;  // env -> figure files
  std::map<const GroupResult*, std::string> dist_fig_of;
  for (const auto& [env, ds] : divisors_of_env) {
    std::vector<const GroupResult*> gs;
    for (const auto& g : groups)
      if (g.env == env) gs.push_back(&g);
    const FigureLabels fl = figure_labels(gs, /*with_d=*/ds.size() > 1);
    nlohmann::json sj, rj;
    sj["groups"] = nlohmann::json::array();
    rj["groups"] = nlohmann::json::array();
    for (size_t i = 0; i < gs.size(); ++i) {
      const GroupResult& g = *gs[i];
      if (has_success(g))
        sj["groups"].push_back(band_json(g, fl.labels[i], g.success_mean, g.success_std, g.success_n));
      for (const auto& [column, c] : g.srd) {
        std::string l = fl.labels[i];
        l += ": ";
        l += srd_key(column);
        rj["groups"].push_back(band_json(g, l, c.mean, c.std, c.n));
      }
    }
    if (!sj["groups"].empty()) {
      sj["title"] = env + fl.common + ": evaluation success rate (mean ± 1 std over seeds)";
      sj["file"] = "curves/" + env + "-success.png";
      goal_figs_of_env[env].push_back(sj["file"].get<std::string>());
      cj["success"].push_back(sj);
    }
    if (!rj["groups"].empty()) {
      rj["title"] = env + fl.common + ": subgoal reachability threshold ε of level 0 (mean ± 1 std)";
      rj["file"] = "curves/" + env + "-srd.png";
      goal_figs_of_env[env].push_back(rj["file"].get<std::string>());
      cj["srd"].push_back(rj);
    }
  }
  std::set<std::string> dist_files;
  for (const auto& g : groups) {
    if (!g.has_dist) continue;
    std::string file = "curves/" + g.task() + "-dist-" + file_slug(g.label());
    const std::string stem = file;
    for (int i = 2; dist_files.count(file + ".png"); ++i) {
      file = stem;
      file += '-';
      file += std::to_string(i);
    }
    file += ".png";
    dist_files.insert(file);
    dist_fig_of[&g] = file;
    nlohmann::json dj;
    dj["title"] = g.task() + ", " + g.label() + ": ‖g − f(s_end)‖ / ‖ε_task‖ of the HL actions (" +
                  std::to_string(g.run_dirs.size()) + (g.run_dirs.size() == 1 ? " run)" : " runs)");
    dj["file"] = file;
    dj["bins"] = nlohmann::json::array();
    for (int k = 0; k < kDistBins; ++k) dj["bins"].push_back(dist_bin_label(k));
    dj["thirds"] = nlohmann::json::array();
    const double T = g.dist_total_steps;
    for (size_t t = 0; t < 3; ++t) {
      nlohmann::json th;
      std::string range = "env steps ";
      range += fmt_steps(T * static_cast<double>(t) / 3.0);
      range += "–";
      range += fmt_steps(T * static_cast<double>(t + 1) / 3.0);
      th["label"] = range;
      th["counts"] = nums_json(std::vector<double>(g.dist[t].begin(), g.dist[t].end()));
      dj["thirds"].push_back(th);
    }
    cj["dist"].push_back(dj);
  }
  write_file(out / "curves.json", cj.dump(1) + "\n");
  write_file(out / "plot.py", report_plot_script());

  ReportFiles files;
  if (opt.plots && !groups.empty()) {
    for (const auto& t : tasks) fs::remove(out / "curves" / (t + ".png"), ec);
    for (const auto& [env, table] : vs_d_table_of) fs::remove(out / "curves" / (env + "-vs-d.png"), ec);
    for (const auto& env : env_figs) fs::remove(out / "curves" / (env + "-all-d.png"), ec);
    for (const auto& [env, files_of] : goal_figs_of_env)
      for (const auto& f : files_of) fs::remove(out / f, ec);
    for (const auto& [g, f] : dist_fig_of) fs::remove(out / f, ec);
    const std::string py = python_interpreter(opt.python);
    const std::string cmd = shell_quote(py) + " " + shell_quote((out / "plot.py").string()) + " " +
                            shell_quote((out / "curves.json").string()) + " > " +
                            shell_quote((out / "plot.log").string()) + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc != 0)
      files.plot_error = "`" + py + " plot.py curves.json` failed (exit " + std::to_string(rc) +
                         "; python3-matplotlib missing?): " + read_tail(out / "plot.log", 400);
  } else if (!opt.plots) {
    files.plot_error = "figures not drawn (--no-plots); run: python3 plot.py curves.json";
  }
  for (const auto& t : tasks)
    if (fs::exists(out / "curves" / (t + ".png"))) files.pngs.push_back("curves/" + t + ".png");
  for (const auto& e : env_figs) {
    if (fs::exists(out / "curves" / (e + "-all-d.png"))) files.pngs.push_back("curves/" + e + "-all-d.png");
    if (fs::exists(out / "curves" / (e + "-vs-d.png"))) files.pngs.push_back("curves/" + e + "-vs-d.png");
  }
  for (const auto& [env, files_of] : goal_figs_of_env)
    for (const auto& f : files_of)
      if (fs::exists(out / f)) files.pngs.push_back(f);
  for (const auto& g : groups)
    if (dist_fig_of.count(&g) && fs::exists(out / dist_fig_of[&g])) files.pngs.push_back(dist_fig_of[&g]);

  // report.md
  std::string md = "# " + opt.title + "\n\n";
  md += std::to_string(n_runs) + " runs in " + std::to_string(groups.size()) + " groups over " +
        std::to_string(tasks.size()) +
        " tasks. Values are mean ± std (population std, ddof = 0) over seeds; a value without ± comes from a "
        "single run (n=1). **Bold** = best in its column when the column compares two or more groups "
        "(highest return, AULC and success rate; lowest action change and high-frequency share). Final "
        "return = the evaluation return at the last point of the common step grid; AULC = average of the "
        "trapezoids "
        "(v_k + v_{k+1}) / 2 over the grid, i.e. the mean return over training (as the authors' "
        "tools/visualise.py). "
        "Smoothness columns: mean ‖a_t − a_{t−1}‖² and share of action spectral energy above the cutoff "
        "frequency, at the final evaluation. Format: docs/report.md.\n\n";
  if (any_success)
    md +=
        "Goal tasks: Success rate = the mean evaluation success rate over the evaluations in the last 10 % "
        "of training steps (its last evaluation for a run with none there), as Table 1 of the ASRD paper "
        "(\"Subgoal Reachability in Goal Conditioned Hierarchical Reinforcement Learning\"); success AULC = "
        "the AULC of the success-rate curve.\n\n";
  if (!files.plot_error.empty()) md += "> Figures missing: " + files.plot_error + "\n\n";
  md +=
      "Files: [results.csv](results.csv) (every group, every statistic), [final.csv](tables/final.csv), "
      "[aulc.csv](tables/aulc.csv), [curves.json](curves.json) + [plot.py](plot.py) (the figures' data and "
      "script)";
  if (any_success) md += ", [success.csv](tables/success.csv), [success_aulc.csv](tables/success_aulc.csv)";
  md += ".\n\n";
  md += "## Final return\n\n" + matrix_md(groups, tasks, labels, final_m) + "\n";
  md += "## AULC (mean return over training)\n\n" + matrix_md(groups, tasks, labels, aulc_m) + "\n";
  if (any_success) {
    md += "## Success rate (last 10 % of training steps)\n\n" +
          matrix_md(groups, success_tasks, success_labels, success_m) + "\n";
    md += "## Success AULC (mean success rate over training)\n\n" +
          matrix_md(groups, success_tasks, success_labels, success_aulc_m) + "\n";
  }
  for (const auto& e : env_figs) {
    if (fs::exists(out / "curves" / (e + "-all-d.png")))
      md += "## " + e + " over physical time\n\n![" + e + "](curves/" + e + "-all-d.png)\n\n";
    md += "## " + e + " against the time divisor d\n\n";
    if (fs::exists(out / "curves" / (e + "-vs-d.png")))
      md += "![" + e + " against d](curves/" + e + "-vs-d.png)\n\n";
    md += "Final return / AULC per time divisor (mean ± std over seeds). Table: [tables/" + e +
          "-vs-d.md](tables/" + e + "-vs-d.md)\n\n" + vs_d_table_of[e] + "\n";
  }
  for (const auto& [env, files_of] : goal_figs_of_env) {
    std::string figs;
    for (const auto& f : files_of)
      if (fs::exists(out / f)) {
        figs += "![" + env;
        figs += f.ends_with("-srd.png") ? " SRD" : " success rate";
        figs += "](" + f + ")\n\n";
      }
    if (!figs.empty()) md += "## " + env + ": success rate and subgoal thresholds\n\n" + figs;
  }
  for (const auto& t : tasks) {
    const auto& gs = by_task[t];
    md += "## " + t + "\n\n";
    if (fs::exists(out / "curves" / (t + ".png"))) md += "![" + t + "](curves/" + t + ".png)\n\n";
    md += "Grid: every " + fmt_num(gs.front()->delta, "%.0f") + " env steps";
    if (std::isfinite(gs.front()->dt)) md += " (control period " + fmt_num(gs.front()->dt, "%.4g") + " s)";
    md += ". Table: [tables/" + t + ".md](tables/" + t + ".md)\n\n" + task_md(gs) + "\n";
    std::string dist_figs;
    for (const auto* g : gs)
      if (dist_fig_of.count(g) && fs::exists(out / dist_fig_of[g]))
        dist_figs += "![" + g->task() + " " + md_escape(g->label()) + "](" + dist_fig_of[g] + ")\n\n";
    if (!dist_figs.empty())
      md +=
          "Distance of the HL actions' subgoals from the state reached, ‖g − f(s_end)‖ / ‖ε_task‖, per third "
          "of training steps, summed over seeds (Fig. 5 of the ASRD paper):\n\n" +
          dist_figs;
    md += "<details><summary>runs</summary>\n\n";
    for (const auto* g : gs) {
      md += "- " + md_escape(g->label()) + ":";
      if (g->config_diff != g->variant) md += " " + md_escape(g->config_diff) + ";";
      for (const auto& d : g->run_dirs) md += " `" + d + "`";
      md += "\n";
    }
    md += "\n</details>\n\n";
  }
  {
    const CostTotals t = cost_totals(cost_rows(groups));
    md += "## Cost\n\n" + std::to_string(t.runs) + " runs, " + fmt_num(t.env_steps, "%.0f") + " env steps, " +
          hours(t.wall_s) + " wall hours, " + cpu_hours(t) + " CPU hours";
    if (t.without_cpu)
      md += " (" + std::to_string(t.without_cpu) +
            " runs without CPU time: made by a build that did not record it)";
    md +=
        ". Per run: [tables/cost.md](tables/cost.md), [cost.csv](tables/cost.csv).\n\n<details><summary>per "
        "run</summary>\n\n" +
        cost_md(groups) + "\n</details>\n";
  }
  write_file(out / "report.md", md);
  return files;
}

}  // namespace finerl
