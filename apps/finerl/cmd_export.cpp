// finerl export: writes a trained run's deterministic policy for deployment (docs/deploy.md) as a TorchScript
// module, a self-contained C++ header or JSON weights. The policy is the agent's own description of what
// act(obs, explore=false) computes (Agent::describe_policy), completed with the env's action rescaling.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "finerl/algo/policy_export.hpp"
#include "finerl/algo/policy_torchscript.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/time_scaling.hpp"
#include "finerl/env/wrappers.hpp"
#include "help_text.hpp"
#include "output_check.hpp"
#include "run_loader.hpp"

namespace finerl::cli {
namespace {

struct ExportArgs {
  std::string run, checkpoint = "best", format, out, name_space = "finerl_policy";
  double ar1_alpha = 0.0, ar1_std = 0.0;
  bool ar1_from_run = false;
  const CLI::Option* ar1_alpha_option = nullptr;
  const CLI::Option* ar1_std_option = nullptr;
  const CLI::Option* namespace_option = nullptr;
  bool given(const CLI::Option* o) const { return o != nullptr && o->count() > 0; }
};

// The agent's description plus what only the run knows: its env, time divisor, control period and, when the
// env rescales actions (env.rescale_actions), the native action box.
PolicyDescription run_policy(const LoadedRun& r, const std::string& run_dir) {
  auto desc = r.agent->describe_policy();
  if (!desc)
    throw UsageError(
        "run '" + run_dir + "' has a '" + r.algo +
        "' agent, whose policy cannot be exported: export needs a flat agent whose deterministic "
        "policy is one feed-forward network (acer, acer-n, acerac, acerac2020, susacer, sac, td3, "
        "ppo, cdau)");
  PolicyDescription p = std::move(*desc);
  const EnvSpec& spec = r.env->spec();
  p.env = r.env_name;
  p.obs_scale = spec.obs_scale;  // env.velocity_scale: the deployed policy takes the raw observation
  p.time_divisor = spec.time_divisor;
  p.control_period = spec.dt;
  if (const auto* rescale = dynamic_cast<const RescaleAction*>(r.env.get())) {
    const Box& box = rescale->inner().spec().action;
    p.rescale = true;
    p.low = box.low;
    p.high = box.high;
    return p;
  }
  // Without the rescaling the agent acted in the env's own box, which the env clipped to; the description's
  // clip is to [-1, 1], so it only matches that box.
  const Box& box = spec.action;
  for (size_t i = 0; i < box.dim(); ++i)
    if (p.output == PolicyOutput::Clip && (box.low[i] != -1.0f || box.high[i] != 1.0f))
      throw UsageError("run '" + run_dir + "' has env.rescale_actions = false and the action box " +
                       box.describe() +
                       ": the exported policy clips to [-1, 1], which only matches a [-1, 1] box");
  return p;
}

std::string describe(const PolicyDescription& p) {
  std::string s = std::to_string(p.obs_dim);
  for (const auto& L : p.layers) s += " -> " + std::to_string(L.out);
  if (!p.layers.empty() && p.layers.size() > 1) s += " (" + to_string(p.layers.front().activation) + ")";
  s += p.obs_scale.empty() ? "" : ", the env's observation scaling";
  s += p.normalizer ? ", observation normaliser" : "";
  s += ", output " + to_string(p.output);
  s += p.rescale ? ", rescaled to the env's action box" : "";
  return s;
}

int run_export(const ExportArgs& a) {
  const bool header = a.format == "header";
  if (!header) {
    for (const auto* o : {a.ar1_alpha_option, a.ar1_std_option, a.namespace_option})
      if (a.given(o))
        throw UsageError(o->get_name() + " applies to --format header only, not --format " + a.format);
    if (a.ar1_from_run)
      throw UsageError("--ar1-from-run applies to --format header only, not --format " + a.format);
  }
  if (a.given(a.ar1_alpha_option) != a.given(a.ar1_std_option))
    throw UsageError("--ar1-alpha and --ar1-std go together (the AR(1) behaviour noise needs both)");
  if (a.ar1_from_run && a.given(a.ar1_alpha_option))
    throw UsageError(
        "--ar1-from-run takes alpha and std from the run: give it or --ar1-alpha/--ar1-std, not both");
  check_writable(a.out, "--out");

  LoadedRun r = load_run(a.run, a.checkpoint);
  const PolicyDescription p = run_policy(r, a.run);
  const std::string source = "run " + a.run + " (" + a.checkpoint + " checkpoint)";
  if (a.format == "json") {
    write_file_atomic(a.out, policy_json(p, source));
  } else if (header) {
    HeaderOptions opts;
    opts.name_space = a.name_space;
    opts.source = source;
    if (a.given(a.ar1_alpha_option)) opts.ar1 = Ar1HeaderNoise{a.ar1_alpha, a.ar1_std};
    if (a.ar1_from_run) {
      // The run's own behaviour noise: config values are base (d = 1) values, alpha per step is alpha^(1/d).
      if (r.algo != "acerac" && r.algo != "acerac2020")
        throw UsageError("--ar1-from-run needs an acerac or acerac2020 run (AR(1) behaviour noise), not '" +
                         r.algo + "'; give --ar1-alpha and --ar1-std instead");
      const double alpha = r.config.get_double(r.algo + ".alpha", 0.0, Range::half_open(0.0, 1.0));
      const double sd = r.config.get_double(r.algo + ".std", 0.0, Range::positive());
      opts.ar1 = Ar1HeaderNoise{TimeScaling{p.time_divisor}.alpha(alpha), sd};
      std::printf(
          "AR(1) behaviour noise from the run: alpha = %s.alpha^(1/%d) = %.6g per step, std = %s.std = "
          "%.6g\n",
          r.algo.c_str(), p.time_divisor, opts.ar1->alpha, r.algo.c_str(), sd);
    }
    write_file_atomic(a.out, policy_header(p, opts));
  } else {
    // Saved next to the target, then renamed: a failed save leaves no partial module at --out.
    const std::string tmp = a.out + ".tmp";
    save_policy_torchscript(p, tmp);
    std::error_code ec;
    std::filesystem::rename(tmp, a.out, ec);
    if (ec) {
      std::filesystem::remove(tmp, ec);
      throw IoError("cannot write " + a.out + ": " + ec.message());
    }
  }
  std::printf("exported the %s policy of %s (%s checkpoint) as %s: %s\nwrote %s\n", r.algo.c_str(),
              a.run.c_str(), a.checkpoint.c_str(), a.format.c_str(), describe(p).c_str(), a.out.c_str());
  return 0;
}

const CommandRegistrar reg{
    {"export", "Export a trained run's deterministic policy (TorchScript, C++ header, JSON)", 35,
     [](CLI::App& sub) {
       auto a = std::make_shared<ExportArgs>();
       sub.add_option("--run", a->run, "Run folder")->required();
       sub.add_option("--checkpoint", a->checkpoint, with_default("best | latest", a->checkpoint))
           ->check(CLI::IsMember({"best", "latest"}));
       sub.add_option("--format", a->format, "torchscript | header | json")
           ->required()
           ->check(CLI::IsMember({"torchscript", "header", "json"}));
       sub.add_option("--out", a->out, "Output file")->required();
       a->namespace_option = sub.add_option("--namespace", a->name_space,
                                            with_default("C++ namespace (header)", a->name_space));
       a->ar1_alpha_option = sub.add_option(
           "--ar1-alpha", a->ar1_alpha,
           "Header: add the AR(1) behaviour policy with this per-step noise correlation, in [0, 1)");
       a->ar1_std_option =
           sub.add_option("--ar1-std", a->ar1_std, "Header: the AR(1) noise's stationary std, > 0");
       sub.add_flag("--ar1-from-run", a->ar1_from_run,
                    "Header: add the AR(1) behaviour policy with the run's own noise (acerac, acerac2020)");
       return std::function<int()>([a] { return run_export(*a); });
     }}};

}  // namespace
}  // namespace finerl::cli
