// Report data: load run folders, group them, resample and aggregate (definitions in report.hpp).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "finerl/core/config.hpp"
#include "finerl/core/error.hpp"
#include "finerl/train/report.hpp"

namespace fs = std::filesystem;

namespace finerl {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r' && c != '"') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

double to_double(const std::string& s) {
  if (s.empty()) return kNaN;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() ? kNaN : v;
}

// Keys that do not define an experiment: they may differ between the seeds of one group.
bool bookkeeping_key(const std::string& key) {
  const std::string last = key.substr(key.rfind('.') + 1);
  static const std::set<std::string> names{
      "seed",  "out",  "out_dir",   "dir",         "run_dir",  "threads",          "resume",
      "force", "name", "log_every", "log_every_s", "progress", "checkpoint_every", "tag"};
  return names.count(last) > 0 || last.find("seed") != std::string::npos;
}

std::string config_value(const RunData& r, const std::string& key, const std::string& file) {
  auto it = r.config.find(key);
  if (it == r.config.end()) throw IoError(file + ": the resolved config has no " + key);
  return it->second;
}

double most_common_interval(const std::vector<std::vector<double>>& step_lists) {
  std::map<double, int> count;
  for (const auto& s : step_lists)
    for (size_t i = 1; i < s.size(); ++i)
      if (s[i] > s[i - 1]) ++count[s[i] - s[i - 1]];
  double best = 0.0;
  int best_n = 0;
  for (const auto& [d, n] : count)
    if (n > best_n) best = d, best_n = n;  // ties: the smaller interval
  return best;
}

}  // namespace

std::vector<double> RunData::column(const std::string& name) const {
  std::vector<double> out(rows.size(), kNaN);
  auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return out;
  const auto j = static_cast<size_t>(it - columns.begin());
  for (size_t i = 0; i < rows.size(); ++i) out[i] = j < rows[i].size() ? rows[i][j] : kNaN;
  return out;
}

bool RunData::has_values(const std::string& name) const {
  for (double v : column(name))
    if (std::isfinite(v)) return true;
  return false;
}

double final_success(const RunData& run) {
  const auto steps = run.column("env_step"), success = run.column("eval_success_rate");
  double sum = 0.0, last = kNaN;
  int n = 0;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (!std::isfinite(steps[i]) || !std::isfinite(success[i])) continue;
    last = success[i];
    if (10.0 * steps[i] >= 9.0 * run.total_steps) sum += success[i], ++n;  // exact for integer steps
  }
  return n > 0 ? sum / n : last;
}

std::string dist_bin_column(int k) {
  std::string s = "dist_hist_";
  if (k < 10) s += '0';
  s += std::to_string(k);
  return s;
}

std::string dist_bin_label(int k) {
  auto pow2 = [](int e) {
    std::string s = "2^";
    s += std::to_string(e);
    return s;
  };
  std::string s = "[";
  s += k == 0 ? std::string("0") : pow2(k - 9);
  s += ", ";
  s += k == kDistBins - 1 ? std::string("inf") : pow2(k - 8);
  s += ")";
  return s;
}

int training_third(double env_step, double total_steps) {
  if (3.0 * env_step <= total_steps) return 0;
  return 3.0 * env_step <= 2.0 * total_steps ? 1 : 2;
}

std::array<DistCounts, 3> dist_histogram(const RunData& run, double total_steps) {
  std::array<DistCounts, 3> out{};
  std::vector<std::vector<double>> bins;
  for (int k = 0; k < kDistBins; ++k) {
    bins.push_back(run.column(dist_bin_column(k)));
    if (std::find(run.columns.begin(), run.columns.end(), dist_bin_column(k)) == run.columns.end())
      return out;
  }
  const auto steps = run.column("env_step"), episodes = run.column("episodes");
  double prev = 0.0;
  for (size_t i = 0; i < steps.size(); ++i) {
    if (!std::isfinite(episodes[i])) continue;
    const double n_episodes = episodes[i] - prev;  // the rows average over these training episodes
    prev = episodes[i];
    bool complete = std::isfinite(steps[i]);
    for (const auto& b : bins) complete = complete && std::isfinite(b[i]);
    if (!complete) continue;  // rows before any training: NaN
    auto& third = out[static_cast<size_t>(training_third(steps[i], total_steps))];
    for (size_t k = 0; k < bins.size(); ++k) third[k] += bins[k][i] * n_episodes;
  }
  return out;
}

