// Config tree: YAML in, flat dotted keys inside, typed validated getters, nested YAML out.
// Values are kept as the text the user wrote (YAML scalars); getters parse that text, so the resolved
// config.yaml shows exactly what was given, and a value round-trips through to_yaml()/from_yaml_string()
// unchanged.
#include "finerl/core/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "finerl/core/text.hpp"

namespace finerl {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
size_t edit_distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

// Keys are dot-separated segments of letters, digits, '_' and '-'.
void check_key(const std::string& key) {
  bool ok = !key.empty() && key.front() != '.' && key.back() != '.' && key.find("..") == std::string::npos;
  for (char c : key)
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.');
  if (!ok)
    throw ConfigError("invalid config key '" + key +
                      "': keys are dot-separated names of letters, digits, '_' and '-' (e.g. train.steps)");
}

// Values are printable UTF-8 text (YAML 1.2's character set; tabs and newlines are the only control
// characters). yaml-cpp reads other bytes, or a carriage return at the very end of a file, into a value
// unchanged, but its emitter writes them so that they read back as another value from the run's config.yaml.
void check_text(const std::string& key, const std::string& value) {
  const auto* p = reinterpret_cast<const unsigned char*>(value.data());
  const size_t n = value.size();
  for (size_t i = 0; i < n;) {
    const unsigned c = p[i];
    size_t len = 0;                 // 0: not a lead byte
    unsigned lo = 0x80, hi = 0xBF;  // range of the second byte (excludes overlongs, surrogates, > U+10FFFF)
    if (c < 0x80) {
      len = 1;
    } else if (c >= 0xC2 && c <= 0xDF) {
      len = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      lo = c == 0xE0 ? 0xA0 : 0x80;
      hi = c == 0xED ? 0x9F : 0xBF;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      lo = c == 0xF0 ? 0x90 : 0x80;
      hi = c == 0xF4 ? 0x8F : 0xBF;
    }
    if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02x", c);
      throw ConfigError("config key '" + key + "': the value has the control character " + byte +
                        " at offset " + std::to_string(i) +
                        " (values are text: tabs and newlines are the only control characters allowed)");
    }
    bool ok = len > 0 && i + len <= n;
    for (size_t k = 1; ok && k < len; ++k)
      ok = k == 1 ? p[i + 1] >= lo && p[i + 1] <= hi : (p[i + k] & 0xC0) == 0x80;
    if (!ok) {
      char byte[8];
      std::snprintf(byte, sizeof byte, "0x%02x", c);
      throw ConfigError("config key '" + key + "': the value is not UTF-8 text (byte " + byte +
                        " at offset " + std::to_string(i) + ")");
    }
    i += len;
  }
}

// Parses the whole of `text` as a double (YAML spellings of infinity accepted); nullopt if it is not a
// number.
std::optional<double> parse_double(const std::string& text) {
  const std::string t = to_lower(trim(text));
  if (t == ".inf" || t == "+.inf") return std::numeric_limits<double>::infinity();
  if (t == "-.inf") return -std::numeric_limits<double>::infinity();
  if (t == ".nan") return std::numeric_limits<double>::quiet_NaN();
  if (t.empty() || std::isspace(static_cast<unsigned char>(t[0]))) return std::nullopt;
  // strtod also takes hex floats and "infinity"; only decimal notation is a config number.
  if (t.find('x') != std::string::npos) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size()) return std::nullopt;
  if (errno == ERANGE && std::isinf(v)) return std::nullopt;  // overflow: "1e999"
  return v;
}

std::string range_message(const std::string& what, const std::string& text, const Range& r) {
  const bool interval = std::isfinite(r.lo) && std::isfinite(r.hi);
  return what + " = " + text + " is out of range: must be " + (interval ? "in " : "") + r.describe();
}

double to_double_checked(const std::string& what, const std::string& text, const Range& range) {
  const auto v = parse_double(text);
  if (!v) throw ConfigError(what + " = " + text + " is not a number");
  if (!std::isfinite(*v)) throw ConfigError(what + " = " + text + " is not a finite number");
  if (!range.contains(*v)) throw ConfigError(range_message(what, text, range));
  return *v;
}

