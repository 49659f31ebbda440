#pragma once
// What makes a checkpoint belong to a run: the algorithm, the task, the env's time divisor, control period and
// observation / action spaces, and every key of the resolved config except the few that may change when a run
// is continued (train.steps, run.threads, run.out). Checkpoints and policy files record it; loading compares
// field by field and names the first difference, so a checkpoint copied from another run (another time
// divisor, another network size ...) is refused instead of resumed into mixed rows.
#include <string>
#include <utility>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/env/env.hpp"

namespace finerl {

struct RunIdentity {
  std::vector<std::pair<std::string, std::string>> fields;  // name -> value as text, in a fixed order
};

// `config_yaml` is the run's resolved config (may be empty for library use without a Config).
RunIdentity run_identity(const std::string& algo, const std::string& env, const EnvSpec& spec,
                         const std::string& config_yaml);
// Config keys left out of the identity (they may differ between the sessions of one run).
const std::vector<std::string>& identity_free_keys();

void put_identity(Archive& ar, const RunIdentity& id);
// The identity an archive records. Archives written before identities were recorded yield what their
// meta/ keys still tell (algorithm, env, sizes, config).
RunIdentity read_identity(const Archive& ar);
// Throws CheckpointError naming `path`, the first field that differs and both values. A field only one side
// records (a config key added in a later finerl version) is not compared.
void check_identity(const Archive& ar, const RunIdentity& want, const std::string& path);

}  // namespace finerl