RunData load_run(const std::string& dir) {
  RunData r;
  r.dir = dir;
  const std::string cfg_path = (fs::path(dir) / "config.yaml").string();
  if (!fs::exists(cfg_path)) throw IoError(dir + ": no config.yaml (not a run folder)");
  try {
    const Config cfg = Config::from_yaml_file(cfg_path);
    for (const auto& k : cfg.keys()) r.config[k] = cfg.raw(k);
  } catch (const Error& e) {
    throw IoError(cfg_path + ": " + e.what());
  }
  r.algo = config_value(r, "run.algo", cfg_path);
  r.env = config_value(r, "run.env", cfg_path);
  // Integers read back from text: checked before the cast (a hand-edited 1e300 must not be undefined behaviour).
  auto integer = [&](const char* name, double lo, double hi) {
    const double v = to_double(config_value(r, name, cfg_path));
    if (!(v >= lo && v <= hi && v == std::floor(v)))
      throw IoError(cfg_path + ": " + name + " = " + config_value(r, name, cfg_path) +
                    " is not an integer in [" + format_double(lo) + ", " + format_double(hi) + "]");
    return v;
  };
  r.time_divisor = static_cast<int>(integer("env.time_divisor", 1, 1e6));
  r.seed = static_cast<int64_t>(integer("run.seed", -9.2e18, 9.2e18));

  const std::string csv_path = (fs::path(dir) / "metrics.csv").string();
  std::ifstream in(csv_path);
  if (!in) throw IoError(dir + ": cannot read metrics.csv");
  std::string line;
  if (!std::getline(in, line)) throw IoError(csv_path + ": empty file (no header)");
  r.columns = split_csv(line);
  if (std::find(r.columns.begin(), r.columns.end(), "env_step") == r.columns.end() ||
      std::find(r.columns.begin(), r.columns.end(), "eval_return_mean") == r.columns.end())
    throw IoError(csv_path + ": header lacks env_step or eval_return_mean");
  while (std::getline(in, line)) {
    if (line.empty() || line == "\r") continue;
    const auto cells = split_csv(line);
    if (cells.size() != r.columns.size()) break;  // a torn last line of a run that is still writing
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(to_double(c));
    r.rows.push_back(std::move(row));
  }
  double status_total = kNaN, status_steps = kNaN, status_wall = kNaN;
  r.cpu_time_s = kNaN;
  std::ifstream st(fs::path(dir) / "status.json");
  if (st) {
    try {
      const auto j = nlohmann::json::parse(st);
      r.state = j.value("state", "");
      const auto number = [&](const char* k) {
        return j.contains(k) && j[k].is_number() ? j[k].get<double>() : kNaN;
      };
      status_total = number("total_steps");
      status_steps = number("env_step");
      status_wall = number("wall_time_s");
      r.cpu_time_s = number("cpu_time_s");
    } catch (const nlohmann::json::exception&) {
      r.state.clear();
    }
  }
  const auto last_finite = [&](const char* column) {
    double v = kNaN;
    for (double x : r.column(column))
      if (std::isfinite(x)) v = x;
    return v;
  };
  r.env_steps = std::isfinite(status_steps) ? status_steps : last_finite("env_step");
  r.wall_time_s = std::isfinite(status_wall) ? status_wall : last_finite("wall_time_s");
  const auto steps_it = r.config.find("train.steps");
  r.total_steps = steps_it != r.config.end() ? to_double(steps_it->second) : kNaN;
  if (!(r.total_steps > 0)) r.total_steps = status_total;
  if (!(r.total_steps > 0)) {
    r.total_steps = 0.0;
    for (double s : r.column("env_step"))
      if (std::isfinite(s)) r.total_steps = std::max(r.total_steps, s);
  }
  return r;
}

