#pragma once
// Log-densities of action noise (plain C++; the agents use the LibTorch twins in algo/common.hpp).
//
// AR(1) sequence density (TNNLS appendix): for a window xi_0..xi_{L-1} of AR(1) noise with parameter alpha
// and C = diag(std^2),
//   conditional on xi_{-1} = prev:  N(B^L prev, Lambda_1^L (x) C),  Lambda_1[l,k] = alpha^|l-k| -
//   alpha^(l+k+2),
//                                   B^L = [alpha I; alpha^2 I; ...; alpha^L I];
//   at an episode start:            N(0, Lambda_0^L (x) C),         Lambda_0[l,k] = alpha^|l-k|.
// Because the process is Markov, both factorise into L one-step Gaussians (O(L) instead of O(L^3)):
//   sum_k ln N(xi_k; alpha xi_{k-1}, (1 - alpha^2) C), with the first factor ln N(xi_0; 0, C) at an episode
//   start.
#include <span>

namespace finerl {

// ln N(x; mean, diag(std^2)) for one vector.
double gaussian_log_density(std::span<const double> x, std::span<const double> mean,
                            std::span<const double> std);

// O(L) factorised log-density. `xi` is row-major [L, dim]; `prev` is xi_{-1} (dim values) or empty at an
// episode start.
double ar1_sequence_log_density(std::span<const double> xi, int L, double alpha, std::span<const double> std,
                                std::span<const double> prev);

// Dense reference from Lambda_0 / Lambda_1 / B^L (Eigen, Cholesky): same arguments, O((L dim)^3). For tests.
double ar1_sequence_log_density_dense(std::span<const double> xi, int L, double alpha,
                                      std::span<const double> std, std::span<const double> prev);

}  // namespace finerl
