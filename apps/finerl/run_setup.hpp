#pragma once
// Building a run from a resolved Config: names, env instances, agent, trainer options. Shared by `train`,
// `eval` and `render`. Everything is validated before anything is written to disk.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "finerl/algo/agent.hpp"
#include "finerl/core/config.hpp"
#include "finerl/env/env.hpp"
#include "finerl/train/trainer.hpp"

namespace finerl::cli {

struct RunParts {
  std::string algo, env_name, preset;
  int time_divisor = 1;
  uint64_t seed = 0;
  int threads = 0;
  std::unique_ptr<Env> env, eval_env;
  std::unique_ptr<Agent> agent;
};

// Makes the training and the evaluation env of a run (called twice). The default is the registry's
// make_env; the Python bindings pass one that wraps Python env objects.
using EnvMaker = std::function<std::unique_ptr<Env>(const std::string& name, const EnvOptions& options)>;

// Reads run.* / env.* keys, applies the preset (under the user's keys), configures threads, builds envs +
// agent.
RunParts build_run(Config& cfg, const EnvMaker& make = {});

// The flags of a new `finerl train` run (not --resume), as given on the command line.
struct NewRunFlags {
  std::string algo, env, steps, config, preset, time_divisor, seed, threads;
  std::vector<std::string> sets;  // --set key=value, in order
};
// The run's config from its flags, lowest priority first: --config FILE, the flag shorthands, --set.
Config new_run_config(const NewRunFlags& f);

struct CheckedRun {
  RunParts parts;
  TrainerOptions opts;  // seed, out_dir, algo, env, config_yaml and machine still to be filled in
  std::string out;      // the run folder (default runs/<algo>-<env>-d<d>-s<seed>)
};
// Everything `finerl train` checks before it writes anything: build_run (run.*, env.*, the preset, the env
// and the agent with every key and range it reads), TrainerOptions::from (train.*), run.out, then
// cfg.check_all_used() (unknown keys). `out` "" = the default folder name. Throws on the first problem.
// `finerl grid` calls this for every cell before it runs any, so a plan is checked by train's own rules.
CheckedRun check_run(Config& cfg, const std::string& out, const EnvMaker& make = {});

// Creates the run folder `dir` (with checkpoints/) for a new run and checks that it is writable; fails clearly,
// before anything else is written, if it cannot. A folder that holds a run needs `force` (which clears it); a
// non-empty folder that holds none needs `force` too.
void prepare_out_dir(const std::filesystem::path& dir, bool force);

struct LoadedRun {
  Config config;
  std::string algo, env_name;
  std::unique_ptr<Env> env;
  std::unique_ptr<Agent> agent;
};
// Loads a run folder's config and the policy of checkpoints/<which>.ckpt ("best" | "latest").
LoadedRun load_run(const std::string& run_dir, const std::string& which);

}  // namespace finerl::cli
