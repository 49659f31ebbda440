#pragma once
// Building a run from a resolved Config: names, env instances, agent, trainer options. Shared by `train`,
// `eval` and `render`. Everything is validated before anything is written to disk.
#include <memory>
#include <string>

#include "finerl/algo/agent.hpp"
#include "finerl/core/config.hpp"
#include "finerl/env/env.hpp"

namespace finerl::cli {

struct RunParts {
  std::string algo, env_name, preset;
  int time_divisor = 1;
  uint64_t seed = 0;
  int threads = 0;
  std::unique_ptr<Env> env, eval_env;
  std::unique_ptr<Agent> agent;
};

// Reads run.* / env.* keys, applies the preset (under the user's keys), configures threads, builds envs +
// agent.
RunParts build_run(Config& cfg);

struct LoadedRun {
  Config config;
  std::string algo, env_name;
  std::unique_ptr<Env> env;
  std::unique_ptr<Agent> agent;
};
// Loads a run folder's config and the policy of checkpoints/<which>.ckpt ("best" | "latest").
LoadedRun load_run(const std::string& run_dir, const std::string& which);

}  // namespace finerl::cli
