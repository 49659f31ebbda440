#include "finerl/algo/dense_twin_q.hpp"

#include <cstring>

namespace finerl::baseline {

std::pair<const float*, const float*> DenseTwinQ::forward(const float* params, const float* x, int batch) {
  return {net_.forward(params, x, batch, tape1_), net_.forward(params + block(), x, batch, tape2_)};
}

const float* DenseTwinQ::forward_q1(const float* params, const float* x, int batch) {
  return net_.forward(params, x, batch, tape1_);
}

void DenseTwinQ::backward(const float* params, const float* dh1, const float* dh2, float* grads, float* dx1,
                          float* dx2) {
  net_.backward(params, tape1_, dh1, grads, dx1);
  if (dh2 == nullptr) return;
  net_.backward(params + block(), tape2_, dh2, grads == nullptr ? nullptr : grads + block(), dx2);
}

void join_rows(const float* s, const float* a, int64_t batch, int64_t obs_dim, int64_t act_dim, float* out) {
  const int64_t w = obs_dim + act_dim;
  for (int64_t b = 0; b < batch; ++b) {
    std::memcpy(out + b * w, s + b * obs_dim, sizeof(float) * obs_dim);
    std::memcpy(out + b * w + obs_dim, a + b * act_dim, sizeof(float) * act_dim);
  }
}

}  // namespace finerl::baseline
