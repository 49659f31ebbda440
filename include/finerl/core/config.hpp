#pragma once
// Config: the tree of run settings, keyed "<section>.<name>" ("train.steps", "acerac.alpha",
// "env.time_divisor"). Loaded from YAML (nested maps are flattened to dotted keys), overridden with `--set
// a.b=c`, read by components through typed getters that validate and record every key they read (with its
// default, if it was unset). After all components are built, `unused_keys()` lists keys nobody read: the CLI
// reports them as unknown. `to_yaml()` writes the fully resolved tree (every key read, defaults included) as
// the run's config.yaml.
//
// Errors name the key, the bad value and the accepted range, e.g.
//   ConfigError: acerac.alpha = 1.5 is out of range: must be in [0, 1)
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "finerl/core/error.hpp"

namespace finerl {

// A numeric range for validation. Bounds are inclusive unless the *_open flag is set.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  static Range any() { return {}; }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }  // (0, inf)
  static Range non_negative() {
    return {0.0, std::numeric_limits<double>::infinity(), false, false};
  }                                                                           // [0, inf)
  static Range closed(double a, double b) { return {a, b, false, false}; }    // [a, b]
  static Range half_open(double a, double b) { return {a, b, false, true}; }  // [a, b)
  static Range open(double a, double b) { return {a, b, true, true}; }        // (a, b)
  static Range at_least(double a) { return {a, std::numeric_limits<double>::infinity(), false, false}; }
  bool contains(double v) const;
  std::string describe() const;  // "[0, 1)", "> 0", ">= 1" ...
};

class Config {
 public:
  Config() = default;
  static Config from_yaml_string(const std::string& text, const std::string& source = "<string>");
  static Config from_yaml_file(const std::string& path);

  // Overrides. `assignment` is "a.b=value"; the value is a YAML scalar or flow sequence ("[256, 256]").
  void set_assignment(const std::string& assignment);
  void set(const std::string& key, const std::string& value);
  void set_list(const std::string& key, const std::vector<std::string>& values);
  // Keys from `other` are copied in unless already present here (used for layering presets under user
  // values).
  void merge_defaults(const Config& other);

  bool has(const std::string& key) const;
  void erase(const std::string& key);

  // Typed getters. Each records the key as used; if unset, the default is recorded into the resolved tree.
  double get_double(const std::string& key, double def, Range range = Range::any()) const;
  // Integers accept "3e6" / "1e5" when the value is an exact integer.
  int64_t get_int(const std::string& key, int64_t def, Range range = Range::any()) const;
  bool get_bool(const std::string& key, bool def) const;
  std::string get_string(const std::string& key, const std::string& def,
                         const std::vector<std::string>& allowed = {}) const;
  std::vector<int64_t> get_int_list(const std::string& key, const std::vector<int64_t>& def,
                                    Range element_range = Range::any()) const;
  std::vector<double> get_double_list(const std::string& key, const std::vector<double>& def,
                                      Range element_range = Range::any()) const;
  std::vector<std::string> get_string_list(const std::string& key, const std::vector<std::string>& def) const;

  // Keys set (from YAML or --set) that no getter has read, sorted.
  std::vector<std::string> unused_keys() const;
  // Throws ConfigError listing unused keys (with a did-you-mean suggestion among the known keys) if any.
  void check_all_used() const;
  // All keys currently present (set or recorded defaults), sorted.
  std::vector<std::string> keys() const;
  // Raw value as written in the resolved YAML (scalar text or "[a, b]").
  std::string raw(const std::string& key) const;

  // The resolved tree as nested YAML (dotted keys unflattened), stable key order.
  std::string to_yaml() const;

 private:
  struct Value {
    std::vector<std::string> items;  // one item for a scalar
    bool is_list = false;
  };
  const Value* find(const std::string& key) const;
  void record(const std::string& key, const Value& v) const;

  mutable std::map<std::string, Value> values_;
  mutable std::set<std::string> used_;
};

// The candidate closest to `word` by edit distance (case-insensitive, adjacent transpositions count 1), if it
// is close enough to be a plausible typo; used for "did you mean" hints (config keys, env and algo names).
std::optional<std::string> did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
// Shortest text that parses back to exactly `v` ("0.001", "1e-07", "3000000").
std::string format_double(double v);

}  // namespace finerl
