#pragma once
// Hidden-layer activations and weight initialisations of finerl's MLPs (torch-free: shared by the LibTorch
// module nn::Mlp and the flat-buffer engine nn::DenseMlp).
#include <string>

namespace finerl::nn {

enum class Activation { Tanh, ReLU };
enum class Init { Normc, TorchDefault };

Activation parse_activation(const std::string& s);  // "tanh" | "relu"; ConfigError otherwise
Init parse_init(const std::string& s);              // "normc" | "torch"; ConfigError otherwise

}  // namespace finerl::nn