// Integers: plain decimal, or a number in exponent notation that is exactly an integer ("3e6").
int64_t to_int_checked(const std::string& what, const std::string& text, const Range& range) {
  const std::string t = trim(text);
  int64_t v = 0;
  const char* first = t.data() + (t.size() > 1 && t[0] == '+' ? 1 : 0);
  const auto [ptr, ec] = std::from_chars(first, t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range)
    throw ConfigError(what + " = " + text + " is not an integer in the 64-bit range");
  if (ec != std::errc() || ptr != t.data() + t.size()) {
    const auto d = parse_double(t);
    if (!d || !std::isfinite(*d) || std::floor(*d) != *d)
      throw ConfigError(what + " = " + text + " is not an integer");
    if (std::fabs(*d) >= 9.2233720368547758e18)
      throw ConfigError(what + " = " + text + " is not an integer in the 64-bit range");
    v = static_cast<int64_t>(*d);
  }
  if (!range.contains(static_cast<double>(v))) throw ConfigError(range_message(what, text, range));
  return v;
}

bool to_bool_checked(const std::string& what, const std::string& text) {
  const std::string t = to_lower(trim(text));
  if (t == "true" || t == "yes" || t == "1") return true;
  if (t == "false" || t == "no" || t == "0") return false;
  throw ConfigError(what + " = " + text + " is not a boolean: must be one of true, false, yes, no, 1, 0");
}