std::vector<std::string> find_runs(const std::vector<std::string>& roots) {
  std::set<std::string> found;
  auto is_run = [](const fs::path& p) {
    return fs::exists(p / "config.yaml") && fs::exists(p / "metrics.csv");
  };
  for (const auto& root : roots) {
    if (!fs::is_directory(root)) throw IoError("--runs " + root + ": not a directory");
    if (is_run(root)) {
      found.insert(fs::path(root).lexically_normal().string());
      continue;
    }
    for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied);
         it != fs::recursive_directory_iterator(); ++it) {
      if (!it->is_directory()) continue;
      if (is_run(it->path())) {
        found.insert(it->path().lexically_normal().string());
        it.disable_recursion_pending();  // a run's checkpoints/ holds no further runs
      }
    }
  }
  return {found.begin(), found.end()};
}

std::vector<double> resample(const std::vector<double>& steps, const std::vector<double>& values,
                             double delta, size_t n_points) {
  std::vector<double> out(n_points, kNaN);
  for (size_t i = 0; i < steps.size() && i < values.size(); ++i) {
    if (!std::isfinite(steps[i]) || steps[i] < 0) continue;
    const double k = delta > 0 ? std::ceil(steps[i] / delta - 1e-9) : 0.0;
    if (k >= static_cast<double>(n_points)) continue;
    out[static_cast<size_t>(k)] = values[i];  // rows are in step order: the last one in the bucket wins
  }
  return out;
}

double aulc(const std::vector<double>& c) {
  double sum = 0.0;
  int n = 0;
  for (size_t k = 0; k + 1 < c.size(); ++k)
    if (std::isfinite(c[k]) && std::isfinite(c[k + 1])) sum += 0.5 * (c[k] + c[k + 1]), ++n;
  if (n > 0) return sum / n;
  for (double v : c)
    if (std::isfinite(v)) return v;  // a single evaluation: its value
  return kNaN;
}

Stat stat_of(const std::vector<double>& xs) {
  Stat s;
  double sum = 0.0;
  for (double x : xs)
    if (std::isfinite(x)) sum += x, ++s.n;
  if (s.n == 0) return {kNaN, kNaN, 0};
  s.mean = sum / s.n;
  double sq = 0.0;
  for (double x : xs)
    if (std::isfinite(x)) sq += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(sq / s.n);
  return s;
}

std::string GroupResult::label() const {
  return variant.empty() ? algo : algo + " (" + variant + ")";
}
std::string GroupResult::task() const {
  return env + "-d" + std::to_string(time_divisor);
}

