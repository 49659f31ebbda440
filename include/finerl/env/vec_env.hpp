#pragma once
// n copies of one task stepped together, optionally on worker threads: batched rollouts in C++ and the Python
// bindings' make_vec_env (docs/python.md). Autoreset follows Gymnasium's vector API (gymnasium >= 1.0):
//  * NextStep (Gymnasium's default): a copy whose episode ended at step t returns its true final observation
//    at t; at step t + 1 its action is ignored and it is reset instead, returning the first observation of the
//    new episode with reward 0 and terminated = truncated = false.
//  * SameStep: the copy is reset within step t; `obs` holds the new episode's first observation and
//    `final_obs` the ended episode's last one (rows of the copies that ended; `ended` marks them).
// Seeding: reset(seeds) resets copy i with seeds[i] and starts copy i's stream of later reset seeds from it
// (reset_seed_stream), so a vector env reset with the same seeds replays the same episodes, autoresets
// included, and equals Gymnasium's SyncVectorEnv over finerl's Python envs (which draw unseeded resets from
// the same stream).
// No allocation per step: every buffer is the caller's or sized at construction.
#include <cstdint>
#include <exception>
#include <memory>
#include <span>
#include <vector>

#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"

namespace finerl {

enum class AutoresetMode { NextStep, SameStep };

// The seeds of the resets that follow reset(seed) without a seed of their own: stream "env-reset" of `seed`.
inline Rng reset_seed_stream(uint64_t seed) {
  return Rng::derive(seed, "env-reset");
}

// Where step() writes its results: n rows each (n = num_envs()); obs and final_obs are n x obs_dim floats.
struct VecStepOutput {
  std::span<float> obs;
  std::span<double> rewards;
  std::span<uint8_t> terminated, truncated;
  std::span<float> final_obs;  // SameStep only (may be empty for NextStep)
  std::span<uint8_t> ended;    // SameStep only: 1 where final_obs holds a row
};

class WorkerPool;

class VecEnv {
 public:
  // `envs` are copies of one task (same spec; UsageError otherwise), at least one. threads >= 1 (1: the
  // calling thread steps every copy); more threads than copies are not started.
  VecEnv(std::vector<std::unique_ptr<Env>> envs, int threads, AutoresetMode mode = AutoresetMode::NextStep);
  ~VecEnv();
  VecEnv(const VecEnv&) = delete;
  VecEnv& operator=(const VecEnv&) = delete;

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int threads() const { return threads_; }
  AutoresetMode autoreset() const { return mode_; }
  const EnvSpec& spec() const { return envs_.front()->spec(); }
  Env& env(int i) { return *envs_[static_cast<size_t>(i)]; }

  // Resets every copy: copy i with seeds[i] (seeds.size() == num_envs()); obs_out is n x obs_dim.
  void reset(std::span<const uint64_t> seeds, std::span<float> obs_out);
  // actions: n x act_dim. Copies step in parallel; an exception of any copy is rethrown here (the first by
  // index) after all have finished their step.
  void step(std::span<const float> actions, const VecStepOutput& out);

 private:
  void step_one(size_t i, std::span<const float> actions, const VecStepOutput& out);
  void check_sizes(std::span<const float> actions, const VecStepOutput& out) const;

  std::vector<std::unique_ptr<Env>> envs_;
  std::vector<Rng> reset_seeds_;      // per copy: seeds of its autoresets
  std::vector<uint8_t> needs_reset_;  // NextStep: the copy ended at the previous step
  std::vector<std::exception_ptr> errors_;
  int threads_ = 1;
  AutoresetMode mode_;
  bool was_reset_ = false;
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace finerl