std::string item_name(const std::string& key, size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

// ---- YAML -> flat values ----

std::string where(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

}  // namespace

// ---- Range ----

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string(lo_open ? "(" : "[") + format_double(lo) + ", " + format_double(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_double(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_double(hi);
  return "any number";
}

std::string format_double(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  // Both forms are the shortest that round-trip; plain decimals read better unless they get long (1e-07).
  char fixed[512], sci[64];
  const auto rf = std::to_chars(fixed, fixed + sizeof(fixed), v, std::chars_format::fixed);
  const auto rs = std::to_chars(sci, sci + sizeof(sci), v, std::chars_format::scientific);
  const auto nf = rf.ptr - fixed, ns = rs.ptr - sci;
  if (rf.ec == std::errc() && nf <= ns + 3) return std::string(fixed, rf.ptr);
  return std::string(sci, rs.ptr);
}

std::optional<std::string> did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string w = to_lower(word);
  std::optional<std::string> best;
  size_t best_d = std::numeric_limits<size_t>::max();
  for (const auto& c : candidates) {
    const size_t d = edit_distance(w, to_lower(c));
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // A typo changes a few characters; beyond a third of the word the "closest" name is just noise.
  if (!best || best_d > std::max<size_t>(2, word.size() / 3)) return std::nullopt;
  return best;
}

// ---- loading ----

namespace {
// A config has a few hundred settings. YAML aliases can make a short file stand for a tree of billions of nodes
// (`b: {x: *a, y: *a}`, repeated), so the walk stops, with an error, beyond this many map entries.
constexpr size_t kMaxEntries = 10'000;
constexpr int kMaxDepth = 32;

struct Flattener {
  const std::string& source;
  std::map<std::string, std::pair<std::vector<std::string>, bool>>& out;  // key -> (items, is_list)
  size_t entries = 0;

  static std::string scalar_text(const YAML::Node& n) { return n.IsNull() ? std::string() : n.Scalar(); }

  void add(const std::string& key, const YAML::Node& node, const YAML::Mark& mark) {
    try {
      check_key(key);
    } catch (const ConfigError& e) {
      throw ConfigError(where(source, mark) + ": " + e.what());
    }
    if (out.count(key)) throw ConfigError(where(source, mark) + ": duplicate key '" + key + "'");
    if (node.IsSequence()) {
      std::vector<std::string> items;
      for (const auto& el : node) {
        if (!(el.IsScalar() || el.IsNull()))
          throw ConfigError(where(source, el.Mark()) + ": '" + key +
                            "': list elements must be plain values (numbers, names), not lists or maps");
        items.push_back(scalar_text(el));
      }
      out[key] = {std::move(items), true};
    } else {
      out[key] = {{scalar_text(node)}, false};
    }
  }

  void walk(const std::string& prefix, const YAML::Node& node, int depth = 1) {
    // Config keys are a few levels deep (hac.level0.gamma); a deeper tree is an alias that contains itself
    // (`a: &a {b: *a}`), whose walk would never end (or end in a stack overflow).
    if (depth > kMaxDepth)
      throw ConfigError(where(source, node.Mark()) + ": '" + prefix.substr(0, 80) +
                        (prefix.size() > 80 ? "..." : "") + "' is nested more than " +
                        std::to_string(kMaxDepth) + " levels deep (a YAML alias that refers to itself?)");
    for (const auto& kv : node) {
      if (++entries > kMaxEntries)
        throw ConfigError(source + ": more than " + std::to_string(kMaxEntries) +
                          " settings (YAML aliases that expand into a huge tree?)");
      if (!kv.first.IsScalar())
        throw ConfigError(where(source, kv.first.Mark()) + ": map keys must be plain names");
      const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
      if (kv.second.IsMap())
        walk(key, kv.second, depth + 1);
      else
        add(key, kv.second, kv.first.Mark());
    }
  }
};
}  // namespace

Config Config::from_yaml_string(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(where(source, e.mark) + ": malformed YAML: " + e.msg);
  }
  Config c;
  if (root.IsNull()) return c;  // empty document
  if (!root.IsMap())
    throw ConfigError(source + ": the top level must be a map of sections (e.g. 'train: {steps: 1000}')");
  std::map<std::string, std::pair<std::vector<std::string>, bool>> flat;
  try {
    Flattener flattener{source, flat};
    flattener.walk("", root);
  } catch (const YAML::Exception& e) {
    throw ConfigError(where(source, e.mark) + ": malformed YAML: " + e.msg);
  }
  for (auto& [key, v] : flat) {
    if (v.second)
      c.set_list(key, v.first);
    else
      c.set(key, v.first.front());
  }
  return c;
}

// A config file is a regular, readable file holding a YAML map: a directory, a device (/dev/null) or an empty
// file would otherwise start a run with every default, which is never what the user meant.
Config Config::from_yaml_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto st = fs::status(path, ec);
  if (ec || !fs::exists(st))
    throw ConfigError("cannot read config file '" + path + "': No such file or directory");
  if (fs::is_directory(st)) throw ConfigError("config file '" + path + "' is a directory, not a YAML file");
  if (!fs::is_regular_file(st)) throw ConfigError("config file '" + path + "' is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot read config file '" + path + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError("cannot read config file '" + path + "': " + std::strerror(errno));
  Config c = from_yaml_string(ss.str(), path);
  if (c.values_.empty())
    throw ConfigError("config file '" + path + "' holds no settings (an empty YAML document)");
  return c;
}

// ---- overrides ----

void Config::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos)
    throw ConfigError("--set " + assignment + ": expected KEY=VALUE, e.g. --set acerac.alpha=0.5");
  const std::string key = trim(assignment.substr(0, eq));
  const std::string text = trim(assignment.substr(eq + 1));
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + assignment + ": malformed value: " + e.msg);
  }
  if (node.IsSequence()) {
    std::vector<std::string> items;
    for (const auto& el : node) {
      if (!(el.IsScalar() || el.IsNull()))
        throw ConfigError("--set " + assignment + ": list elements must be plain values, not lists or maps");
      items.push_back(el.IsNull() ? std::string() : el.Scalar());
    }
    set_list(key, items);
  } else if (node.IsMap()) {
    throw ConfigError(
        "--set " + assignment +
        ": the value must be a single value or a list like [256, 256], not a map (quote it if it "
        "contains ': ')");
  } else {
    set(key, node.IsNull() ? std::string() : node.Scalar());
  }
}

