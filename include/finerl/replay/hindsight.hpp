#pragma once
// Index rules of hindsight goal relabelling in goal-conditioned hierarchies (HAC and HiTS as implemented in the
// graph_rl framework that produced the numbers of the HiTS paper and of "Subgoal Reachability in Goal Conditioned
// Hierarchical Reinforcement Learning"; docs/hrl.md). For transition idx of an n-transition (sub)episode they
// choose the transitions whose achieved goals become hindsight goals; the caller builds the relabelled
// transitions. All draws are uniform with replacement; `out` is cleared first and reused (no allocation once its
// capacity suffices).
#include <string>
#include <string_view>
#include <vector>

#include "finerl/core/rng.hpp"

namespace finerl {

enum class HindsightStrategy { Future, Episode };

// "future" | "episode"; ConfigError naming `field` and the allowed values otherwise.
HindsightStrategy parse_hindsight_strategy(std::string_view name, const std::string& field);
std::string_view to_string(HindsightStrategy s);

// HAC (every level). Future: min(n_hg, n - idx - 1) indices from (idx, n), strictly after idx (the last
// transition gets none). Episode: min(n_hg, n) indices from [0, n).
// std::invalid_argument unless 0 <= idx < n and n_hg >= 0.
void hac_hindsight_indices(HindsightStrategy s, int idx, int n, int n_hg, Rng& rng, std::vector<int>& out);

// HiTS level 0 (future, timed subgoals): count = 2 (n - idx) / n * n_hg rounded stochastically (floor, plus 1
// with probability equal to the fractional part; one uniform is drawn in every call), so that on average over
// idx the count is about n_hg; indices from [idx, n), idx included (the hindsight timed goal that expires at
// once). std::invalid_argument unless 0 <= idx < n and n_hg >= 0.
void hits_hindsight_indices(int idx, int n, int n_hg, Rng& rng, std::vector<int>& out);

}  // namespace finerl
