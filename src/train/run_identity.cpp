#include "finerl/train/run_identity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "finerl/core/config.hpp"

namespace finerl {
namespace {
std::string floats(const std::vector<float>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_double(v[i]);
  return s + "]";
}

void add_config(RunIdentity& id, const std::string& config_yaml, const std::string& what) {
  if (config_yaml.empty()) return;
  Config c;
  try {
    c = Config::from_yaml_string(config_yaml, what);
  } catch (const ConfigError& e) {
    throw CheckpointError(std::string("the config recorded in ") + what + " is unreadable: " + e.what());
  }
  const auto& free = identity_free_keys();
  for (const auto& k : c.keys())
    if (std::find(free.begin(), free.end(), k) == free.end()) id.fields.emplace_back("config " + k, c.raw(k));
}

const std::string* find(const RunIdentity& id, const std::string& name) {
  for (const auto& [n, v] : id.fields)
    if (n == name) return &v;
  return nullptr;
}
}  // namespace

const std::vector<std::string>& identity_free_keys() {
  static const std::vector<std::string> k = {"run.out", "run.threads", "train.steps"};
  return k;
}

RunIdentity run_identity(const std::string& algo, const std::string& env, const EnvSpec& spec,
                         const std::string& config_yaml) {
  RunIdentity id;
  id.fields = {{"algorithm", algo},
               {"env", env},
               {"time divisor", std::to_string(spec.time_divisor)},
               {"control period (s)", format_double(spec.dt)},
               {"observation size", std::to_string(spec.observation.dim())},
               {"action size", std::to_string(spec.action.dim())},
               {"action low", floats(spec.action.low)},
               {"action high", floats(spec.action.high)}};
  add_config(id, config_yaml, "this run");
  return id;
}

void put_identity(Archive& ar, const RunIdentity& id) {
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (const auto& [n, v] : id.fields) j.push_back({n, v});
  ar.put_string("meta/identity", j.dump());
}

RunIdentity read_identity(const Archive& ar) {
  RunIdentity id;
  if (ar.has("meta/identity")) {
    try {
      for (const auto& p : nlohmann::json::parse(ar.get_string("meta/identity")))
        id.fields.emplace_back(p.at(0).get<std::string>(), p.at(1).get<std::string>());
    } catch (const nlohmann::json::exception& e) {
      throw CheckpointError(std::string("the run identity recorded in the checkpoint is malformed: ") +
                            e.what());
    }
    return id;
  }
  // Written before identities existed: what the old meta/ keys say.
  if (ar.has("meta/algo")) id.fields.emplace_back("algorithm", ar.get_string("meta/algo"));
  if (ar.has("meta/env")) id.fields.emplace_back("env", ar.get_string("meta/env"));
  if (ar.has("meta/obs_dim"))
    id.fields.emplace_back("observation size", std::to_string(ar.get<uint64_t>("meta/obs_dim")));
  if (ar.has("meta/act_dim"))
    id.fields.emplace_back("action size", std::to_string(ar.get<uint64_t>("meta/act_dim")));
  if (ar.has("meta/config")) add_config(id, ar.get_string("meta/config"), "the checkpoint");
  return id;
}

// Fields only one side records are not compared: they come from a different finerl version (a config key
// added since, the spec fields old checkpoints lack), not from a different run.
void check_identity(const Archive& ar, const RunIdentity& want, const std::string& path) {
  const RunIdentity have = read_identity(ar);
  for (const auto& [name, value] : want.fields) {
    const std::string* v = find(have, name);
    if (v && *v != value)
      throw CheckpointError(fmt::format(
          "checkpoint '{}' does not belong to this run: {} is '{}' in the checkpoint, '{}' in this run", path,
          name, *v, value));
  }
}

}  // namespace finerl
