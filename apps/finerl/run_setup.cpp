#include "run_setup.hpp"

#include <filesystem>
#include <fstream>

#include "finerl/algo/presets.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/core/error.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/nn/threads.hpp"
#include "finerl/train/run_folder.hpp"
#include "finerl/train/run_identity.hpp"

namespace finerl::cli {

RunParts build_run(Config& cfg, const EnvMaker& make) {
  RunParts p;
  p.preset = cfg.get_string("run.preset", "");
  p.env_name = cfg.get_string("run.env", "Pendulum");
  // Config values the algorithm needs from other sections (the hierarchies: env.goal_view = hierarchy), unless
  // set; before any env.* key is read (a getter records its default, and has() would then be true).
  if (cfg.has("run.algo"))
    for (const auto& [key, value] : find_agent(cfg.get_string("run.algo", "")).config_defaults)
      if (!cfg.has(key)) cfg.set(key, value);
  // The preset depends on d, and may set env.* keys itself (the <algo>/mujoco presets set env.velocity_scale):
  // read d alone first (a getter records its default, which a preset could then not override), merge the
  // preset, then read every env.* key.
  p.time_divisor = cfg.has("env.time_divisor") ? env_options_from_config(Config(cfg)).time_divisor : 1;
  if (!p.preset.empty()) {
    const Config preset = preset_config(p.preset, p.env_name, p.time_divisor);  // UsageError if unknown
    if (preset.has("env.time_divisor"))
      throw UsageError("preset '" + p.preset +
                       "' sets env.time_divisor, which selects the preset's values: " +
                       "presets give base values for every d");
    cfg.merge_defaults(preset);
  }
  const EnvOptions eo = env_options_from_config(cfg);  // the library's reader: every env.* key, one range
  if (!cfg.has("run.algo"))
    throw UsageError("no algorithm: pass --algo (finerl list algos) or set run.algo in the --config file");
  p.algo = cfg.get_string("run.algo", "");
  find_agent(p.algo);  // UsageError naming the known algorithms, before any env is built
  if (!p.preset.empty()) {
    for (const auto& info : list_presets())
      if (info.name == p.preset && info.algo != p.algo)
        throw UsageError("preset '" + p.preset + "' configures algorithm '" + info.algo + "', not '" +
                         p.algo + "'");
  }
  p.seed = static_cast<uint64_t>(cfg.get_int("run.seed", 0, Range::closed(0, 9.0e15)));
  p.threads = static_cast<int>(cfg.get_int("run.threads", 0, Range::closed(0, 1024)));
  nn::configure_threads(p.threads);
  p.env = make ? make(p.env_name, eo) : make_env(p.env_name, eo);
  p.eval_env = make ? make(p.env_name, eo) : make_env(p.env_name, eo);
  p.agent = make_agent(p.algo, AgentContext{p.env->spec(), cfg, p.seed});
  return p;
}

Config new_run_config(const NewRunFlags& f) {
  Config cfg;
  if (!f.config.empty()) cfg = Config::from_yaml_file(f.config);
  if (!f.algo.empty()) cfg.set("run.algo", f.algo);
  if (!f.env.empty()) cfg.set("run.env", f.env);
  if (!f.preset.empty()) cfg.set("run.preset", f.preset);
  if (!f.time_divisor.empty()) cfg.set("env.time_divisor", f.time_divisor);
  if (!f.seed.empty()) cfg.set("run.seed", f.seed);
  for (const auto& s : f.sets) cfg.set_assignment(s);
  if (!f.steps.empty()) cfg.set("train.steps", f.steps);
  if (!f.threads.empty()) cfg.set("run.threads", f.threads);
  return cfg;
}

CheckedRun check_run(Config& cfg, const std::string& out, const EnvMaker& make) {
  CheckedRun r;
  r.parts = build_run(cfg, make);
  r.opts = TrainerOptions::from(cfg, r.parts.env->spec(), r.parts.agent->schedule());
  r.out = !out.empty() ? out
                       : "runs/" + r.parts.algo + "-" + r.parts.env_name + "-d" +
                             std::to_string(r.parts.time_divisor) + "-s" + std::to_string(r.parts.seed);
  cfg.get_string("run.out", r.out);  // recorded for the resolved config
  cfg.check_all_used();              // unknown keys: one clear error, before anything is written
  return r;
}

void prepare_out_dir(const std::filesystem::path& dir, bool force) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir))
      throw UsageError("--out '" + dir.string() + "' exists and is not a directory");
    if (holds_run(dir.string())) {
      if (!force)
        throw UsageError("output directory '" + dir.string() + "' already holds a run; use --resume " +
                         dir.string() + " to continue it or --force to replace it");
      clear_run(dir.string());
    } else if (!fs::is_empty(dir) && !force) {
      throw UsageError("output directory '" + dir.string() + "' is not empty; use --force to write into it");
    }
  }
  fs::create_directories(dir / "checkpoints", ec);
  if (ec) throw IoError("cannot create output directory '" + dir.string() + "': " + ec.message());
  const fs::path probe = dir / ".write_test";
  {
    std::ofstream f(probe);
    if (!f || !(f << "x")) throw IoError("output directory '" + dir.string() + "' is not writable");
  }
  fs::remove(probe, ec);
}

LoadedRun load_run(const std::string& run_dir, const std::string& which) {
  namespace fs = std::filesystem;
  const std::string cfg_path = run_dir + "/config.yaml";
  if (!fs::exists(cfg_path))
    throw UsageError("'" + run_dir + "' is not a finerl run folder (no config.yaml)");
  if (which != "best" && which != "latest")
    throw UsageError("--checkpoint must be best or latest, got '" + which + "'");
  LoadedRun r;
  r.config = Config::from_yaml_file(cfg_path);
  RunParts parts = build_run(r.config);
  std::string ck = run_dir + "/checkpoints/" + which + ".ckpt";
  if (!fs::exists(ck) && which == "best") ck = run_dir + "/checkpoints/latest.ckpt";
  if (!fs::exists(ck)) throw CheckpointError("run '" + run_dir + "' has no checkpoint (" + ck + ")");
  const Archive ar = Archive::read_file(ck);
  // The identity the trainer recorded: this run folder's algorithm, env, spec and config (a checkpoint copied
  // from another run is refused, naming the first difference).
  check_identity(ar, run_identity(parts.algo, parts.env_name, parts.env->spec(), r.config.to_yaml()), ck);
  parts.agent->load_policy(ar);
  r.algo = parts.algo;
  r.env_name = parts.env_name;
  r.env = std::move(parts.env);
  r.agent = std::move(parts.agent);
  return r;
}

}  // namespace finerl::cli
