#pragma once
// Presets: named, versioned hyperparameter sets for the configurations of the papers' tables. Each preset is
// a YAML file presets/<algo>/<name>.yaml embedded into the library at build time (no file needed at run
// time):
//
//   name: tnnls                       # preset name is "<algo>/<name>", e.g. "acerac/tnnls"
//   algo: acerac
//   description: ACERAC as run in the TNNLS paper (Table I / parameters.json)
//   set:                              # config keys with their BASE (d = 1) values
//     acerac.alpha: 0.5
//     acerac.n: 2
//   by_env:                           # optional per-env overrides; "all" applies for every d, "d3" only at d
//   = 3
//     Hopper: { all: { acerac.std: 0.3 }, d3: { acerac.b: 3 } }
//
// Values are base values: agents scale them with the time divisor themselves (docs/presets.md, "Time divisor
// d: which rule comes from where"; core/time_scaling.hpp), so presets are typed per d only where the papers'
// tables genuinely differ per d (ACER step sizes).
#include <string>
#include <vector>

#include "finerl/core/config.hpp"

namespace finerl {

struct PresetInfo {
  std::string name;         // "<algo>/<name>"
  std::string algo;         // registry name of the agent it configures
  std::string description;  // one line
  std::string env;          // the task it is for ("env: Drawbridge"), empty if any; another task is refused
};

std::vector<PresetInfo> list_presets();  // sorted by name

// The config of preset `name` for `env` (canonical name or "-v4" alias) at time divisor `time_divisor`:
// `set`, then by_env[env].all, then by_env[env].d<time_divisor> (later entries win). UsageError for an
// unknown preset (listing the known ones); ConfigError for time_divisor < 1.
Config preset_config(const std::string& name, const std::string& env, int time_divisor);

// The raw YAML text of a preset (for `finerl list presets --verbose` and docs); UsageError if unknown.
std::string preset_yaml(const std::string& name);

}  // namespace finerl
