#pragma once
// A twin Q critic (clipped double Q: Fujimoto et al. 2018) on the flat-buffer MLP engine: two Q networks of one
// shape on [s, a], stored one after the other in one flat parameter buffer (the layout of baseline::TwinQ's
// parameters: q1's, then q2's). One object per use within an update (its tapes hold that pass's activations).
// Torch-free.
#include <cstdint>
#include <utility>

#include "finerl/nn/dense_mlp.hpp"

namespace finerl::baseline {

class DenseTwinQ {
 public:
  DenseTwinQ() = default;
  explicit DenseTwinQ(const nn::DenseShape& one_q) : net_(one_q) {}
  const nn::DenseMlp& net() const { return net_; }
  size_t block() const { return net_.size(); }  // parameters of one Q network

  // Heads h_k(x) ([batch] each; the agent applies its own output transform) for x [batch, in].
  std::pair<const float*, const float*> forward(const float* params, const float* x, int batch);
  // h_1(x) alone (TD3's actor loss uses only the first critic).
  const float* forward_q1(const float* params, const float* x, int batch);
  // Backpropagates dL/dh_k through the last forward. grads (both blocks) and dx_k may be nullptr; dh2 ==
  // nullptr skips the second network (after forward_q1).
  void backward(const float* params, const float* dh1, const float* dh2, float* grads, float* dx1,
                float* dx2);

 private:
  nn::DenseMlp net_;
  nn::DenseTape tape1_, tape2_;
};

// A loss summed in double, reported as the float32 value a LibTorch loss would have: beyond float's range it is
// inf, which the trainer's divergence check (non-finite loss) stops on.
inline double as_float32(double loss) {
  return static_cast<double>(static_cast<float>(loss));
}

// out[b] = [s_b, a_b]: the rows of a critic input.
void join_rows(const float* s, const float* a, int64_t batch, int64_t obs_dim, int64_t act_dim, float* out);

}  // namespace finerl::baseline
