#include "finerl/nn/cpu_kernels.hpp"

#include <cblas.h>
#include <dlfcn.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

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

bool cpu_is_amd() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_is("amd");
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
// Re-runs it with OPENBLAS_CORETYPE = core, then restores the variable: child processes (finerl grid's runs)
// make their own choice from the same variables. False if this BLAS cannot switch.
bool select_blas_core(const std::string& core) {
  auto quit = reinterpret_cast<VoidFn>(dlsym(RTLD_DEFAULT, "gotoblas_dynamic_quit"));
  auto init = reinterpret_cast<VoidFn>(dlsym(RTLD_DEFAULT, "gotoblas_dynamic_init"));
  if (quit == nullptr || init == nullptr || core.empty()) return false;
  const char* user = std::getenv("OPENBLAS_CORETYPE");
  const std::string saved = user != nullptr ? user : "";
  setenv("OPENBLAS_CORETYPE", core.c_str(), 1);
  quit();
  init();
  if (user != nullptr) {
    setenv("OPENBLAS_CORETYPE", saved.c_str(), 1);
  } else {
    unsetenv("OPENBLAS_CORETYPE");
  }
  return true;
}

bool switch_blas_to_skylakex() {
  // Without the table, gotoblas_dynamic_init finds no kernels for the name and exits the process.
  if (dlsym(RTLD_DEFAULT, "gotoblas_SKYLAKEX") == nullptr) return false;
  return select_blas_core("SkylakeX");
}

// sgemm of the switched kernels against a double-precision loop: shapes that are not multiples of any blocking,
// all four transpose combinations, a GEMV. About 1 ms. Wrong kernels give O(1) errors; float rounding gives
// |error| / sqrt(k) of a few 1e-6 (docs/benchmarks.md, "CPU kernels").
bool sgemm_self_check() {
  struct Shape {
    int m, n, k;
  };
  const Shape shapes[] = {{67, 45, 259}, {1, 131, 97}, {33, 1, 65}, {256, 8, 17}};
  uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&state] {  // xorshift64*, uniform in [-1, 1)
    state ^= state >> 12;
    state ^= state << 25;
    state ^= state >> 27;
    return static_cast<float>(static_cast<double>((state * 0x2545F4914F6CDD1Dull) >> 11) * 0x1.0p-52 - 1.0);
  };
  for (const auto& sh : shapes)
    for (int ta = 0; ta < 2; ++ta)
      for (int tb = 0; tb < 2; ++tb) {
        std::vector<float> a(static_cast<size_t>(sh.m) * sh.k), b(static_cast<size_t>(sh.k) * sh.n),
            c(static_cast<size_t>(sh.m) * sh.n);
        for (auto& x : a) x = next();
        for (auto& x : b) x = next();
        const int lda = ta ? sh.m : sh.k, ldb = tb ? sh.k : sh.n;
        cblas_sgemm(CblasRowMajor, ta ? CblasTrans : CblasNoTrans, tb ? CblasTrans : CblasNoTrans, sh.m, sh.n,
                    sh.k, 1.0f, a.data(), lda, b.data(), ldb, 0.0f, c.data(), sh.n);
        for (int i = 0; i < sh.m; ++i)
          for (int j = 0; j < sh.n; ++j) {
            double ref = 0.0;
            for (int p = 0; p < sh.k; ++p) {
              const double x =
                  ta ? a[static_cast<size_t>(p) * sh.m + i] : a[static_cast<size_t>(i) * sh.k + p];
              const double y =
                  tb ? b[static_cast<size_t>(j) * sh.k + p] : b[static_cast<size_t>(p) * sh.n + j];
              ref += x * y;
            }
            if (!(std::fabs(ref - c[static_cast<size_t>(i) * sh.n + j]) <= 1e-4 * std::sqrt(double(sh.k))))
              return false;
          }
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
  info.mode = env != nullptr && *env != '\0' ? to_lower(env) : "auto";
  if (info.mode == "default") info.mode = "library";  // the name of "library" in earlier versions
  if (info.mode != "auto" && info.mode != "library" && info.mode != "avx512")
    throw UsageError("FINERL_CPU_KERNELS = '" + std::string(env) +
                     "' is not allowed: must be auto, library or avx512");
  const bool user_pinned_blas = std::getenv("OPENBLAS_CORETYPE") != nullptr;
  const bool avx2_only = blas_runs_avx2(info.blas_core) || info.aten.empty();
  bool switch_blas = false, switch_aten = false;
  if (info.mode == "library") {
    if (info.avx512 && avx2_only)
      info.note = "AVX-512 kernels unused; FINERL_CPU_KERNELS=avx512 enables them";
  } else if (!info.avx512) {
    if (info.mode == "avx512") info.note = "the CPU has no AVX-512; nothing switched";
  } else if (info.mode == "avx512") {
    switch_blas = switch_aten = true;
  } else if (!cpu_is_amd()) {  // auto: measured on AMD only (docs/benchmarks.md, "CPU kernels")
    if (avx2_only)
      info.note = "AVX-512 kernels unused on this non-AMD CPU; FINERL_CPU_KERNELS=avx512 enables them";
  } else {
    switch_aten = true;
    switch_blas = !user_pinned_blas;  // an explicit OPENBLAS_CORETYPE is someone's decision: auto keeps it
    if (user_pinned_blas && blas_runs_avx2(info.blas_core))
      info.note = "OPENBLAS_CORETYPE is set: OpenBLAS kept " + info.blas_core +
                  " (FINERL_CPU_KERNELS=avx512 overrides)";
  }
  if (switch_blas && blas_runs_avx2(info.blas_core)) {
    if (switch_blas_to_skylakex()) info.blas_core = blas_core_name();
    if (to_lower(info.blas_core) != "skylakex") {
      info.note = "OpenBLAS kept " + info.blas_core;
    } else if (!sgemm_self_check()) {
      select_blas_core(info.blas_core_before);  // back to the kernel set OpenBLAS chose at load
      info.blas_core = blas_core_name();
      info.note = "OpenBLAS's SkylakeX sgemm failed the self-check here: kept " + info.blas_core;
    }
  }
  if (switch_aten && info.aten.empty()) {
    setenv("ATEN_CPU_CAPABILITY", "avx512", 0);
    info.aten = "avx512";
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
