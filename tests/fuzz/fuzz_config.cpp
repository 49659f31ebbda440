// libFuzzer target `config`: a YAML config file (finerl train --config) through the whole validation path of
// a new run (docs/usage.md, "Configuration"): Config::from_yaml_string, the readers of the run.*, env.*,
// train.*, srd.* and random.* keys as `finerl train` calls them, then check_all_used. The resolved
// config.yaml must read back as the same tree, since a resumed run and `finerl report` read it again.
#include <cmath>
#include <cstdint>
#include <string>

#include "finerl/algo/random_agent.hpp"
#include "finerl/core/config.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/hrl/subgoal_threshold.hpp"
#include "finerl/train/trainer.hpp"
#include "fuzz_common.hpp"

namespace {

using finerl::fuzz::check;
using finerl::fuzz::documented;

// The env of a run, as far as the option readers need it: the control period, the time limit and d of a
// classic task (the real spec would need the env built; these are the fields TrainerOptions::from reads).
finerl::EnvSpec synthetic_spec(const finerl::EnvOptions& eo) {
  finerl::EnvSpec spec;
  spec.id = "Pendulum";
  spec.observation = finerl::Box::uniform(3, -8.0f, 8.0f);
  spec.action = finerl::Box::uniform(1, -1.0f, 1.0f);
  spec.time_divisor = eo.time_divisor;
  spec.dt = 0.05 / eo.time_divisor;
  spec.max_episode_steps = eo.max_episode_steps < 0 ? 200 * eo.time_divisor : eo.max_episode_steps;
  return spec;
}

void read_like_train(finerl::Config& cfg) {
  documented("run keys", [&] {
    cfg.get_string("run.preset", "");
    finerl::find_env(cfg.get_string("run.env", "Pendulum"));  // UsageError for an unknown name
    cfg.get_string("run.algo", "random");
    cfg.get_int("run.seed", 0, finerl::Range::closed(0, 9.0e15));
    cfg.get_int("run.threads", 0, finerl::Range::closed(0, 1024));
  });
  finerl::EnvOptions eo;
  documented("env_options_from_config", [&] { eo = finerl::env_options_from_config(cfg); });
  finerl::UpdateSchedule schedule;
  documented("RandomAgentConfig::from", [&] {
    const auto r = finerl::RandomAgentConfig::from(cfg);
    schedule.learning_starts = r.learning_starts;
    schedule.update_every = r.update_every;
  });
  documented("TrainerOptions::from", [&] {
    const auto opts = finerl::TrainerOptions::from(cfg, synthetic_spec(eo), schedule);
    check(opts.total_steps >= 1 && opts.eval_episodes >= 1 && std::isfinite(opts.hf_cutoff_hz),
          "TrainerOptions::from returned an out-of-range option");
  });
  documented("SrdConfig::from", [&] { finerl::hrl::SrdConfig::from(cfg).validate(); });
  documented("check_all_used", [&] { cfg.check_all_used(); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(finerl::fuzz::as_text(data, size));
  finerl::Config cfg;
  if (!documented("Config::from_yaml_string",
                  [&] { cfg = finerl::Config::from_yaml_string(text, "fuzz.yaml"); }))
    return 0;
  read_like_train(cfg);
  // The resolved tree (every key read, defaults included) as config.yaml, and back: the same keys and values.
  const std::string yaml = cfg.to_yaml();
  finerl::Config back;
  documented("re-reading the resolved config.yaml", [&] {
    try {
      back = finerl::Config::from_yaml_string(yaml, "config.yaml");
    } catch (const finerl::Error& e) {
      finerl::fuzz::fail(std::string("the resolved config.yaml does not read back: ") + e.what() + "\n" +
                         yaml);
    }
  });
  check(back.to_yaml() == yaml, "the resolved config.yaml reads back as another tree:\n" + yaml);
  check(back.keys() == cfg.keys(), "the resolved config.yaml reads back with other keys:\n" + yaml);
  for (const auto& key : cfg.keys())
    check(back.raw(key) == cfg.raw(key), "config key '" + key + "' = '" + cfg.raw(key) + "' reads back as '" +
                                             back.raw(key) + "' from the resolved config.yaml");
  return 0;
}
