#pragma once
// The bridge between LibTorch modules and the flat-buffer engine (nn/dense_mlp.hpp).
//
// flatten_parameters() re-homes every parameter of a module into one contiguous float tensor, keeping values,
// names and shapes: the module still initialises, saves, loads, copies (hard_update) and exports itself as
// before, while DenseMlp reads and updates the same memory through a span. The Adam state of a DenseAdam is
// checkpointed in torch::optim::Adam's format over the module's parameters, so checkpoints written before an
// agent moved to the engine resume, and the other way round.
#include <torch/torch.h>

#include <span>
#include <string>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/nn/dense_mlp.hpp"

namespace finerl::nn {

class FlatParams {
 public:
  FlatParams() = default;
  // Re-homes m's parameters (in named_parameters() order) into one tensor. `layout` lists the tensor sizes the
  // engine expects, in order; a module with other parameters is a std::logic_error (a programming error).
  FlatParams(torch::nn::Module& m, const std::vector<std::vector<int64_t>>& layout);
  // The same for a list of leaf tensors (several modules' parameters and free tensors, in this order).
  FlatParams(std::vector<torch::Tensor> params, const std::vector<std::vector<int64_t>>& layout);
  std::span<float> values() { return {values_.data_ptr<float>(), static_cast<size_t>(values_.numel())}; }
  std::span<const float> values() const {
    return {values_.data_ptr<float>(), static_cast<size_t>(values_.numel())};
  }
  float* data() { return values_.data_ptr<float>(); }
  const float* data() const { return values_.data_ptr<float>(); }
  size_t size() const { return static_cast<size_t>(values_.numel()); }

 private:
  torch::Tensor values_;
};

// One zeroed gradient buffer for all of m's parameters; every parameter's .grad() becomes a view into it, so that
// LibTorch's backward accumulates into it in place (AccumulateGrad adds into a defined gradient when grad mode is
// off, as in every first-order backward) and one flat-buffer optimiser step (DenseAdam) updates the whole
// network. Zero the buffer, not the views, between steps.
torch::Tensor attach_flat_grads(torch::nn::Module& m);
torch::Tensor attach_flat_grads(std::vector<torch::Tensor> params);

// The same sizes twice: the layout of a module holding two networks of one shape (a twin Q critic).
std::vector<std::vector<int64_t>> repeat_layout(const std::vector<std::vector<int64_t>>& layout, int times);

// A DenseAdam over the (flattened) tensors `params` as a torch::optim::Adam checkpoint (step, exp_avg and
// exp_avg_sq per tensor), and back. load: CheckpointError if the stored optimiser has other tensors.
void save_dense_adam(Archive& ar, const std::string& key, const std::vector<torch::Tensor>& params,
                     const DenseAdam& opt);
void load_dense_adam(const Archive& ar, const std::string& key, const std::vector<torch::Tensor>& params,
                     DenseAdam& opt);

}  // namespace finerl::nn