namespace {

using BucketKey = std::tuple<std::string, int, std::string>;  // (env, d, algo)

std::string config_value(const RunData* r, const std::string& k) {
  const auto it = r->config.find(k);
  if (it == r->config.end()) return "-";
  return it->second.empty() ? std::string("\"\"") : it->second;
}

// A key as labels show it: without the algorithm's prefix ("std" for "acerac.std") or "run." ("preset").
std::string short_key(const std::string& algo, const std::string& k) {
  const std::string prefix = algo + ".";
  if (k.rfind(prefix, 0) == 0) return k.substr(prefix.size());
  if (k.rfind("run.", 0) == 0) return k.substr(4);
  return k;
}

// The non-bookkeeping keys whose values differ between the runs of one bucket.
std::set<std::string> differing_keys(const std::vector<const RunData*>& members) {
  std::set<std::string> all_keys, differing;
  for (const auto* r : members)
    for (const auto& [k, v] : r->config) all_keys.insert(k);
  for (const auto& k : all_keys) {
    if (bookkeeping_key(k)) continue;
    const auto first = members.front()->config.find(k);
    for (const auto* r : members) {
      const auto it = r->config.find(k);
      const bool same = (it == r->config.end()) == (first == members.front()->config.end()) &&
                        (it == r->config.end() || it->second == first->second);
      if (!same) differing.insert(k);
    }
  }
  return differing;
}

// The variant label of every run of one algorithm at one d, over all its tasks' buckets at once, so that the
// same configuration gets the same label on every task (a table row is a label) even where a task has only
// some of the variants (a grid still running).
std::map<const RunData*, std::string> variant_labels(
    const std::vector<const std::vector<const RunData*>*>& buckets, const std::string& algo) {
  std::set<std::string> differing;  // keys that differ inside some task's bucket
  for (const auto* b : buckets)
    for (const auto& k : differing_keys(*b)) differing.insert(k);
  auto tuple_of = [&](const RunData* r, const std::vector<std::string>& ks) {
    std::vector<std::string> t;
    for (const auto& k : ks) t.push_back(config_value(r, k));
    return t;
  };
  // The groups the keys ks tell apart, summed over the buckets (groups never span tasks).
  auto distinct = [&](const std::vector<std::string>& ks) {
    size_t n = 0;
    for (const auto* b : buckets) {
      std::set<std::vector<std::string>> s;
      for (const auto* r : *b) s.insert(tuple_of(r, ks));
      n += s.size();
    }
    return n;
  };
  // A group is one combination of values of the differing keys; its label names only as many of them as
  // are needed to tell the groups apart (a preset or a sweep moves many keys together: one of them suffices).
  const std::vector<std::string> all_differing(differing.begin(), differing.end());
  const size_t n_groups = distinct(all_differing);
  std::vector<size_t> n_values, order(all_differing.size());
  for (const auto& k : all_differing) n_values.push_back(distinct({k}));
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const bool pa = all_differing[a] == "run.preset", pb = all_differing[b] == "run.preset";
    if (pa != pb) return pa;           // a preset names many keys at once
    return n_values[a] > n_values[b];  // then the keys that split the most
  });
  std::vector<std::string> named;
  for (size_t i : order) {
    if (distinct(named) == n_groups) break;
    std::vector<std::string> with = named;
    with.push_back(all_differing[i]);
    if (distinct(with) > distinct(named)) named = with;
  }
  std::sort(named.begin(), named.end());
  // One-at-a-time variants (a plan of "base" plus one change each): a key whose value most groups share
  // (a strict majority of the groups of all tasks) is named only in the groups that differ from it, so each
  // group is labelled by its own change and the base group by the algorithm alone. Keys without a majority
  // value (a sweep's axes) are named in every group. The labels stay distinct within a task: two of its groups
  // differ in some named key, and there at least one of them shows its value.
  std::vector<std::vector<std::string>> group_tuples;  // one per (task, group)
  for (const auto* b : buckets) {
    std::set<std::vector<std::string>> s;
    for (const auto* r : *b) s.insert(tuple_of(r, named));
    group_tuples.insert(group_tuples.end(), s.begin(), s.end());
  }
  std::map<std::string, std::string> majority;  // key -> value held by more than half of the groups
  for (size_t i = 0; i < named.size(); ++i) {
    std::map<std::string, size_t> count;
    for (const auto& t : group_tuples) ++count[t[i]];
    for (const auto& [v, c] : count)
      if (2 * c > group_tuples.size()) majority[named[i]] = v;
  }
  std::map<const RunData*, std::string> labels;
  for (const auto* b : buckets)
    for (const auto* r : *b) {
      std::string v;
      for (const auto& k : named) {
        const auto m = majority.find(k);
        if (m != majority.end() && m->second == config_value(r, k)) continue;
        v += (v.empty() ? "" : ", ") + short_key(algo, k) + "=" + config_value(r, k);
      }
      labels[r] = v;
    }
  return labels;
}

