// Presets: YAML files presets/<algo>/<name>.yaml, embedded at build time (presets/embed.cmake), parsed with
// the config layer's YAML reader (nested maps flatten to dotted keys: "set.acerac.alpha",
// "by_env.Hopper.d3.acer.b").
#include "finerl/algo/presets.hpp"

#include <algorithm>
#include <cstddef>
#include <map>
#include <string_view>

#include "finerl/core/error.hpp"
#include "finerl/env/registry.hpp"

namespace finerl {
namespace detail {
struct EmbeddedPreset {
  const char* path;
  const char* text;
};
extern const EmbeddedPreset kEmbeddedPresets[];
extern const size_t kNumEmbeddedPresets;
}  // namespace detail

namespace {

struct Preset {
  PresetInfo info;
  std::string text;
  Config tree;  // the whole file, flattened
};

bool starts_with(const std::string& s, std::string_view p) {
  return s.compare(0, p.size(), p) == 0;
}

const std::map<std::string, Preset>& presets() {
  static const std::map<std::string, Preset> all = [] {
    std::map<std::string, Preset> m;
    for (size_t i = 0; i < detail::kNumEmbeddedPresets; ++i) {
      const auto& e = detail::kEmbeddedPresets[i];
      std::string path = e.path;  // "<algo>/<name>.yaml"
      const std::string id = path.substr(0, path.size() - 5);
      Preset p;
      p.text = e.text;
      p.tree = Config::from_yaml_string(p.text, "presets/" + path);
      p.info.name = id;
      p.info.algo = p.tree.get_string("algo", "");
      p.info.description = p.tree.get_string("description", "");
      p.info.env = p.tree.get_string("env", "");
      const std::string name = p.tree.get_string("name", "");
      const std::string folder = id.substr(0, id.find('/'));
      if (p.info.algo != folder || id != folder + "/" + name)
        throw ConfigError("presets/" + path + ": 'algo: " + p.info.algo + "' and 'name: " + name +
                          "' must match the file's path " + folder + "/<name>.yaml");
      m.emplace(id, std::move(p));
    }
    return m;
  }();
  return all;
}

const Preset& find_preset(const std::string& name) {
  const auto& all = presets();
  auto it = all.find(name);
  if (it != all.end()) return it->second;
  std::string known;
  for (const auto& [id, _] : all) known += (known.empty() ? "" : ", ") + id;
  throw UsageError("unknown preset '" + name + "'; known presets: " + known);
}

// Copies every key under `prefix` (e.g. "set.") into `out` without the prefix; later calls override.
void apply_section(const Config& tree, const std::string& prefix, Config& out) {
  for (const auto& key : tree.keys()) {
    if (!starts_with(key, prefix)) continue;
    const std::string raw = tree.raw(key);
    const std::string k = key.substr(prefix.size());
    if (!raw.empty() && raw.front() == '[')
      out.set_assignment(k + "=" + raw);
    else
      out.set(k, raw);
  }
}

// The registry's canonical name of `env` ("Hopper-v4", "hopper" -> "Hopper"), so presets know every alias the
// env registry knows. An unknown name is kept: it matches no by_env section, and make_env reports it.
std::string canonical_env(const std::string& env) {
  try {
    return find_env(env).name;
  } catch (const UsageError&) {
    return env;
  }
}

}  // namespace

std::vector<PresetInfo> list_presets() {
  std::vector<PresetInfo> out;
  for (const auto& [_, p] : presets()) out.push_back(p.info);
  return out;
}

std::string preset_yaml(const std::string& name) {
  return find_preset(name).text;
}

Config preset_config(const std::string& name, const std::string& env, int time_divisor) {
  const Preset& p = find_preset(name);
  if (time_divisor < 1)
    throw ConfigError("time divisor = " + std::to_string(time_divisor) + " is out of range: must be >= 1");
  Config out;
  apply_section(p.tree, "set.", out);
  const std::string e = canonical_env(env);
  if (!p.info.env.empty() && canonical_env(p.info.env) != e)
    throw UsageError("preset '" + name + "' is for the task " + p.info.env + ", not " + env +
                     " (finerl list presets shows each preset's task)");
  apply_section(p.tree, "by_env." + e + ".all.", out);
  apply_section(p.tree, "by_env." + e + ".d" + std::to_string(time_divisor) + ".", out);
  return out;
}

}  // namespace finerl
