#pragma once
// MLP builder on LibTorch: Linear layers with tanh/ReLU hidden activations (optionally LayerNorm before the
// activation, as CDAU uses) and a linear head. Initialisation: "normc" (OpenAI baselines: every output unit's
// incoming weight vector has unit L2 norm, times `gain`; biases zero), as the ACER-family authors use, or
// LibTorch's default (Kaiming-uniform), as SB3/CleanRL use.
#include <torch/torch.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "finerl/nn/activation.hpp"

namespace finerl::nn {

struct MlpSpec {
  int64_t in = 0;
  std::vector<int64_t> hidden = {256, 256};
  int64_t out = 1;
  Activation activation = Activation::Tanh;
  Init init = Init::Normc;
  double head_gain = 1.0;   // normc gain of the last layer (e.g. 0.01 for a near-zero initial policy)
  bool layer_norm = false;  // Linear -> LayerNorm -> activation
};

class MlpImpl : public torch::nn::Module {
 public:
  // With `gen`, every initial weight is drawn from that generator, layer by layer (weights, then biases), and
  // torch's global generator is left where it was: every agent builds its networks this way, from its own
  // generator seeded from the run seed (docs/architecture.md, "Random streams by name"). Without it (tests
  // only), from torch's global generator.
  explicit MlpImpl(const MlpSpec& spec, std::optional<at::Generator> gen = std::nullopt);
  torch::Tensor forward(torch::Tensor x);
  const MlpSpec& spec() const { return spec_; }

 private:
  MlpSpec spec_;
  std::vector<torch::nn::Linear> layers_;
  std::vector<torch::nn::LayerNorm> norms_;
};
TORCH_MODULE(Mlp);

// tanh(x) through nn::tanh_array (nn/dense_mlp.hpp), with LibTorch's tanh backward (1 - y^2) g: the activation
// of every tanh Mlp, so that the flat-buffer engine and LibTorch compute the same activations (and 2.4x faster
// than LibTorch 1.13's AVX2 tanh). Float32 only.
torch::Tensor fast_tanh(const torch::Tensor& x);

// W <- randn; W /= ||W_row||; W *= gain; b <- 0 (torch Linear stores weights [out, in]: normalise each row).
void normc_init_(torch::nn::Linear& layer, double gain = 1.0,
                 std::optional<at::Generator> gen = std::nullopt);
// LibTorch's default Linear init (kaiming_uniform with a = sqrt(5): W, b ~ U(-1/sqrt(fan_in),
// 1/sqrt(fan_in))), drawn from `gen`.
void torch_default_init_(torch::nn::Linear& layer, at::Generator gen);

}  // namespace finerl::nn