// The plan variant of a run that `finerl grid` made, read from its folder name "<env>-d<d>-<algo>[-<variant>]-s<seed>"
// (the grid's cell name; env, d, algo and seed come from the run's config): "" for a cell without a variant,
// nullopt for a folder named otherwise (a run made by hand).
std::optional<std::string> grid_variant(const RunData& r) {
  fs::path dir = fs::path(r.dir).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // "runs/x/"
  const std::string name = dir.filename().string();
  const std::string head = r.env + "-d" + std::to_string(r.time_divisor) + "-" + r.algo;
  const std::string tail = "-s" + std::to_string(r.seed);
  if (name.size() < head.size() + tail.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return std::nullopt;
  const std::string mid = name.substr(head.size(), name.size() - head.size() - tail.size());
  if (mid.empty()) return std::string();
  if (mid.size() < 2 || mid[0] != '-') return std::nullopt;
  return mid.substr(1);
}

// Labels from the plan's variant names, for an algorithm at one d whose runs were all made by a grid and whose
// runs of one name (per task) have the same resolved configuration up to bookkeeping keys, `run.preset` (a
// preset only says where the values came from: a copied cell or a renamed preset keeps its group) and keys that
// only some of them record (added to finerl between their builds). nullopt
// otherwise: then the labels are derived from the config keys, so that no label ever merges two configurations.
std::optional<std::map<const RunData*, std::string>> plan_variant_labels(
    const std::vector<const std::vector<const RunData*>*>& buckets) {
  std::map<const RunData*, std::string> labels;
  for (const auto* b : buckets) {
    std::map<std::string, std::vector<const RunData*>> by_name;
    for (const auto* r : *b) {
      const auto v = grid_variant(*r);
      if (!v) return std::nullopt;
      labels[r] = *v;
      by_name[*v].push_back(r);
    }
    for (const auto& [name, rs] : by_name)
      for (const auto& k : differing_keys(rs)) {
        if (k == "run.preset") continue;
        // A key that some runs lack and the others hold at one value was added to finerl between their
        // builds (a new key keeps the old behaviour by default): the same configuration.
        std::set<std::string> present;
        for (const auto* r : rs)
          if (const auto it = r->config.find(k); it != r->config.end()) present.insert(it->second);
        if (present.size() > 1) return std::nullopt;
      }
  }
  return labels;
}

}  // namespace

