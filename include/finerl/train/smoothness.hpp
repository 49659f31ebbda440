#pragma once
// Action-smoothness metrics of one evaluation episode (docs/report.md, "Definitions"). Actions are row-major,
// T steps x dim (a[t * dim + i]), in the agent's normalised box [-1, 1], one row per control period dt
// (seconds, already divided by the time divisor, i.e. EnvSpec::dt).
//
//  * mean_squared_action_change = (1 / (T - 1)) sum_{t=1}^{T-1} ||a_t - a_{t-1}||^2.
//    For AR(1) noise alone it equals 2 (1 - alpha) tr C (TNNLS Sec. IV; docs/algorithms.md, "Formulas").
//    NaN when T < 2 (nothing to compare).
//
//  * high_frequency_energy_share = share of the spectral energy of the mean-removed action signal that lies
//  at
//    frequencies strictly above `cutoff_hz`, summed over action dimensions:
//        x_i[t] = a_i[t] - mean_t a_i[t],   X_i[k] = sum_t x_i[t] exp(-2 pi j k t / T)   (exact DFT, k =
//        0..T-1) f_k = min(k, T - k) / (T dt)       (the physical frequency of bin k, folded: bins k and T-k
//        are one
//                                            real frequency; f ranges over [0, 1 / (2 dt)], the Nyquist
//                                            frequency)
//        share = sum_i sum_{k : f_k > cutoff_hz} |X_i[k]|^2  /  sum_i sum_k |X_i[k]|^2.
//    In [0, 1]; 0 for a constant signal (no energy) and when T < 2. By Parseval the denominator is
//    T sum_i sum_t x_i[t]^2, so the share does not depend on signal scale. A sine of a bin frequency f gives
//    0 if f <= cutoff and 1 if f > cutoff; white noise gives about (f_Nyquist - cutoff) / f_Nyquist. Because
//    the frequencies are physical (Hz, via dt), the metric is comparable across time divisors d: a finer
//    control period only extends the band upwards. The DFT is computed exactly for any T (radix-2 FFT,
//    Bluestein's algorithm for other lengths), O(T log T).
#include <complex>
#include <span>
#include <vector>

namespace finerl {

double mean_squared_action_change(std::span<const float> actions, int T, int dim);

double high_frequency_energy_share(std::span<const float> actions, int T, int dim, double dt,
                                   double cutoff_hz);

// In-place forward DFT of any length (X[k] = sum_t x[t] exp(-2 pi j k t / n)); exposed for tests.
void dft_inplace(std::vector<std::complex<double>>& x);

}  // namespace finerl
