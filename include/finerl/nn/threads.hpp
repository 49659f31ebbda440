#pragma once
// One thread setting for the whole process (docs/usage.md, "Threads"). On 2 cores the measured best is torch
// intra-op threads = 1 and BLAS threads = cores: the two pools spin against each other otherwise (SAC update
// 7.7 ms vs 28.9 ms; docs/benchmarks.md, "Reference measurements").
#include <string>

namespace finerl::nn {

struct ThreadInfo {
  int torch_intra_op = 0;
  int blas = -1;  // -1 if the BLAS exposes no thread control (reference BLAS)
  bool mkldnn = false;
  std::string aten_capability;  // LibTorch's SIMD kernels: "AVX2", "AVX512" (nn/cpu_kernels.hpp)
  std::string describe() const;
};

// threads <= 0: use all cores. Sets torch intra-op threads to 1, inter-op 1, and BLAS (OpenBLAS) threads to
// `threads`. Safe to call more than once; the inter-op setting only applies on the first call.
ThreadInfo configure_threads(int threads);
ThreadInfo current_threads();

}  // namespace finerl::nn