std::vector<GroupResult> analyse_runs(const std::vector<RunData>& runs) {
  // Buckets by (env, d, algo); inside, the plan's variant names (runs made by a grid) or else the differing
  // non-bookkeeping keys form the groups, labelled per (d, algo) across the tasks.
  std::map<BucketKey, std::vector<const RunData*>> buckets;
  for (const auto& r : runs) buckets[{r.env, r.time_divisor, r.algo}].push_back(&r);
  std::map<std::pair<int, std::string>, std::vector<const std::vector<const RunData*>*>> by_algo;
  for (const auto& [key, members] : buckets)
    by_algo[{std::get<1>(key), std::get<2>(key)}].push_back(&members);
  std::map<const RunData*, std::string> labels;
  for (const auto& [k, bs] : by_algo) {
    auto from_plan = plan_variant_labels(bs);
    labels.merge(from_plan ? *from_plan : variant_labels(bs, k.second));
  }
  std::vector<GroupResult> out;
  for (const auto& [key, members] : buckets) {
    const std::set<std::string> differing = differing_keys(members);
    const std::string& algo = std::get<2>(key);  // clang < 16 cannot capture a structured binding
    auto describe = [&](const RunData* r) {
      std::string v;
      for (const auto& k : differing)
        v += (v.empty() ? "" : ", ") + short_key(algo, k) + "=" + config_value(r, k);
      return v;
    };
    std::map<std::string, std::vector<const RunData*>> by_variant;
    std::map<std::string, std::string> diff_of;
    for (const auto* r : members) {
      const std::string& v = labels.at(r);
      by_variant[v].push_back(r);
      diff_of[v] = describe(r);
    }
    for (const auto& [variant, rs] : by_variant) {
      GroupResult g;
      g.env = std::get<0>(key);
      g.time_divisor = std::get<1>(key);
      g.algo = std::get<2>(key);
      g.variant = variant;
      g.config_diff = diff_of[variant];
      std::vector<std::vector<double>> step_lists;
      double last = 0.0;
      g.dt = kNaN;
      for (const auto* r : rs) {
        g.run_dirs.push_back(r->dir);
        g.costs.push_back({r->dir, r->state, r->seed, r->env_steps, r->wall_time_s, r->cpu_time_s});
        g.finished += r->state == "finished";
        step_lists.push_back(r->column("env_step"));
        for (double s : step_lists.back())
          if (std::isfinite(s)) last = std::max(last, s);
        const auto phys = r->column("physical_time");
        for (size_t i = 0; i < phys.size() && !std::isfinite(g.dt); ++i)
          if (step_lists.back()[i] > 0 && std::isfinite(phys[i])) g.dt = phys[i] / step_lists.back()[i];
      }
      g.delta = most_common_interval(step_lists);
      // The grid follows the runs' evaluation interval, but a file whose steps are far apart relative to it
      // (hand-edited, or torn) must not ask for billions of points: it gets a coarser grid.
      if (g.delta > 0 && last / g.delta > static_cast<double>(kMaxGridPoints - 1))
        g.delta = std::ceil(last / static_cast<double>(kMaxGridPoints - 1));
      const size_t n_points = g.delta > 0 ? static_cast<size_t>(std::ceil(last / g.delta - 1e-9)) + 1 : 1;
      for (size_t k = 0; k < n_points; ++k) g.steps.push_back(static_cast<double>(k) * g.delta);
      std::vector<std::vector<double>> curves, success_curves;
      std::vector<double> finals, aulcs, smooth, hf, success, success_aulcs;
      std::set<std::string> srd_columns;
      bool any_success = false;
      for (const auto* r : rs) {
        const auto steps = r->column("env_step");
        curves.push_back(resample(steps, r->column("eval_return_mean"), g.delta, n_points));
        aulcs.push_back(aulc(curves.back()));
        finals.push_back(curves.back().back());
        smooth.push_back(resample(steps, r->column("action_smoothness"), g.delta, n_points).back());
        hf.push_back(resample(steps, r->column("action_hf_share"), g.delta, n_points).back());
        success.push_back(final_success(*r));
        success_curves.push_back(resample(steps, r->column("eval_success_rate"), g.delta, n_points));
        success_aulcs.push_back(aulc(success_curves.back()));
        any_success = any_success || std::isfinite(success.back());
        for (const auto& c : r->columns)
          if (c.rfind("srd_l", 0) == 0 && c.size() > 5 && std::isdigit(static_cast<unsigned char>(c[5])) &&
              r->has_values(c))
            srd_columns.insert(c);  // srd_l<level>_<key>
      }
      // Mean, std and count over the runs at each grid point.
      auto band = [n_points](const std::vector<std::vector<double>>& cs, std::vector<double>& mean,
                             std::vector<double>& sd, std::vector<int>& n) {
        for (size_t k = 0; k < n_points; ++k) {
          std::vector<double> at;
          for (const auto& c : cs) at.push_back(c[k]);
          const Stat s = stat_of(at);
          mean.push_back(s.mean);
          sd.push_back(s.std);
          n.push_back(s.n);
        }
      };
      band(curves, g.curve_mean, g.curve_std, g.curve_n);
      g.final_return = stat_of(finals);
      g.aulc = stat_of(aulcs);
      g.smoothness = stat_of(smooth);
      g.hf_share = stat_of(hf);
      g.success = stat_of(success);
      g.success_aulc = stat_of(success_aulcs);
      if (any_success) band(success_curves, g.success_mean, g.success_std, g.success_n);
      for (const auto& c : srd_columns) {
        std::vector<std::vector<double>> cs;
        for (const auto* r : rs)
          cs.push_back(resample(r->column("env_step"), r->column(c), g.delta, n_points));
        auto& curve = g.srd[c];
        band(cs, curve.mean, curve.std, curve.n);
      }
      for (const auto* r : rs) {
        g.dist_total_steps = std::max(g.dist_total_steps, r->total_steps);
        g.has_dist = g.has_dist || r->has_values(dist_bin_column(0));
      }
      if (g.has_dist) {
        for (const auto* r : rs) {
          const auto h = dist_histogram(*r, g.dist_total_steps);  // thirds of the group's training length
          for (size_t t = 0; t < 3; ++t)
            for (size_t k = 0; k < static_cast<size_t>(kDistBins); ++k) g.dist[t][k] += h[t][k];
        }
      }
      out.push_back(std::move(g));
    }
  }
  return out;
}

}  // namespace finerl
