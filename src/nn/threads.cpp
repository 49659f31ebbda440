#include "finerl/nn/threads.hpp"

#include <ATen/Version.h>
#include <dlfcn.h>
#include <torch/torch.h>

#include <thread>

namespace finerl::nn {
namespace {
using SetFn = void (*)(int);
using GetFn = int (*)();
// OpenBLAS keeps its own pool; torch::set_num_threads does not change it. Resolve its controls at run time so
// no link or header dependency on a particular BLAS is needed (a no-op with the reference BLAS).
SetFn blas_set() {
  return reinterpret_cast<SetFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
}
GetFn blas_get() {
  return reinterpret_cast<GetFn>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
}

// LibTorch exports no getter for its dispatch capability; show_config() reports it as "CPU capability usage: X".
// Calling it fixes the capability for the process, like any first kernel dispatch.
std::string query_aten_capability() {
  const std::string config = at::show_config();
  const std::string key = "CPU capability usage: ";
  const auto pos = config.find(key);
  if (pos == std::string::npos) return "unknown";
  const auto begin = pos + key.size();
  return config.substr(begin, config.find_first_of("\n", begin) - begin);
}
}  // namespace

std::string ThreadInfo::describe() const {
  return "torch intra-op threads " + std::to_string(torch_intra_op) + ", BLAS threads " +
         (blas < 0 ? std::string("n/a") : std::to_string(blas)) + ", oneDNN " + (mkldnn ? "on" : "off") +
         ", ATen " + aten_capability;
}

ThreadInfo current_threads() {
  ThreadInfo t;
  t.torch_intra_op = torch::get_num_threads();
  if (auto g = blas_get()) t.blas = g();
  t.mkldnn = at::hasMKLDNN();
  t.aten_capability = query_aten_capability();
  return t;
}

ThreadInfo configure_threads(int threads) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  torch::set_num_threads(1);
  static bool inter_set = false;
  if (!inter_set) {
    try {
      torch::set_num_interop_threads(1);
    } catch (const c10::Error&) {
      // already started by an earlier parallel op; harmless
    }
    inter_set = true;
  }
  if (auto s = blas_set()) s(threads);
  return current_threads();
}

}  // namespace finerl::nn