namespace {
// "a.b" may not coexist with "a" (a value) or "a.b.c" (a section): the nested YAML could not represent both.
template <class Map>
void check_no_section_clash(const Map& values, const std::string& key) {
  for (size_t p = key.find('.'); p != std::string::npos; p = key.find('.', p + 1))
    if (values.count(key.substr(0, p)))
      throw ConfigError("config key '" + key + "' clashes with the value '" + key.substr(0, p) +
                        "' (a key cannot be both a value and a section)");
  const std::string prefix = key + ".";
  const auto it = values.lower_bound(prefix);
  if (it != values.end() && it->first.compare(0, prefix.size(), prefix) == 0)
    throw ConfigError("config key '" + key + "' clashes with the section key '" + it->first +
                      "' (a key cannot be both a value and a section)");
}
}  // namespace

void Config::set(const std::string& key, const std::string& value) {
  check_key(key);
  check_text(key, value);
  if (!values_.count(key)) check_no_section_clash(values_, key);
  values_[key] = Value{{value}, false};
}

void Config::set_list(const std::string& key, const std::vector<std::string>& values) {
  check_key(key);
  for (const auto& v : values) check_text(key, v);
  if (!values_.count(key)) check_no_section_clash(values_, key);
  values_[key] = Value{values, true};
}

void Config::merge_defaults(const Config& other) {
  for (const auto& [key, v] : other.values_) {
    if (values_.count(key)) continue;
    check_no_section_clash(values_, key);
    values_[key] = v;
  }
}

bool Config::has(const std::string& key) const {
  return values_.count(key) != 0;
}

void Config::erase(const std::string& key) {
  values_.erase(key);
  used_.erase(key);
}

const Config::Value* Config::find(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

void Config::record(const std::string& key, const Value& v) const {
  check_key(key);
  if (!values_.count(key)) {
    check_no_section_clash(values_, key);
    values_[key] = v;
  }
  used_.insert(key);
}

// ---- typed getters ----

double Config::get_double(const std::string& key, double def, Range range) const {
  const Value* v = find(key);
  if (!v) {
    record(key, Value{{format_double(def)}, false});
    return def;
  }
  used_.insert(key);
  if (v->is_list) throw ConfigError(key + " = " + raw(key) + " is not a number (got a list)");
  return to_double_checked(key, v->items.front(), range);
}

int64_t Config::get_int(const std::string& key, int64_t def, Range range) const {
  const Value* v = find(key);
  if (!v) {
    record(key, Value{{std::to_string(def)}, false});
    return def;
  }
  used_.insert(key);
  if (v->is_list) throw ConfigError(key + " = " + raw(key) + " is not an integer (got a list)");
  return to_int_checked(key, v->items.front(), range);
}

bool Config::get_bool(const std::string& key, bool def) const {
  const Value* v = find(key);
  if (!v) {
    record(key, Value{{def ? "true" : "false"}, false});
    return def;
  }
  used_.insert(key);
  if (v->is_list) throw ConfigError(key + " = " + raw(key) + " is not a boolean (got a list)");
  return to_bool_checked(key, v->items.front());
}

std::string Config::get_string(const std::string& key, const std::string& def,
                               const std::vector<std::string>& allowed) const {
  const Value* v = find(key);
  if (!v) {
    record(key, Value{{def}, false});
    return def;
  }
  used_.insert(key);
  if (v->is_list) throw ConfigError(key + " = " + raw(key) + " must be a single value, not a list");
  const std::string& s = v->items.front();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
    std::string msg = key + " = " + s + " is not allowed: must be one of " + join(allowed, ", ");
    if (auto hint = did_you_mean(s, allowed)) msg += " (did you mean '" + *hint + "'?)";
    throw ConfigError(msg);
  }
  return s;
}

