#pragma once
// A PolicyDescription (algo/policy.hpp) as one TorchScript module (LibTorch; docs/deploy.md): normaliser,
// layers, output transform and rescaling in its forward(), loadable with torch::jit::load in C++ and
// torch.jit.load in Python. forward(obs) takes [obs_dim] or [batch, obs_dim] float32 and returns the action(s)
// the env applies, float32.
#include <string>

#include "finerl/algo/policy.hpp"

namespace finerl {

// The TorchScript source of forward() (its constants inlined; the weights are the module's parameters
// w<l>, b<l>, the normaliser and the rescaling its buffers).
std::string policy_torchscript_source(const PolicyDescription& p);

// Builds the module and saves it to `path` (validate_policy's UsageError; IoError naming the path when it
// cannot be written).
void save_policy_torchscript(const PolicyDescription& p, const std::string& path);

}  // namespace finerl
