#pragma once
// Sample quantiles. quantile_linear is numpy's default estimator (numpy.quantile, method="linear"; Hyndman and
// Fan's type 7): with the values sorted as x_0 <= ... <= x_{N-1} and h = (N - 1) q,
//   Q_q = x_floor(h) + (h - floor(h)) (x_ceil(h) - x_floor(h)),
// evaluated as numpy evaluates it (the interpolation is taken from the upper point when h - floor(h) >= 0.5), so
// the result equals numpy's to the last bit. It is the quantile of the adaptive subgoal required distance (ASRD,
// "Subgoal Reachability in Goal Conditioned Hierarchical Reinforcement Learning", eq. (2)).
#include <span>

namespace finerl {

// The q-quantile of `values` by linear interpolation (numpy's default). Selection, not a sort: O(N), no
// allocation; `values` is reordered in place. Throws std::invalid_argument for empty input, a NaN value, or q
// outside [0, 1].
double quantile_linear(std::span<double> values, double q);

}  // namespace finerl
