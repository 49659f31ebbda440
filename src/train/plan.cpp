// Experiment plans: YAML -> list of cells. Format in include/finerl/train/plan.hpp and docs/reproduce.md.
#include "finerl/train/plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "finerl/core/error.hpp"

namespace finerl {
namespace {

struct Variant {
  std::string name;
  std::vector<std::pair<std::string, std::string>> sets;
};

struct Override {
  std::map<std::string, std::vector<std::string>> when;  // field -> accepted values
  std::vector<std::pair<std::string, std::string>> sets;
  std::string label;  // "overrides[1] (when: {algo: susacer, env: Ant})", for error messages
};

const char* const kAxes[] = {"algo", "env", "d", "variant"};
// The largest plan of plans/ has 300 cells; a plan that expands to more than this is a typo (`seeds: 1e5`, a
// sweep over too many keys), refused before its cells are built.
constexpr int64_t kMaxCells = 10'000;
constexpr double kMaxSteps = 9e15;          // budgets, seeds: integers exactly representable as doubles
constexpr int64_t kMaxDivisor = 1'000'000;  // env.time_divisor's range

[[noreturn]] void fail(const std::string& source, const std::string& msg) {
  throw ConfigError("plan " + source + ": " + msg);
}

std::optional<double> as_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// Shortest text that reads back as `v`; integers without a decimal point.
std::string format_number(double v) {
  if (v == std::round(v) && std::fabs(v) < 9e15) return std::to_string(static_cast<int64_t>(v));
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string scalar(const YAML::Node& n, const std::string& source, const std::string& field) {
  if (!n.IsScalar()) fail(source, field + " must be a scalar value");
  return n.Scalar();
}

std::vector<std::string> scalar_list(const YAML::Node& n, const std::string& source,
                                     const std::string& field) {
  std::vector<std::string> out;
  if (n.IsScalar()) {
    out.push_back(n.Scalar());
  } else if (n.IsSequence()) {
    for (const auto& item : n) out.push_back(scalar(item, source, field + "[]"));
  } else {
    fail(source, field + " must be a value or a list of values");
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> set_map(const YAML::Node& n, const std::string& source,
                                                         const std::string& field) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!n) return out;
  if (!n.IsMap()) fail(source, field + " must be a map of config keys to values ({key: value, ...})");
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (kv.second.IsSequence()) {  // a list value, passed as a YAML flow sequence
      std::string v = "[";
      for (size_t i = 0; i < kv.second.size(); ++i) v += (i ? ", " : "") + scalar(kv.second[i], source, key);
      out.emplace_back(key, v + "]");
    } else {
      out.emplace_back(key, scalar(kv.second, source, field + "." + key));
    }
  }
  return out;
}

std::string sanitize(const std::string& s) {
  std::string out;
  for (char c : s)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
  return out;
}

int64_t positive_int(const std::string& text, const std::string& source, const std::string& field,
                     double max = kMaxSteps) {
  const auto v = as_number(text);
  if (!v || *v != std::round(*v) || *v < 1 || *v > max)
    fail(source, field + " = " + text + " must be a positive integer (3e6 style accepted)" +
                     (max < kMaxSteps ? " of at most " + format_number(max) : ""));
  return static_cast<int64_t>(*v);
}

// base x factor rounded, at least 1; a result beyond kMaxSteps is an error naming `what`.
int64_t scaled(int64_t base, double factor, const std::string& source, const std::string& what) {
  const double v = std::round(static_cast<double>(base) * factor);
  if (!(v <= kMaxSteps))
    fail(source, what + ": " + format_number(static_cast<double>(base)) + " x " + format_number(factor) +
                     " is out of range: must be at most " + format_number(kMaxSteps));
  return std::max<int64_t>(1, static_cast<int64_t>(v));
}

// A budget at divisor d: base x d, exactly (an error naming `what` beyond kMaxSteps).
int64_t times_divisor(int64_t base, int d, const std::string& source, const std::string& what) {
  if (static_cast<double>(base) * d > kMaxSteps)
    fail(source, what + " x d: " + format_number(static_cast<double>(base)) + " x " + std::to_string(d) +
                     " is out of range: must be at most " + format_number(kMaxSteps));
  return base * d;
}

// A cell's value of an overrides `when` axis (algo, env, d, variant).
std::string axis_value(const std::string& field, const PlanCell& c) {
  return field == "algo"  ? c.algo
         : field == "env" ? c.env
         : field == "d"   ? std::to_string(c.time_divisor)
                          : c.variant;
}

bool matches(const Override& o, const PlanCell& c) {
  for (const auto& [field, values] : o.when) {
    const std::string have = axis_value(field, c);
    bool any = false;
    for (const auto& v : values) any = any || v == have;
    if (!any) return false;
  }
  return true;
}

// Every value of every `when` clause must be a value some cell has on that axis, and every clause must match
// at least one cell: otherwise the clause is a silent no-op (a typo such as `env: Hoper`). All problems are
// reported together.
void check_overrides(const std::vector<Override>& overrides, const std::vector<PlanCell>& cells,
                     const std::string& source) {
  std::vector<std::string> problems;
  for (const auto& o : overrides) {
    bool values_ok = true;
    for (const auto& [field, values] : o.when) {
      std::vector<std::string> have;  // this axis's values over all cells, in cell order
      for (const auto& c : cells) {
        const std::string v = axis_value(field, c);
        if (std::find(have.begin(), have.end(), v) == have.end()) have.push_back(v);
      }
      for (const auto& v : values) {
        if (std::find(have.begin(), have.end(), v) != have.end()) continue;
        values_ok = false;
        std::string known;
        for (const auto& h : have) known += (known.empty() ? "" : ", ") + (h.empty() ? "(none)" : h);
        problems.push_back(o.label + ": " + field + " = " + v + " matches no cell (the cells' " + field +
                           " values: " + known + ")");
      }
    }
    if (!values_ok) continue;
    bool any = false;
    for (const auto& c : cells) any = any || matches(o, c);
    if (!any) problems.push_back(o.label + " matches no cell (no cell has all of these values at once)");
  }
  if (problems.empty()) return;
  if (problems.size() == 1) fail(source, problems[0]);
  std::string msg = std::to_string(problems.size()) + " overrides problems:";
  for (const auto& p : problems) msg += "\n  " + p;
  fail(source, msg);
}

// parse_plan without the conversion of yaml-cpp's exceptions.
Plan parse_plan_yaml(const std::string& yaml_text, const std::string& source, double scale) {
  if (!(scale > 0.0) || !std::isfinite(scale))
    fail(source, "--scale = " + format_number(scale) + " is out of range: must be a finite number > 0");
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    fail(source, std::string("malformed YAML: ") + e.what());
  }
  if (!root.IsMap()) fail(source, "must be a YAML map with keys name, algos, envs, seeds, budget ...");
  static const std::set<std::string> known{
      "name",   "description", "algos",     "envs",     "time_divisors", "seeds",         "budget",
      "preset", "set",         "overrides", "variants", "sweep",         "variant_algos", "scale_keys"};
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (!known.count(k)) {
      std::string all;
      for (const auto& n : known) all += (all.empty() ? "" : ", ") + n;
      fail(source, "unknown field '" + k + "' (known: " + all + ")");
    }
  }
  Plan plan;
  plan.source = source;
  plan.scale = scale;
  plan.name = root["name"] ? sanitize(scalar(root["name"], source, "name")) : "grid";
  plan.description = root["description"] ? scalar(root["description"], source, "description") : "";
  for (const char* req : {"algos", "envs", "seeds", "budget"})
    if (!root[req]) fail(source, std::string("missing required field '") + req + "'");
  const auto algos = scalar_list(root["algos"], source, "algos");
  const auto envs = scalar_list(root["envs"], source, "envs");
  std::vector<int> divisors{1};
  if (root["time_divisors"]) {
    divisors.clear();
    for (const auto& s : scalar_list(root["time_divisors"], source, "time_divisors"))
      divisors.push_back(
          static_cast<int>(positive_int(s, source, "time_divisors[]", static_cast<double>(kMaxDivisor))));
  }
  std::vector<int64_t> seeds;
  if (root["seeds"].IsScalar()) {
    const int64_t n =
        positive_int(root["seeds"].Scalar(), source, "seeds (a count)", static_cast<double>(kMaxCells));
    for (int64_t s = 0; s < n; ++s) seeds.push_back(s);
  } else {
    for (const auto& s : scalar_list(root["seeds"], source, "seeds")) {
      const auto v = as_number(s);
      if (!v || *v != std::round(*v) || *v < 0 || *v > 9e15)  // run.seed's range
        fail(source, "seeds[] = " + s + " must be an integer in [0, 9e15]");
      seeds.push_back(static_cast<int64_t>(*v));
    }
  }
  if (algos.empty() || envs.empty() || divisors.empty() || seeds.empty())
    fail(source, "algos, envs, time_divisors and seeds must not be empty");

