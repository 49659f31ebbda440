#include "finerl/nn/mlp.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>

#include "finerl/core/error.hpp"
#include "finerl/nn/dense_mlp.hpp"

namespace finerl::nn {

namespace {

struct FastTanh : torch::autograd::Function<FastTanh> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, const torch::Tensor& x) {
    const auto xc = x.contiguous();
    auto y = torch::empty_like(xc);
    tanh_array(xc.data_ptr<float>(), y.data_ptr<float>(), static_cast<size_t>(xc.numel()));
    ctx->save_for_backward({y});
    return y;
  }
  static torch::autograd::tensor_list backward(torch::autograd::AutogradContext* ctx,
                                               torch::autograd::tensor_list grad) {
    return {at::tanh_backward(grad[0], ctx->get_saved_variables()[0])};
  }
};

}  // namespace

torch::Tensor fast_tanh(const torch::Tensor& x) {
  if (x.scalar_type() != torch::kFloat32 || !x.device().is_cpu()) return torch::tanh(x);
  return FastTanh::apply(x);
}

void normc_init_(torch::nn::Linear& layer, double gain, std::optional<at::Generator> gen) {
  torch::NoGradGuard no_grad;
  auto w = gen ? torch::randn(layer->weight.sizes(), *gen, layer->weight.options())
               : torch::randn_like(layer->weight);
  w *=
      gain / w.pow(2).sum(1, /*keepdim=*/true).sqrt();  // unit L2 norm of each output unit's incoming weights
  layer->weight.copy_(w);
  if (layer->bias.defined()) layer->bias.zero_();
}

void torch_default_init_(torch::nn::Linear& layer, at::Generator gen) {
  torch::NoGradGuard no_grad;
  const double bound = 1.0 / std::sqrt(static_cast<double>(layer->weight.size(1)));
  layer->weight.uniform_(-bound, bound, gen);
  if (layer->bias.defined()) layer->bias.uniform_(-bound, bound, gen);
}

MlpImpl::MlpImpl(const MlpSpec& spec, std::optional<at::Generator> gen) : spec_(spec) {
  // torch::nn::Linear's constructor draws its default init from the global generator; with an own generator,
  // restore the global stream afterwards so that building a network never shifts anyone else's randomness.
  at::Generator global = at::detail::getDefaultCPUGenerator();
  const torch::Tensor global_state = gen ? global.get_state() : torch::Tensor();
  int64_t in = spec.in;
  std::vector<int64_t> sizes = spec.hidden;
  sizes.push_back(spec.out);
  for (size_t i = 0; i < sizes.size(); ++i) {
    torch::nn::Linear lin = register_module("linear" + std::to_string(i), torch::nn::Linear(in, sizes[i]));
    const bool head = i + 1 == sizes.size();
    if (spec.init == Init::Normc)
      normc_init_(lin, head ? spec.head_gain : 1.0, gen);
    else if (gen)
      torch_default_init_(lin, *gen);
    layers_.push_back(lin);
    if (!head && spec.layer_norm)
      norms_.push_back(register_module("norm" + std::to_string(i),
                                       torch::nn::LayerNorm(torch::nn::LayerNormOptions({sizes[i]}))));
    in = sizes[i];
  }
  if (gen) global.set_state(global_state);
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  for (size_t i = 0; i + 1 < layers_.size(); ++i) {
    x = layers_[i]->forward(x);
    if (spec_.layer_norm) x = norms_[i]->forward(x);
    x = spec_.activation == Activation::Tanh ? fast_tanh(x) : torch::relu(x);
  }
  return layers_.back()->forward(x);
}

}  // namespace finerl::nn
