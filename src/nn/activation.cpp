#include "finerl/nn/activation.hpp"

#include "finerl/core/error.hpp"

namespace finerl::nn {

Activation parse_activation(const std::string& s) {
  if (s == "tanh") return Activation::Tanh;
  if (s == "relu") return Activation::ReLU;
  throw ConfigError("activation '" + s + "' is not supported: must be one of tanh, relu");
}

Init parse_init(const std::string& s) {
  if (s == "normc") return Init::Normc;
  if (s == "torch") return Init::TorchDefault;
  throw ConfigError("init '" + s + "' is not supported: must be one of normc, torch");
}

}  // namespace finerl::nn
