#include "finerl/nn/cpu_kernels.hpp"

#include <dlfcn.h>

#include <cctype>
#include <cstdlib>
#include <optional>

#include "finerl/core/error.hpp"
#include "finerl/core/text.hpp"

namespace finerl::nn {
namespace {

using NameFn = char* (*)();
using VoidFn = void (*)();

// OpenBLAS is resolved at run time, as in threads.cpp: no link or header dependency on a particular BLAS.
std::string blas_core_name() {
  auto f = reinterpret_cast<NameFn>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  if (f == nullptr) return "";
  const char* s = f();
  return s != nullptr ? std::string(s) : std::string();
}

bool cpu_has_avx512() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

bool blas_runs_avx2(const std::string& core) {
  const auto c = to_lower(core);
  return c == "haswell" || c == "zen";
}

// DYNAMIC_ARCH OpenBLAS picks its kernel table once, at load, from OPENBLAS_CORETYPE or cpuid;
// gotoblas_dynamic_quit + gotoblas_dynamic_init re-run that choice (safe while no BLAS call is in flight).
bool switch_blas_to_skylakex() {
  auto quit = reinterpret_cast<VoidFn>(dlsym(RTLD_DEFAULT, "gotoblas_dynamic_quit"));
  auto init = reinterpret_cast<VoidFn>(dlsym(RTLD_DEFAULT, "gotoblas_dynamic_init"));
  // Without the table, gotoblas_dynamic_init finds no kernels for the name and exits the process.
  if (quit == nullptr || init == nullptr || dlsym(RTLD_DEFAULT, "gotoblas_SKYLAKEX") == nullptr) return false;
  const char* user = std::getenv("OPENBLAS_CORETYPE");
  const std::string saved = user != nullptr ? user : "";
  setenv("OPENBLAS_CORETYPE", "SkylakeX", 1);
  quit();
  init();
  // Child processes (finerl grid's runs) make their own choice from the same variables.
  if (user != nullptr) {
    setenv("OPENBLAS_CORETYPE", saved.c_str(), 1);
  } else {
    unsetenv("OPENBLAS_CORETYPE");
  }
  return true;
}

std::optional<CpuKernelInfo>& last() {
  static std::optional<CpuKernelInfo> info;
  return info;
}

CpuKernelInfo probe() {
  CpuKernelInfo info;
  info.avx512 = cpu_has_avx512();
  info.blas_core_before = info.blas_core = blas_core_name();
  if (const char* a = std::getenv("ATEN_CPU_CAPABILITY")) info.aten = a;
  return info;
}

}  // namespace

std::string CpuKernelInfo::describe() const {
  std::string s =
      "CPU kernels " + mode + ": OpenBLAS " + (blas_core.empty() ? std::string("n/a") : blas_core);
  if (blas_core_before != blas_core) s += " (was " + blas_core_before + ")";
  s += ", ATEN_CPU_CAPABILITY " + (aten.empty() ? std::string("unset") : aten);
  if (!note.empty()) s += " [" + note + "]";
  return s;
}

CpuKernelInfo configure_cpu_kernels() {
  if (last()) return *last();
  CpuKernelInfo info = probe();
  const char* env = std::getenv("FINERL_CPU_KERNELS");
  info.mode = env != nullptr && *env != '\0' ? to_lower(env) : "default";
  if (info.mode != "default" && info.mode != "avx512")
    throw UsageError("FINERL_CPU_KERNELS = '" + std::string(env) +
                     "' is not allowed: must be default or avx512");
  const bool avx2_only = blas_runs_avx2(info.blas_core) || info.aten.empty();
  if (info.mode == "default") {
    if (info.avx512 && avx2_only)
      info.note = "AVX-512 kernels unused; FINERL_CPU_KERNELS=avx512 enables them";
  } else if (!info.avx512) {
    info.note = "the CPU has no AVX-512; nothing switched";
  } else {
    if (blas_runs_avx2(info.blas_core)) {
      if (switch_blas_to_skylakex()) info.blas_core = blas_core_name();
      if (to_lower(info.blas_core) != "skylakex") info.note = "OpenBLAS kept " + info.blas_core;
    }
    if (info.aten.empty()) {
      setenv("ATEN_CPU_CAPABILITY", "avx512", 0);
      info.aten = "avx512";
    }
  }
  last() = info;
  return info;
}

CpuKernelInfo current_cpu_kernels() {
  CpuKernelInfo info = last() ? *last() : probe();
  info.blas_core = blas_core_name();
  return info;
}

}  // namespace finerl::nn
