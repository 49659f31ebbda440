#include "finerl/nn/optim.hpp"

#include <cmath>

namespace finerl::nn {

std::unique_ptr<torch::optim::Adam> make_adam(std::vector<torch::Tensor> params, const AdamSpec& spec) {
  torch::optim::AdamOptions o(spec.lr);
  o.betas({spec.beta1, spec.beta2});
  o.eps(spec.eps);
  return std::make_unique<torch::optim::Adam>(std::move(params), o);
}

void polyak_update(torch::nn::Module& target, const torch::nn::Module& source, double tau) {
  torch::NoGradGuard no_grad;
  auto tp = target.parameters();
  const auto sp = source.parameters();
  for (size_t i = 0; i < tp.size(); ++i) tp[i].mul_(1.0 - tau).add_(sp[i], tau);
}

void hard_update(torch::nn::Module& target, const torch::nn::Module& source) {
  torch::NoGradGuard no_grad;
  auto tp = target.parameters();
  const auto sp = source.parameters();
  for (size_t i = 0; i < tp.size(); ++i) tp[i].copy_(sp[i]);
  auto tb = target.buffers();
  const auto sb = source.buffers();
  for (size_t i = 0; i < tb.size(); ++i) tb[i].copy_(sb[i]);
}

double grad_norm(const std::vector<torch::Tensor>& params) {
  double sq = 0.0;
  for (const auto& p : params)
    if (p.grad().defined()) sq += p.grad().pow(2).sum().item<double>();
  return std::sqrt(sq);
}

}  // namespace finerl::nn
