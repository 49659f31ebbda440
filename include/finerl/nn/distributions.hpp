#pragma once
// Gaussian log-densities in LibTorch, written once for every agent: the diagonal Gaussian (by std, as the
// ACER family's fixed-std policies use it, or by log-std, as the baselines' learned-std policies do), its
// entropy, and the tanh-squashed Gaussian of SAC with its reparameterised sample.
//
// The std and log-std forms compute the same density with different floating-point operations; both are kept
// so that every agent's numbers stay bit-identical to the results in docs/results*.md.
#include <torch/torch.h>

namespace finerl::nn {

inline constexpr double kLog2Pi = 1.8378770664093453;  // ln(2 pi)

// ln N(x; mean, diag(std^2)) summed over the last dim; std broadcasts (e.g. [dim]).
torch::Tensor gaussian_log_density(const torch::Tensor& x, const torch::Tensor& mean,
                                   const torch::Tensor& std);
// sum_i ln N(x_i; mean_i, exp(log_std_i)^2) over the last dimension.
torch::Tensor gaussian_log_prob(const torch::Tensor& x, const torch::Tensor& mean,
                                const torch::Tensor& log_std);
// Entropy of the diagonal Gaussian, summed over the last dimension: sum_i (log_std_i + 0.5 ln(2 pi e)).
torch::Tensor gaussian_entropy(const torch::Tensor& log_std);
// ln(1 - tanh(u)^2) = 2 (ln 2 - u - softplus(-2u)), stable for large |u|.
torch::Tensor log1m_tanh_sq(const torch::Tensor& u);
// Density of a = tanh(u), u ~ N(mean, std^2): ln pi(a) = sum_i [ln N(u_i) - ln(1 - tanh(u_i)^2)]  (Haarnoja et
// al. 2018, "Soft Actor-Critic", eq. 21).
torch::Tensor tanh_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean,
                                     const torch::Tensor& log_std);

struct TanhGaussianSample {
  torch::Tensor action;    // tanh(u), in (-1, 1)
  torch::Tensor log_prob;  // [B]
  torch::Tensor pre_tanh;  // u
};
// Reparameterised: u = mean + std * eps, eps ~ N(0, I) from `gen` (gradients flow into mean and log_std).
TanhGaussianSample tanh_gaussian_sample(const torch::Tensor& mean, const torch::Tensor& log_std,
                                        at::Generator& gen);

}  // namespace finerl::nn
