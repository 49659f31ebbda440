#pragma once
// Saving network weights, optimiser states, tensors and torch generators into a finerl Archive (checkpoint),
// and applying thread settings. Loading checks names and shapes and throws CheckpointError on a mismatch.
#include <torch/torch.h>

#include <string>

#include "finerl/core/archive.hpp"

namespace finerl::nn {

void save_module(Archive& ar, const std::string& key, const torch::nn::Module& m);
void load_module(const Archive& ar, const std::string& key, torch::nn::Module& m);
void save_optimizer(Archive& ar, const std::string& key, const torch::optim::Optimizer& opt);
void load_optimizer(const Archive& ar, const std::string& key, torch::optim::Optimizer& opt);
void save_tensor(Archive& ar, const std::string& key, const torch::Tensor& t);
torch::Tensor load_tensor(const Archive& ar, const std::string& key);
void save_generator(Archive& ar, const std::string& key, const at::Generator& gen);
void load_generator(const Archive& ar, const std::string& key, at::Generator& gen);

// A CPU generator seeded from a finerl stream seed (agents own one each; never use the global generator).
at::Generator make_generator(uint64_t seed);

// Deployment: writes the module's parameters as a TorchScript-loadable archive (torch::save of the module).
void export_module(const torch::nn::Module& m, const std::string& path);

}  // namespace finerl::nn
