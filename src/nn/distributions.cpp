#include "finerl/nn/distributions.hpp"

#include <cmath>

namespace finerl::nn {

torch::Tensor gaussian_log_density(const torch::Tensor& x, const torch::Tensor& mean,
                                   const torch::Tensor& std) {
  const auto z = (x - mean) / std;
  const double d = static_cast<double>(x.size(-1));
  return -0.5 * z.pow(2).sum(-1) - torch::log(std).expand_as(z).sum(-1) - 0.5 * d * kLog2Pi;
}

torch::Tensor gaussian_log_prob(const torch::Tensor& x, const torch::Tensor& mean,
                                const torch::Tensor& log_std) {
  const auto z = (x - mean) * torch::exp(-log_std);
  return (-0.5 * z.pow(2) - log_std - 0.5 * kLog2Pi).sum(-1);
}

torch::Tensor gaussian_entropy(const torch::Tensor& log_std) {
  return (log_std + 0.5 * (kLog2Pi + 1.0)).sum(-1);
}

torch::Tensor log1m_tanh_sq(const torch::Tensor& u) {
  return 2.0 * (std::log(2.0) - u - torch::nn::functional::softplus(-2.0 * u));
}

torch::Tensor tanh_gaussian_log_prob(const torch::Tensor& u, const torch::Tensor& mean,
                                     const torch::Tensor& log_std) {
  return gaussian_log_prob(u, mean, log_std) - log1m_tanh_sq(u).sum(-1);
}

TanhGaussianSample tanh_gaussian_sample(const torch::Tensor& mean, const torch::Tensor& log_std,
                                        at::Generator& gen) {
  const auto eps = at::normal(0.0, 1.0, mean.sizes(), gen, mean.options());
  TanhGaussianSample s;
  s.pre_tanh = mean + torch::exp(log_std) * eps;
  s.action = torch::tanh(s.pre_tanh);
  s.log_prob = tanh_gaussian_log_prob(s.pre_tanh, mean, log_std);
  return s;
}

}  // namespace finerl::nn
