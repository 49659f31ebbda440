// finerl train: builds a run from flags / --config / --set / --preset, validates everything, then trains.
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "finerl/core/error.hpp"
#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/threads.hpp"
#include "finerl/train/run_folder.hpp"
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

int run_train(const TrainArgs& a) {
  install_signal_handlers();  // first: a Ctrl-C during setup stops the run at its first step, with a
                              // checkpoint
  Config cfg;
  fs::path out;
  const bool resume = !a.resume.empty();
  if (resume) {
    out = a.resume;
    if (!fs::exists(out)) throw UsageError("--resume '" + a.resume + "': no such folder");
    if (!fs::exists(out / "config.yaml"))
      throw UsageError("--resume '" + a.resume + "' is not a finerl run folder (no config.yaml)");
    for (const auto* flag : {&a.algo, &a.env, &a.config, &a.preset, &a.time_divisor, &a.seed, &a.out})
      if (!flag->empty())
        throw UsageError(
            "--resume continues a run with its own config.yaml; only --steps and --threads may be given");
    if (!a.sets.empty())
      throw UsageError("--resume does not take --set (the run's config.yaml is authoritative)");
    cfg = Config::from_yaml_file((out / "config.yaml").string());
    if (!a.steps.empty()) cfg.set("train.steps", a.steps);
    if (!a.threads.empty()) cfg.set("run.threads", a.threads);
  } else {
    cfg = new_run_config(
        {a.algo, a.env, a.steps, a.config, a.preset, a.time_divisor, a.seed, a.threads, a.sets});
  }
  // The same checks `finerl grid` runs on every cell of a plan before it starts any.
  CheckedRun checked = check_run(cfg, resume ? a.resume : a.out);
  RunParts& parts = checked.parts;
  TrainerOptions& opts = checked.opts;
  out = checked.out;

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
  if (outcome == TrainOutcome::Interrupted) return kStopExitCode;
  std::fprintf(stderr, "[finerl] finished: %s\n", out.c_str());
  return 0;
}

const CommandRegistrar reg{
    {"train", "Train an agent (new run, or --resume RUN_DIR)", 10, [](CLI::App& sub) {
       auto a = std::make_shared<TrainArgs>();
       // The values behind these flags are config keys whose defaults the components know; the help says them.
       sub.add_option("--algo", a->algo,
                      "Algorithm (finerl list algos); required unless --config sets run.algo");
       sub.add_option("--env", a->env, "Task (finerl list envs) [default: Pendulum]");
       sub.add_option("--steps", a->steps, "Env-step budget, e.g. 3e6 (train.steps) [default: 100000]");
       sub.add_option("--seed", a->seed, "Run seed (run.seed) [default: 0]");
       sub.add_option("--out", a->out, "Run folder [default: runs/<algo>-<env>-d<d>-s<seed>]");
       sub.add_option("--config", a->config,
                      "YAML config file (a map of sections, e.g. train: {steps: 1e5})");
       sub.add_option("--set", a->sets, "Override a config key: --set acerac.alpha=0.8 (repeatable)");
       sub.add_option("--preset", a->preset, "Named preset (finerl list presets) [default: none]");
       sub.add_option("--time-divisor,-d", a->time_divisor,
                      "Fine time discretization factor d (env.time_divisor) [default: 1]");
       sub.add_option("--threads", a->threads,
                      "BLAS threads; torch intra-op threads stay 1 (run.threads) [default: 0 = all cores]");
       sub.add_option("--resume", a->resume, "Continue the run in this folder from its latest checkpoint");
       sub.add_flag("--force", a->force, "Replace an existing run in --out (removes its files first)");
       return std::function<int()>([a] { return run_train(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
