#include "finerl/nn/dense_mlp.hpp"

#include <cblas.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

// Elementwise loops are compiled for three x86-64 levels and picked at load time (GCC function multiversioning),
// so a portable binary still runs AVX-512 / AVX2 loops where the CPU has them. The BLAS picks its own kernels.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define FINERL_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define FINERL_VECTOR_CLONES
#endif

namespace finerl::nn {
namespace {

void grow(std::vector<float>& v, size_t n) {
  if (v.size() < n) v.resize(n);
}

// y <- f(y + b) row by row (bias and activation fused into one pass over the GEMM's output).
FINERL_VECTOR_CLONES void bias_relu(float* y, const float* b, int rows, int cols) {
  for (int r = 0; r < rows; ++r) {
    float* row = y + static_cast<size_t>(r) * cols;
    for (int j = 0; j < cols; ++j) {
      const float z = row[j] + b[j];
      row[j] = z > 0.0f ? z : 0.0f;
    }
  }
}

// Bias, then tanh_array over the row (Eigen's vectorised tanh instead of one libm call per unit: the hidden
// layers of a tanh actor at batch 1 would spend more time in tanh than in the GEMV).
void bias_tanh(float* y, const float* b, int rows, int cols) {
  for (int r = 0; r < rows; ++r) {
    float* row = y + static_cast<size_t>(r) * cols;
    for (int j = 0; j < cols; ++j) row[j] += b[j];
    tanh_array(row, row, static_cast<size_t>(cols));
  }
}

FINERL_VECTOR_CLONES void bias_only(float* y, const float* b, int rows, int cols) {
  for (int r = 0; r < rows; ++r) {
    float* row = y + static_cast<size_t>(r) * cols;
    for (int j = 0; j < cols; ++j) row[j] += b[j];
  }
}

// g <- g * f'(z), with f' written through the activation's output a = f(z): ReLU 1[a > 0] (as torch's
// threshold_backward), tanh 1 - a^2.
FINERL_VECTOR_CLONES void relu_backward(float* g, const float* a, size_t n) {
  for (size_t i = 0; i < n; ++i) g[i] = a[i] > 0.0f ? g[i] : 0.0f;
}

FINERL_VECTOR_CLONES void tanh_backward(float* g, const float* a, size_t n) {
  for (size_t i = 0; i < n; ++i) g[i] *= 1.0f - a[i] * a[i];
}

// gb[j] += sum_r dz[r, j]
FINERL_VECTOR_CLONES void add_column_sums(float* gb, const float* dz, int rows, int cols) {
  for (int r = 0; r < rows; ++r) {
    const float* row = dz + static_cast<size_t>(r) * cols;
    for (int j = 0; j < cols; ++j) gb[j] += row[j];
  }
}

// c1 = 1 - b1 and c2 = 1 - b2 are rounded from double, as torch's scalars are (1.0f - 0.999f is 1.3e-5 off).
FINERL_VECTOR_CLONES void adam_update(float* p, const float* g, float* m, float* v, size_t n, float b1,
                                      float c1, float b2, float c2, float inv_sqrt_bc2, float eps,
                                      float step_size) {
  for (size_t i = 0; i < n; ++i) {
    m[i] = m[i] * b1 + g[i] * c1;
    v[i] = v[i] * b2 + g[i] * g[i] * c2;
    p[i] -= step_size * (m[i] / (std::sqrt(v[i]) * inv_sqrt_bc2 + eps));
  }
}

FINERL_VECTOR_CLONES void polyak(float* t, const float* s, size_t n, float keep, float take) {
  for (size_t i = 0; i < n; ++i) t[i] = t[i] * keep + s[i] * take;
}

}  // namespace

DenseMlp::DenseMlp(DenseShape shape) : shape_(std::move(shape)) {
  if (shape_.in < 1 || shape_.out < 1)
    throw std::invalid_argument("DenseMlp: input and output sizes must be >= 1");
  for (int h : shape_.hidden)
    if (h < 1) throw std::invalid_argument("DenseMlp: hidden layer sizes must be >= 1");
  widths_ = shape_.hidden;
  widths_.push_back(shape_.out);
  int in = shape_.in;
  for (int w : widths_) {
    w_off_.push_back(size_);
    size_ += static_cast<size_t>(w) * in;
    b_off_.push_back(size_);
    size_ += static_cast<size_t>(w);
    max_width_ = std::max(max_width_, w);
    in = w;
  }
}

std::vector<std::vector<int64_t>> DenseMlp::tensor_sizes() const {
  std::vector<std::vector<int64_t>> s;
  int in = shape_.in;
  for (int w : widths_) {
    s.push_back({w, in});
    s.push_back({w});
    in = w;
  }
  return s;
}

const float* DenseMlp::forward(const float* params, const float* x, int batch, DenseTape& tape) const {
  const int n_layers = layers();
  if (static_cast<int>(tape.output.size()) != n_layers) tape.output.resize(n_layers);
  tape.batch = batch;
  tape.input = x;
  const float* in = x;
  int in_dim = shape_.in;
  for (int l = 0; l < n_layers; ++l) {
    const int w = widths_[l];
    auto& out = tape.output[l];
    grow(out, static_cast<size_t>(batch) * w);
    float* y = out.data();
    const float* W = params + w_off_[l];
    const float* b = params + b_off_[l];
    if (batch == 1)  // y = W x (W is [w, in_dim] row-major)
      cblas_sgemv(CblasRowMajor, CblasNoTrans, w, in_dim, 1.0f, W, in_dim, in, 1, 0.0f, y, 1);
    else  // Y = X W^T
      cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasTrans, batch, w, in_dim, 1.0f, in, in_dim, W, in_dim,
                  0.0f, y, w);
    if (l + 1 == n_layers)
      bias_only(y, b, batch, w);
    else if (shape_.activation == Activation::ReLU)
      bias_relu(y, b, batch, w);
    else
      bias_tanh(y, b, batch, w);
    in = y;
    in_dim = w;
  }
  return tape.output.back().data();
}

