#pragma once
// Optimiser helpers: Adam with configurable eps (Keras' 1e-7 for the ACER family, torch's 1e-8 for baselines)
// and Polyak averaging of target networks.
#include <torch/torch.h>

#include <memory>
#include <vector>

namespace finerl::nn {

struct AdamSpec {
  double lr = 3e-4;
  double beta1 = 0.9, beta2 = 0.999;
  double eps = 1e-8;
};

std::unique_ptr<torch::optim::Adam> make_adam(std::vector<torch::Tensor> params, const AdamSpec& spec);

// target <- (1 - tau) * target + tau * source, parameter by parameter (no graph, in place).
void polyak_update(torch::nn::Module& target, const torch::nn::Module& source, double tau);
// target <- source (exact copy of parameters and buffers).
void hard_update(torch::nn::Module& target, const torch::nn::Module& source);

// Global L2 norm of the gradients of `params` (for logging); 0 if none.
double grad_norm(const std::vector<torch::Tensor>& params);

}  // namespace finerl::nn