  const YAML::Node budget = root["budget"];
  if (!budget.IsMap() || !budget["steps"] || !budget["eval_every"])
    fail(source, "budget must be a map with at least steps and eval_every (base d = 1 values)");
  for (const auto& kv : budget) {
    const std::string k = kv.first.Scalar();
    if (k != "steps" && k != "eval_every" && k != "eval_episodes" && k != "learning_starts")
      fail(source,
           "unknown field budget." + k + " (known: steps, eval_every, eval_episodes, learning_starts)");
  }
  // steps: one base value, or a map algo -> base value (every algo of the plan named).
  std::map<std::string, int64_t> steps_by_algo;
  int64_t base_steps_all = 0;
  if (budget["steps"].IsMap()) {
    for (const auto& kv : budget["steps"])
      steps_by_algo[kv.first.Scalar()] = positive_int(scalar(kv.second, source, "budget.steps"), source,
                                                      "budget.steps." + kv.first.Scalar());
    for (const auto& a : algos)
      if (!steps_by_algo.count(a)) fail(source, "budget.steps names no value for algo " + a);
  } else {
    base_steps_all = positive_int(scalar(budget["steps"], source, "budget.steps"), source, "budget.steps");
  }
  auto base_steps_for = [&](const std::string& algo) {
    return steps_by_algo.empty() ? base_steps_all : steps_by_algo.at(algo);
  };
  const int64_t base_eval =
      positive_int(scalar(budget["eval_every"], source, "budget.eval_every"), source, "budget.eval_every");
  const int64_t eval_episodes =
      budget["eval_episodes"] ? positive_int(scalar(budget["eval_episodes"], source, "budget.eval_episodes"),
                                             source, "budget.eval_episodes")
                              : 0;
  // learning_starts: one base value, or a map algo -> base value (algos not named keep their own default).
  std::map<std::string, int64_t> ls_by_algo;
  int64_t ls_all = -1;
  if (const YAML::Node ls = budget["learning_starts"]) {
    if (ls.IsMap()) {
      for (const auto& kv : ls)
        ls_by_algo[kv.first.Scalar()] = positive_int(scalar(kv.second, source, "budget.learning_starts"),
                                                     source, "budget.learning_starts." + kv.first.Scalar());
    } else {
      ls_all = positive_int(scalar(ls, source, "budget.learning_starts"), source, "budget.learning_starts");
    }
  }
  // preset: one name for all algos ("{algo}" is replaced by the algo name) or a map algo -> preset name.
  std::map<std::string, std::string> preset_by_algo;
  std::string preset_all;
  if (root["preset"]) {
    if (root["preset"].IsMap()) {
      for (const auto& kv : root["preset"])
        preset_by_algo[kv.first.Scalar()] = scalar(kv.second, source, "preset");
    } else {
      preset_all = scalar(root["preset"], source, "preset");
    }
  }
  // "{algo}" and "{env}" (the env name in lower case: hac/drawbridge) are replaced in a preset name.
  auto preset_for = [&](const std::string& algo, const std::string& env) {
    std::string p = preset_all;
    if (!preset_by_algo.empty()) p = preset_by_algo.count(algo) ? preset_by_algo.at(algo) : std::string();
    std::string env_lower = env;
    std::transform(env_lower.begin(), env_lower.end(), env_lower.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    for (const auto& [tag, value] :
         {std::pair<std::string, std::string>{"{algo}", algo}, {"{env}", env_lower}})
      for (auto pos = p.find(tag); pos != std::string::npos; pos = p.find(tag))
        p.replace(pos, tag.size(), value);
    return p;
  };
  const auto common = set_map(root["set"], source, "set");

  std::vector<Override> overrides;
  if (root["overrides"]) {
    if (!root["overrides"].IsSequence())
      fail(source, "overrides must be a list of {when: {...}, set: {...}}");
    for (const auto& o : root["overrides"]) {
      Override ov;
      const std::string at = "overrides[" + std::to_string(overrides.size()) + "]";
      if (!o.IsMap() || !o["when"] || !o["when"].IsMap() || !o["set"])
        fail(
            source,
            at + ": each overrides[] entry needs when: {algo|env|d|variant: value(s)} and set: {key: value}");
      std::string when_text;
      for (const auto& kv : o["when"]) {
        const std::string f = kv.first.Scalar();
        if (std::find(std::begin(kAxes), std::end(kAxes), f) == std::end(kAxes))
          fail(source, at + ".when." + f + " is not a cell axis (allowed: algo, env, d, variant)");
        if (ov.when.count(f)) fail(source, at + ".when." + f + " is given twice");
        auto values = scalar_list(kv.second, source, at + ".when." + f);
        if (values.empty()) fail(source, at + ".when." + f + " is an empty list (it would match no cell)");
        std::string shown;
        for (auto& v : values) {
          shown += (shown.empty() ? "" : ", ") + v;
          if (f == "d")  // 3.0 or 3e0 is divisor 3
            if (const auto n = as_number(v); n && *n == std::round(*n) && std::fabs(*n) < 1e9)
              v = std::to_string(static_cast<int64_t>(*n));
        }
        when_text +=
            (when_text.empty() ? "" : ", ") + f + ": " + (values.size() == 1 ? shown : "[" + shown + "]");
        ov.when[f] = std::move(values);
      }
      ov.label = at + " (when: {" + when_text + "})";
      ov.sets = set_map(o["set"], source, at + ".set");
      overrides.push_back(std::move(ov));
    }
  }

  std::vector<Variant> variants;
  if (root["variants"]) {
    if (!root["variants"].IsSequence()) fail(source, "variants must be a list of {name: ..., set: {...}}");
    for (const auto& v : root["variants"]) {
      if (!v.IsMap() || !v["name"]) fail(source, "each variants[] entry needs a name");
      variants.push_back(
          {sanitize(scalar(v["name"], source, "variants[].name")), set_map(v["set"], source, "set")});
    }
  }
  if (root["sweep"]) {
    if (!root["sweep"].IsMap()) fail(source, "sweep must be a map {config.key: [values...]}");
    std::vector<Variant> product{{"", {}}};
    for (const auto& kv : root["sweep"]) {
      const std::string key = kv.first.Scalar();
      const std::string shortname = key.substr(key.rfind('.') + 1);
      std::vector<Variant> next;
      const auto values = scalar_list(kv.second, source, "sweep." + key);
      if (static_cast<double>(product.size()) * static_cast<double>(values.size()) > kMaxCells)
        fail(source, "sweep makes more than " + std::to_string(kMaxCells) + " variants");
      for (const auto& p : product)
        for (const auto& val : values) {
          Variant v = p;
          v.name += (v.name.empty() ? "" : "-") + shortname + "_" + sanitize(val);
          v.sets.emplace_back(key, val);
          next.push_back(std::move(v));
        }
      product = std::move(next);
    }
    variants.insert(variants.end(), product.begin(), product.end());
  }
  std::set<std::string> variant_algos;
  if (root["variant_algos"])
    for (const auto& a : scalar_list(root["variant_algos"], source, "variant_algos")) variant_algos.insert(a);
  std::set<std::string> scale_keys;
  if (root["scale_keys"])
    for (const auto& k : scalar_list(root["scale_keys"], source, "scale_keys")) scale_keys.insert(k);

  auto scale_value = [&](const std::string& key, const std::string& value) {
    if (scale == 1.0 || !scale_keys.count(key)) return value;
    const auto v = as_number(value);
    if (!v) fail(source, "scale_keys names " + key + " but its value '" + value + "' is not a number");
    if (*v == std::round(*v) && std::fabs(*v) <= kMaxSteps)
      return format_number(static_cast<double>(scaled(static_cast<int64_t>(*v), scale, source, key)));
    if (!std::isfinite(*v * scale))
      fail(source,
           "scale_keys: " + key + " = " + value + " x --scale " + format_number(scale) + " is not finite");
    return format_number(*v * scale);
  };
  // Every cell is built below: count them first.
  double n_cells = 0;
  for (const auto& algo : algos) {
    const bool use_variants = !variants.empty() && (variant_algos.empty() || variant_algos.count(algo));
    n_cells += use_variants ? static_cast<double>(variants.size()) : 1.0;
  }
  n_cells *= static_cast<double>(seeds.size()) * static_cast<double>(envs.size()) *
             static_cast<double>(divisors.size());
  if (n_cells > kMaxCells)
    fail(source, "the plan expands to " + format_number(n_cells) + " cells, more than the " +
                     std::to_string(kMaxCells) + " a plan may have");

  std::set<std::string> names;
  for (int64_t seed : seeds)
    for (const auto& env : envs)
      for (int d : divisors)
        for (const auto& algo : algos) {
          const bool use_variants = !variants.empty() && (variant_algos.empty() || variant_algos.count(algo));
          const std::vector<Variant> vs = use_variants ? variants : std::vector<Variant>{{"", {}}};
          for (const auto& var : vs) {
            PlanCell c;
            c.index = static_cast<int>(plan.cells.size());
            c.algo = algo;
            c.env = env;
            c.time_divisor = d;
            c.seed = seed;
            c.variant = var.name;
            c.preset = preset_for(algo, env);
            c.steps = scaled(times_divisor(base_steps_for(algo), d, source, "budget.steps"), scale, source,
                             "budget.steps x d x --scale");
            c.eval_every = scaled(times_divisor(base_eval, d, source, "budget.eval_every"), scale, source,
                                  "budget.eval_every x d x --scale");
            c.eval_episodes = eval_episodes;
            const int64_t base_ls = ls_by_algo.count(algo) ? ls_by_algo.at(algo) : ls_all;
            if (base_ls >= 0)
              c.sets.emplace_back(
                  algo + ".learning_starts",
                  std::to_string(scaled(base_ls, scale, source,
                                        "budget.learning_starts x --scale")));  // x d by the agent
            for (const auto& [k, v] : common) c.sets.emplace_back(k, scale_value(k, v));
            for (const auto& [k, v] : var.sets) c.sets.emplace_back(k, scale_value(k, v));
            for (const auto& o : overrides)
              if (matches(o, c))
                for (const auto& [k, v] : o.sets) c.sets.emplace_back(k, scale_value(k, v));
            c.name = sanitize(env) + "-d" + std::to_string(d) + "-" + sanitize(algo) +
                     (var.name.empty() ? "" : "-" + var.name) + "-s" + std::to_string(seed);
            if (!names.insert(c.name).second) fail(source, "two cells are both named " + c.name);
            plan.cells.push_back(std::move(c));
          }
        }
  check_overrides(overrides, plan.cells, source);
  return plan;
}
}  // namespace

