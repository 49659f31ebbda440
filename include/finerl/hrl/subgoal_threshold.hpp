#pragma once
// The subgoal required distance (SRD) of a goal-conditioned hierarchy: the thresholds eps under which the lower
// level counts a subgoal as achieved (docs/hrl.md, "Subgoal thresholds (SRD, ASRD)"). Two strategies:
//  - Fixed: eps = eps0, the task's hand-tuned per-key thresholds times srd.multiplier, for the whole run (HAC and
//    HiTS as published).
//  - Asrd: the adaptive SRD of "Subgoal Reachability in Goal Conditioned Hierarchical Reinforcement Learning"
//    (Sec. 4, Algorithm 1, eq. (2)). After every higher-level action the hierarchy pushes the final error
//    d = g - f(s_end) into a FIFO of the last N errors; once the FIFO holds N errors, eps is the q-quantile of the
//    errors' sizes (per key or per dimension, srd.factor), otherwise eps0. The new eps applies to the following
//    calls of achieved().
// Torch-free; push() and achieved() never allocate (the FIFO and the quantile scratch are allocated by the
// constructor), and load() copies into those buffers.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/config.hpp"
#include "finerl/env/goal/goal_task.hpp"

namespace finerl::hrl {

enum class SrdMode { Fixed, Asrd };
// How a multi-dimensional subgoal key (Platforms' position[2], velocity[2]) is measured. For 1-D keys the two
// agree.
enum class SrdFactor {
  PerKey,        // ||a_k - g_k||_2 < eps_k per key (graph_rl's criterion); ASRD: eps_k = Q_q({||d_k||_2})
  PerDimension,  // |a_j - g_j| < eps_j per dimension (a box); ASRD: eps_j = Q_q({|d_j|}), eq. (2) literally
};

std::string_view to_string(SrdMode m);    // "fixed", "asrd"
std::string_view to_string(SrdFactor f);  // "per_key", "per_dimension"

struct SrdConfig {
  SrdMode mode = SrdMode::Fixed;         // srd.mode: fixed | asrd
  double q = 0.1;                        // srd.q in (0, 1): the quantile of the errors (ASRD)
  int64_t window = 1000;                 // srd.window N >= 1: FIFO size, in higher-level actions (ASRD)
  double multiplier = 1.0;               // srd.multiplier > 0: scales the whole eps0 vector
  SrdFactor factor = SrdFactor::PerKey;  // srd.factor: per_key | per_dimension
  bool push_truncated = true;            // srd.push_truncated: also push HL actions cut short by the env
                                         // ending (success, time limit) or by the subgoal budget; read by the
                                         // hierarchy, which decides whether to call push()
  // Reads the srd.* keys; ConfigError naming the key, the value and the allowed range or values.
  static SrdConfig from(const Config& c);
  // ConfigError naming the srd.* key unless every field is in range (from() guarantees it).
  void validate() const;
};

class SubgoalThreshold {
 public:
  // No keys; achieved() is then true for empty vectors only. Assign a real threshold before use.
  SubgoalThreshold() = default;
  // eps0_per_key: the task's default per-key subgoal thresholds (GoalTaskSpec::subgoal_thresholds), one finite
  // value > 0 per key of `subgoal` (ConfigError naming the key otherwise); eps0 = eps0_per_key * cfg.multiplier.
  // Allocates the FIFO (N x dim floats) and the quantile scratch (N doubles) in Asrd mode.
  SubgoalThreshold(goal::KeyedLayout subgoal, std::vector<double> eps0_per_key, const SrdConfig& cfg);

  // The criterion in force, with the current eps. PerKey: for every key ||a_k - g_k||_2 < eps_k (strict, exactly
  // goal::keys_within); PerDimension: |a_j - g_j| < eps_j for every dimension. Differences are taken in double.
  // UsageError if a size differs from the layout's dim.
  bool achieved(std::span<const float> achieved, std::span<const float> goal) const;

  // ASRD hook, to call once an HL action has ended and the lower level's transitions of it are stored (no-op in
  // Fixed mode). Pushes d = goal - achieved (signed, subgoal layout, as float) into the FIFO of the last N errors
  // (the oldest is dropped) and, once the FIFO holds N errors, recomputes eps from all of them; before that eps
  // stays eps0. UsageError (and no change) on a size mismatch or a non-finite difference.
  void push(std::span<const float> goal, std::span<const float> achieved);

  // Current eps per key. PerDimension mode: the largest eps_j over the key's dimensions (a summary for logging;
  // the criterion is per_dimension()).
  std::span<const double> per_key() const { return eps_key_; }
  // Current eps per dimension. PerKey mode: every dimension carries its key's eps.
  std::span<const double> per_dimension() const { return eps_dim_; }
  // eps0 (the task's thresholds times srd.multiplier) per key.
  std::span<const double> initial_per_key() const { return eps0_key_; }

  int64_t fifo_size() const { return count_; }  // errors in the FIFO, <= srd.window (0 in Fixed mode)
  int64_t pushes() const { return pushes_; }    // errors pushed since construction (0 in Fixed mode)
  bool adapted() const { return cfg_.mode == SrdMode::Asrd && count_ == cfg_.window; }  // eps != eps0
  const SrdConfig& config() const { return cfg_; }
  const goal::KeyedLayout& layout() const { return layout_; }

  // The whole mutable state under `prefix` ("<prefix>/fifo", "head", "count", "pushes", "eps_key", "eps_dim",
  // plus "mode", "factor", "window", "dim" to refuse a checkpoint of another configuration).
  void save(Archive& ar, const std::string& prefix) const;
  // CheckpointError naming the entry if the checkpoint was written with another mode, factor, window or layout,
  // or holds inconsistent values; the state is unchanged then.
  void load(const Archive& ar, const std::string& prefix);

 private:
  void recompute();
  void check_size(std::span<const float> v, const char* what) const;

  goal::KeyedLayout layout_;
  SrdConfig cfg_;
  size_t dim_ = 0;
  std::vector<int> key_of_dim_;   // dimension -> key index
  std::vector<double> eps0_key_;  // eps0 per key
  std::vector<double> eps_key_;   // current eps per key
  std::vector<double> eps_dim_;   // current eps per dimension
  std::vector<float> fifo_;       // window x dim errors d, ring; row head_ is the next to overwrite
  std::vector<double> scratch_;   // window values for the quantile
  int64_t head_ = 0, count_ = 0, pushes_ = 0;
};

}  // namespace finerl::hrl
