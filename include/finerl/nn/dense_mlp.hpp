#pragma once
// A torch-free MLP engine: forward, backward and Adam over one flat float buffer per network
// (docs/benchmarks-profile.md, docs/architecture.md "Two network engines").
//
// Small networks (32-64 units, batch 100-256, batch-1 acting) spend almost all of their time in LibTorch's
// per-op cost (dispatch, autograd bookkeeping, one Adam step per parameter tensor, temporaries), not in
// arithmetic. This engine does the same arithmetic with one BLAS call per layer and direction and plain loops
// for the rest, with every buffer preallocated: after the first call at a batch size, no call allocates.
//
// Parameter layout, one network: for each layer l (hidden layers, then the head), W_l as [out_l, in_l]
// row-major, then b_l [out_l] -- the order and layout of nn::Mlp's named_parameters() (torch Linear stores
// weights [out, in]), so a torch module whose parameters were re-homed into one contiguous tensor
// (nn/flat_params.hpp) is read and updated in place by this engine, and its checkpoints are unchanged.
// Activations: tanh or ReLU after every hidden layer, a linear head; no LayerNorm.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "finerl/nn/activation.hpp"

namespace finerl::nn {

struct DenseShape {
  int in = 0;
  std::vector<int> hidden;
  int out = 1;
  Activation activation = Activation::ReLU;
};

// Activations of one forward pass at one batch size, kept for the backward pass, and the backward pass's
// scratch. Grows on first use at a larger batch; a tape serves one network at a time.
struct DenseTape {
  int batch = 0;
  const float* input = nullptr;            // the caller's [batch, in] input (must stay valid until backward)
  std::vector<std::vector<float>> output;  // output[l]: [batch, out_l] after layer l's activation
  std::vector<float> grad_a, grad_b;       // backward scratch: [batch, max width] each
};

class DenseMlp {
 public:
  DenseMlp() = default;
  explicit DenseMlp(DenseShape shape);  // std::invalid_argument for sizes < 1

  const DenseShape& shape() const { return shape_; }
  int in() const { return shape_.in; }
  int out() const { return shape_.out; }
  int layers() const { return static_cast<int>(widths_.size()); }
  size_t size() const { return size_; }  // number of parameters
  // Sizes of the parameter tensors in layout order ({out, in} for a weight, {out} for a bias).
  std::vector<std::vector<int64_t>> tensor_sizes() const;

  // y = f(x) for x [batch, in] row-major; returns tape.output.back() ([batch, out]).
  const float* forward(const float* params, const float* x, int batch, DenseTape& tape) const;
  // Backpropagates dy [batch, out] through the pass recorded in `tape`. grads != nullptr: adds dL/dparams into
  // grads (layout of params; zero it first for a fresh gradient). dx != nullptr: writes dL/dx [batch, in].
  void backward(const float* params, DenseTape& tape, const float* dy, float* grads, float* dx) const;

 private:
  DenseShape shape_;
  std::vector<int> widths_;            // out_l per layer (hidden..., out)
  std::vector<size_t> w_off_, b_off_;  // offsets of W_l and b_l in the flat buffer
  size_t size_ = 0;
  int max_width_ = 0;
};

// Adam (Kingma & Ba 2015) exactly as torch::optim::Adam computes it (no weight decay, no AMSGrad):
//   m <- b1 m + (1 - b1) g;  v <- b2 v + (1 - b2) g^2;  p <- p - lr/(1 - b1^t) * m / (sqrt(v)/sqrt(1 - b2^t) + eps)
// over one flat buffer: one pass instead of ~10 ops per parameter tensor.
struct DenseAdamSpec {
  double lr = 3e-4;
  double beta1 = 0.9, beta2 = 0.999;
  double eps = 1e-8;
};

struct DenseAdam {
  DenseAdamSpec spec;
  std::vector<float> m, v;  // first and second moments, one per parameter
  int64_t steps = 0;        // t

  DenseAdam() = default;
  DenseAdam(size_t n, const DenseAdamSpec& s) : spec(s), m(n, 0.0f), v(n, 0.0f) {}
  void step(std::span<float> params, std::span<const float> grads);
};

// y = tanh(x) elementwise, vectorised (Eigen's rational approximation: within 3e-7 of std::tanh in float,
// 2.4x faster than LibTorch 1.13's AVX2 tanh on this project's machine). x and y may be the same buffer. The one
// tanh of finerl's networks: DenseMlp and nn::Mlp (through nn::fast_tanh) both use it, so acting on the engine
// and training through LibTorch compute the same activations.
void tanh_array(const float* x, float* y, size_t n);

// target <- (1 - tau) target + tau source, elementwise (Polyak averaging of target networks).
void polyak_average(std::span<float> target, std::span<const float> source, double tau);

}  // namespace finerl::nn