Plan parse_plan(const std::string& yaml_text, const std::string& source, double scale) {
  try {
    return parse_plan_yaml(yaml_text, source, scale);
  } catch (const YAML::Exception& e) {  // a node of an unexpected kind that a check above missed
    fail(source, std::string("malformed plan: ") + e.what());
  }
}

Plan load_plan(const std::string& path, double scale) {
  std::ifstream in(path);
  if (!in) throw UsageError("--plan " + path + ": cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_plan(ss.str(), path, scale);
}

std::vector<std::string> train_args(const PlanCell& c, const std::string& run_dir, int threads) {
  std::vector<std::string> a{"--algo",         c.algo,
                             "--env",          c.env,
                             "--time-divisor", std::to_string(c.time_divisor),
                             "--seed",         std::to_string(c.seed),
                             "--steps",        std::to_string(c.steps),
                             "--out",          run_dir,
                             "--threads",      std::to_string(threads)};
  if (!c.preset.empty()) a.insert(a.end(), {"--preset", c.preset});
  a.insert(a.end(), {"--set", "train.eval_every=" + std::to_string(c.eval_every)});
  if (c.eval_episodes > 0)
    a.insert(a.end(), {"--set", "train.eval_episodes=" + std::to_string(c.eval_episodes)});
  for (const auto& [k, v] : c.sets) a.insert(a.end(), {"--set", k + "=" + v});
  return a;
}

std::string shell_quote(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) ||
                      std::string("._-/=+,:@%").find(c) != std::string::npos);
  if (plain) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace finerl