void DenseMlp::backward(const float* params, DenseTape& tape, const float* dy, float* grads,
                        float* dx) const {
  const int batch = tape.batch;
  const int n_layers = layers();
  grow(tape.grad_a, static_cast<size_t>(batch) * max_width_);
  grow(tape.grad_b, static_cast<size_t>(batch) * max_width_);
  const float* dz = dy;  // dL/d(pre-activation) of layer l, [batch, w_l]
  float* scratch[2] = {tape.grad_a.data(), tape.grad_b.data()};
  for (int l = n_layers - 1; l >= 0; --l) {
    const int w = widths_[l];
    const int in_dim = l == 0 ? shape_.in : widths_[l - 1];
    const float* X = l == 0 ? tape.input : tape.output[l - 1].data();
    const float* W = params + w_off_[l];
    if (grads != nullptr) {
      // dW += dZ^T X  ([w, batch] x [batch, in_dim]),  db += column sums of dZ
      cblas_sgemm(CblasRowMajor, CblasTrans, CblasNoTrans, w, in_dim, batch, 1.0f, dz, w, X, in_dim, 1.0f,
                  grads + w_off_[l], in_dim);
      add_column_sums(grads + b_off_[l], dz, batch, w);
    }
    if (l == 0 && dx == nullptr) break;
    float* dprev = l == 0 ? dx : scratch[l % 2];
    // dX = dZ W  ([batch, w] x [w, in_dim])
    cblas_sgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, batch, in_dim, w, 1.0f, dz, w, W, in_dim, 0.0f,
                dprev, in_dim);
    if (l > 0) {
      const size_t n = static_cast<size_t>(batch) * in_dim;
      if (shape_.activation == Activation::ReLU)
        relu_backward(dprev, X, n);
      else
        tanh_backward(dprev, X, n);
    }
    dz = dprev;
  }
}

void DenseAdam::step(std::span<float> params, std::span<const float> grads) {
  if (params.size() != m.size() || grads.size() != m.size())
    throw std::invalid_argument("DenseAdam: " + std::to_string(m.size()) + " moments but " +
                                std::to_string(params.size()) + " parameters and " +
                                std::to_string(grads.size()) + " gradients");
  ++steps;
  const double t = static_cast<double>(steps);
  const double bc1 = 1.0 - std::pow(spec.beta1, t), bc2 = 1.0 - std::pow(spec.beta2, t);
  adam_update(params.data(), grads.data(), m.data(), v.data(), m.size(), static_cast<float>(spec.beta1),
              static_cast<float>(1.0 - spec.beta1), static_cast<float>(spec.beta2),
              static_cast<float>(1.0 - spec.beta2), static_cast<float>(1.0 / std::sqrt(bc2)),
              static_cast<float>(spec.eps), static_cast<float>(spec.lr / bc1));
}

void tanh_array(const float* x, float* y, size_t n) {
  const auto count = static_cast<Eigen::Index>(n);
  Eigen::Map<Eigen::ArrayXf>(y, count) = Eigen::Map<const Eigen::ArrayXf>(x, count).tanh();
}

void polyak_average(std::span<float> target, std::span<const float> source, double tau) {
  if (target.size() != source.size())
    throw std::invalid_argument("polyak_average: target has " + std::to_string(target.size()) +
                                " entries, source " + std::to_string(source.size()));
  polyak(target.data(), source.data(), target.size(), static_cast<float>(1.0 - tau), static_cast<float>(tau));
}

}  // namespace finerl::nn
