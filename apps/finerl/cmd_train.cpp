// finerl train: builds a run from flags / --config / --set / --preset, validates everything, then trains.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "finerl/core/error.hpp"
#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/threads.hpp"
#include "finerl/train/trainer.hpp"
#include "run_setup.hpp"

namespace finerl::cli {
namespace {
namespace fs = std::filesystem;

struct TrainArgs {
  std::string algo, env, steps, config, out, resume, preset, time_divisor, seed, threads;
  std::vector<std::string> sets;
  bool force = false;
};

bool dir_has_run(const fs::path& dir) {
  return fs::exists(dir / "config.yaml") || fs::exists(dir / "metrics.csv") ||
         fs::exists(dir / "checkpoints");
}

// Creates the run folder; fails clearly (and before anything else is written) if it cannot.
void prepare_out_dir(const fs::path& dir, bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir))
      throw UsageError("--out '" + dir.string() + "' exists and is not a directory");
    if (dir_has_run(dir)) {
      if (!force)
        throw UsageError("output directory '" + dir.string() + "' already holds a run; use --resume " +
                         dir.string() +
                         " to continue it or --force to "
                         "replace it");
      for (const char* f :
           {"config.yaml", "metrics.csv", "metrics.jsonl", "log.txt", "status.json", "policy.pt"})
        fs::remove(dir / f, ec);
      fs::remove_all(dir / "checkpoints", ec);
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

int run_train(const TrainArgs& a) {
  install_signal_handlers();  // first: a Ctrl-C during setup stops the run at its first step, with a
                              // checkpoint
  Config cfg;
  fs::path out;
  const bool resume = !a.resume.empty();
  if (resume) {
    out = a.resume;
    if (!fs::exists(out / "config.yaml"))
      throw UsageError("--resume '" + a.resume + "' is not a finerl run folder (no config.yaml)");
    for (const auto* flag : {&a.algo, &a.env, &a.config, &a.preset, &a.time_divisor, &a.seed, &a.out})
      if (!flag->empty())
        throw UsageError(
            "--resume continues a run with its own config.yaml; only --steps and --threads may be given");
    if (!a.sets.empty())
      throw UsageError("--resume does not take --set (the run's config.yaml is authoritative)");
    cfg = Config::from_yaml_file((out / "config.yaml").string());
  } else {
    if (!a.config.empty()) cfg = Config::from_yaml_file(a.config);
    if (!a.algo.empty()) cfg.set("run.algo", a.algo);
    if (!a.env.empty()) cfg.set("run.env", a.env);
    if (!a.preset.empty()) cfg.set("run.preset", a.preset);
    if (!a.time_divisor.empty()) cfg.set("env.time_divisor", a.time_divisor);
    if (!a.seed.empty()) cfg.set("run.seed", a.seed);
    for (const auto& s : a.sets) cfg.set_assignment(s);
  }
  if (!a.steps.empty()) cfg.set("train.steps", a.steps);
  if (!a.threads.empty()) cfg.set("run.threads", a.threads);

  RunParts parts = build_run(cfg);
  TrainerOptions opts = TrainerOptions::from(cfg, parts.env->spec(), parts.agent->schedule());
  if (!resume) {
    const std::string default_out = "runs/" + parts.algo + "-" + parts.env_name + "-d" +
                                    std::to_string(parts.time_divisor) + "-s" + std::to_string(parts.seed);
    out = a.out.empty() ? fs::path(default_out) : fs::path(a.out);
    cfg.get_string("run.out", out.string());  // recorded for the resolved config
  } else {
    cfg.get_string("run.out", out.string());
  }
  cfg.check_all_used();  // unknown keys: one clear error, before anything is written

  if (!resume) prepare_out_dir(out, a.force);
  fs::create_directories(out / "checkpoints");
  opts.seed = parts.seed;
  opts.out_dir = out.string();
  opts.algo = parts.algo;
  opts.env = parts.env_name;
  opts.config_yaml = cfg.to_yaml();
  opts.machine = nn::current_cpu_kernels().describe() + "; " + nn::current_threads().describe();
  if (!resume) write_file_atomic((out / "config.yaml").string(), opts.config_yaml + "\n");

  Trainer trainer(*parts.env, *parts.eval_env, *parts.agent, opts);
  const fs::path latest = out / "checkpoints" / "latest.ckpt";
  if (resume && fs::exists(latest)) {
    trainer.load_checkpoint(latest.string());
    std::fprintf(stderr, "[finerl] resumed %s at env step %lld\n", out.c_str(),
                 static_cast<long long>(trainer.state().env_step));
    if (trainer.state().env_step >= opts.total_steps) {
      std::fprintf(stderr, "[finerl] run already finished (%lld steps); pass a larger --steps to extend it\n",
                   static_cast<long long>(trainer.state().env_step));
      return 0;
    }
  } else if (resume) {
    std::fprintf(stderr, "[finerl] %s has no checkpoint yet; starting it from the beginning\n", out.c_str());
  }
  const auto outcome = trainer.run();
  if (outcome == TrainOutcome::Interrupted) return 130;
  std::fprintf(stderr, "[finerl] finished: %s\n", out.c_str());
  return 0;
}

const CommandRegistrar reg{
    {"train", "Train an agent (new run, or --resume RUN_DIR)", 10, [](CLI::App& sub) {
       auto a = std::make_shared<TrainArgs>();
       sub.add_option("--algo", a->algo, "Algorithm (finerl list algos)");
       sub.add_option("--env", a->env, "Task (finerl list envs)");
       sub.add_option("--steps", a->steps, "Env-step budget, e.g. 3e6 (train.steps)");
       sub.add_option("--seed", a->seed, "Run seed (run.seed)");
       sub.add_option("--out", a->out, "Run folder (default runs/<algo>-<env>-d<d>-s<seed>)");
       sub.add_option("--config", a->config, "YAML config file");
       sub.add_option("--set", a->sets, "Override a config key: --set acerac.alpha=0.8 (repeatable)");
       sub.add_option("--preset", a->preset, "Named preset (finerl list presets)");
       sub.add_option("--time-divisor,-d", a->time_divisor,
                      "Fine time discretization factor d (env.time_divisor)");
       sub.add_option("--threads", a->threads, "BLAS threads; torch intra-op threads stay 1 (0 = all cores)");
       sub.add_option("--resume", a->resume, "Continue the run in this folder from its latest checkpoint");
       sub.add_flag("--force", a->force, "Replace an existing run in --out");
       return std::function<int()>([a] { return run_train(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
