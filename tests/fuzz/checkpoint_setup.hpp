#pragma once
// The run whose checkpoints the `checkpoint` target loads, shared with make_fuzz_seeds (which writes the seed
// checkpoints of tests/fuzz/corpus/checkpoint): the torch-free reference agent on Pendulum, a small replay
// buffer, an SRD threshold over a two-key subgoal. The identity of the run (algo, env, config) must match the
// seeds', or every load stops at the identity check.
#include <memory>
#include <string>
#include <utility>

#include "finerl/algo/random_agent.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/env/env.hpp"
#include "finerl/hrl/subgoal_threshold.hpp"
#include "finerl/replay/replay_buffer.hpp"
#include "finerl/train/trainer.hpp"

namespace finerl::fuzz {

inline const char* const kCheckpointConfig = "run:\n  algo: random\n  env: Pendulum\n";

struct TrainerParts {
  std::unique_ptr<Env> env, eval_env;
  std::unique_ptr<RandomAgent> agent;
  std::unique_ptr<Trainer> trainer;
};

inline TrainerParts make_trainer(const std::string& out_dir, int64_t total_steps) {
  TrainerParts p;
  p.env = make_env("Pendulum");
  p.eval_env = make_env("Pendulum");
  p.agent = std::make_unique<RandomAgent>(p.env->spec(), RandomAgentConfig{}, 0);
  TrainerOptions o;
  o.total_steps = total_steps;
  o.eval_every = 100;
  o.eval_episodes = 1;
  o.checkpoint_every = 0;
  o.progress = ProgressMode::None;
  o.algo = "random";
  o.env = "Pendulum";
  o.config_yaml = kCheckpointConfig;
  o.out_dir = out_dir;
  p.trainer = std::make_unique<Trainer>(*p.env, *p.eval_env, *p.agent, o);
  return p;
}

// The replay spec of a checkpoint's replay/ entries when they are small (so a seed with other sizes loads
// too), else the default one.
template <class T>
T small_entry(const Archive& ar, const std::string& key, T lo, T hi, T def) {
  if (!ar.has(key) || ar.get_bytes(key).size() != sizeof(T)) return def;
  const T v = ar.get<T>(key);
  return v >= lo && v <= hi ? v : def;
}
inline ReplaySpec replay_spec(const Archive& ar) {
  ReplaySpec s;
  s.capacity = small_entry<int64_t>(ar, "replay/capacity", 1, 64, 8);
  s.obs_dim = small_entry<int>(ar, "replay/obs_dim", 1, 6, 3);
  s.act_dim = small_entry<int>(ar, "replay/act_dim", 1, 4, 2);
  s.behaviour_dim = small_entry<int>(ar, "replay/behaviour_dim", 0, 4, 1);
  s.final_obs_capacity = 4;
  return s;
}

// SRD thresholds over the subgoal {pos: 2, vel: 1}; mode, factor and window as the checkpoint says (window if
// small), so both modes and factors are reached.
inline hrl::SubgoalThreshold make_threshold(const Archive& ar) {
  hrl::SrdConfig c;
  c.mode =
      ar.has("srd/mode") && ar.get_bytes("srd/mode") == "asrd" ? hrl::SrdMode::Asrd : hrl::SrdMode::Fixed;
  c.factor = ar.has("srd/factor") && ar.get_bytes("srd/factor") == "per_dimension"
                 ? hrl::SrdFactor::PerDimension
                 : hrl::SrdFactor::PerKey;
  c.window = small_entry<int64_t>(ar, "srd/window", 1, 64, 4);
  c.q = 0.3;
  return hrl::SubgoalThreshold(goal::KeyedLayout::sorted({{"pos", 2}, {"vel", 1}}), {0.1, 0.2}, c);
}

}  // namespace finerl::fuzz