std::vector<int64_t> Config::get_int_list(const std::string& key, const std::vector<int64_t>& def,
                                          Range element_range) const {
  const Value* v = find(key);
  if (!v) {
    Value rec{{}, true};
    for (int64_t x : def) rec.items.push_back(std::to_string(x));
    record(key, rec);
    return def;
  }
  used_.insert(key);
  std::vector<int64_t> out;
  out.reserve(v->items.size());
  for (size_t i = 0; i < v->items.size(); ++i)
    out.push_back(to_int_checked(v->is_list ? item_name(key, i) : key, v->items[i], element_range));
  return out;  // a single value reads as a one-element list ("--set nn.hidden=64")
}

std::vector<double> Config::get_double_list(const std::string& key, const std::vector<double>& def,
                                            Range element_range) const {
  const Value* v = find(key);
  if (!v) {
    Value rec{{}, true};
    for (double x : def) rec.items.push_back(format_double(x));
    record(key, rec);
    return def;
  }
  used_.insert(key);
  std::vector<double> out;
  out.reserve(v->items.size());
  for (size_t i = 0; i < v->items.size(); ++i)
    out.push_back(to_double_checked(v->is_list ? item_name(key, i) : key, v->items[i], element_range));
  return out;
}

std::vector<std::string> Config::get_string_list(const std::string& key,
                                                 const std::vector<std::string>& def) const {
  const Value* v = find(key);
  if (!v) {
    record(key, Value{def, true});
    return def;
  }
  used_.insert(key);
  return v->items;
}

// ---- introspection ----

std::vector<std::string> Config::unused_keys() const {
  std::vector<std::string> out;
  for (const auto& [key, _] : values_)
    if (!used_.count(key)) out.push_back(key);
  return out;
}

void Config::check_all_used() const {
  const auto unused = unused_keys();
  if (unused.empty()) return;
  const std::vector<std::string> known(used_.begin(), used_.end());
  std::vector<std::string> parts;
  for (const auto& key : unused) {
    std::string p = "'" + key + "' = " + raw(key);
    if (auto hint = did_you_mean(key, known)) p += " (did you mean '" + *hint + "'?)";
    parts.push_back(p);
  }
  throw ConfigError(std::string(unused.size() == 1 ? "unknown config key " : "unknown config keys: ") +
                    join(parts, "; "));
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  out.reserve(values_.size());
  for (const auto& [key, _] : values_) out.push_back(key);
  return out;
}

std::string Config::raw(const std::string& key) const {
  const Value* v = find(key);
  if (!v) throw ConfigError("config key '" + key + "' is not set");
  if (!v->is_list) return v->items.front();
  std::string out(1, '[');  // (not "[" + s: GCC 12 emits a false -Wrestrict for that)
  out += join(v->items, ", ");
  out += ']';
  return out;
}

// ---- output ----

namespace {
struct Tree {
  std::map<std::string, Tree> children;
  const std::vector<std::string>* items = nullptr;
  bool is_list = false;
};

void emit(YAML::Emitter& out, const Tree& t) {
  out << YAML::BeginMap;
  for (const auto& [name, child] : t.children) {
    out << YAML::Key << name << YAML::Value;
    if (!child.items) {
      emit(out, child);
    } else if (child.is_list) {
      out << YAML::Flow << YAML::BeginSeq;
      for (const auto& s : *child.items) out << s;
      out << YAML::EndSeq;
    } else {
      out << child.items->front();
    }
  }
  out << YAML::EndMap;
}
}  // namespace

std::string Config::to_yaml() const {
  if (values_.empty()) return "{}\n";
  Tree root;
  for (const auto& [key, v] : values_) {
    Tree* node = &root;
    size_t start = 0;
    for (size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
      node = &node->children[key.substr(start, dot - start)];
      start = dot + 1;
    }
    Tree& leaf = node->children[key.substr(start)];
    leaf.items = &v.items;
    leaf.is_list = v.is_list;
  }
  YAML::Emitter out;
  emit(out, root);
  return std::string(out.c_str()) + "\n";
}

}  // namespace finerl
