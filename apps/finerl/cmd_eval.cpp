// finerl eval: runs the deterministic policy of a trained run for N episodes and prints the returns.
#include <fmt/format.h>

#include <cstdio>

#include "commands.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"
#include "finerl/train/evaluate.hpp"
#include "help_text.hpp"
#include "returns_text.hpp"
#include "run_setup.hpp"

namespace finerl::cli {
namespace {

struct EvalArgs {
  std::string run, checkpoint = "best";
  int episodes = 10;
  long long seed = 12345;
};

int run_eval(const EvalArgs& a) {
  if (a.episodes < 1) throw UsageError("--episodes must be >= 1, got " + std::to_string(a.episodes));
  LoadedRun r = load_run(a.run, a.checkpoint);
  Rng seeds = Rng::derive(static_cast<uint64_t>(a.seed), "eval-cli");
  std::vector<float> scratch;
  const auto res =
      evaluate_policy(*r.env, *r.agent, a.episodes, seeds, default_hf_cutoff_hz(r.env->spec()), scratch);
  const std::string rets = format_returns(res.returns);
  std::printf(
      "%s on %s (%s checkpoint), %d episodes: return %.2f ± %.2f, length %.1f, smoothness %.4g, "
      "hf share %.4g\nreturns: [%s]\n",
      r.algo.c_str(), r.env_name.c_str(), a.checkpoint.c_str(), a.episodes, res.return_mean, res.return_std,
      res.length_mean, res.smoothness, res.hf_share, rets.c_str());
  write_file_atomic(
      a.run + "/eval.json",
      fmt::format("{{\"checkpoint\": \"{}\", \"episodes\": {}, \"return_mean\": {}, \"return_std\": {}, "
                  "\"length_mean\": {}, \"returns\": [{}]}}\n",
                  a.checkpoint, a.episodes, res.return_mean, res.return_std, res.length_mean, rets));
  return 0;
}

const CommandRegistrar reg{
    {"eval", "Evaluate a trained run's deterministic policy", 20, [](CLI::App& sub) {
       auto a = std::make_shared<EvalArgs>();
       sub.add_option("--run", a->run, "Run folder")->required();
       sub.add_option("--episodes", a->episodes, with_default("Number of test episodes", a->episodes));
       sub.add_option("--checkpoint", a->checkpoint, with_default("best | latest", a->checkpoint))
           ->check(CLI::IsMember({"best", "latest"}));
       sub.add_option("--seed", a->seed, with_default("Seed of the evaluation env resets", a->seed));
       return std::function<int()>([a] { return run_eval(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
