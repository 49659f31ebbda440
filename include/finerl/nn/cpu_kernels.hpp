#pragma once
// AVX-512 kernels for LibTorch and OpenBLAS (docs/benchmarks.md "CPU kernels", docs/usage.md).
//
// Debian 12's LibTorch 1.13 and OpenBLAS 0.3.21 leave AVX-512 unused on some CPUs: LibTorch keeps its AVX-512
// kernels opt-in (pytorch#80252: some Intel parts downclock under AVX-512), and OpenBLAS falls back to its AVX2
// "Haswell" kernels on CPUs newer than its tables (the project's AMD EPYC, Zen 5), or is told to use them
// through OPENBLAS_CORETYPE by machines where older OpenBLAS builds misbehave. FINERL_CPU_KERNELS chooses:
//   auto (unset): on an AMD CPU with AVX-512 (measured: every update 1.5-1.8x faster, no wrong sgemm entry),
//                 LibTorch's AVX-512 kernels, and OpenBLAS's SkylakeX kernels unless OPENBLAS_CORETYPE is set
//                 (someone's explicit choice) or a start-up sgemm self-check fails; elsewhere nothing;
//   avx512:       both switched on any CPU with AVX-512 (overrides OPENBLAS_CORETYPE; self-checked);
//   library:      both libraries as shipped ("default" is the same, its name in earlier versions).
//
// Numbers stay deterministic under one setting but differ in the last bits between settings (other vector widths
// and GEMM blockings): a run resumed under another setting is not bit-identical to an uninterrupted one. Each
// `finerl train` session logs its setting in log.txt.
#include <string>

namespace finerl::nn {

struct CpuKernelInfo {
  std::string mode = "library";  // FINERL_CPU_KERNELS: "auto", "library" or "avx512"
  bool avx512 = false;           // the CPU has AVX-512 F, BW, DQ and VL
  std::string blas_core_before;  // OpenBLAS kernel set chosen at load ("" if the BLAS is not OpenBLAS)
  std::string blas_core;         // the kernel set in use after the call
  std::string aten;              // ATEN_CPU_CAPABILITY as the call leaves it ("" = LibTorch's default, AVX2)
  std::string note;              // a hint (faster kernels available) or why a requested switch was not made
  std::string describe() const;
};

// Reads FINERL_CPU_KERNELS (auto when unset, library, avx512; see above) and switches: OpenBLAS from its
// Haswell/Zen kernels to SkylakeX (kept only if the sgemm self-check passes), ATEN_CPU_CAPABILITY=avx512 unless
// the user set it. Call first in main, before any BLAS call or tensor operation: LibTorch reads
// ATEN_CPU_CAPABILITY at its first kernel dispatch. Throws UsageError for another value. Not thread-safe;
// later calls return the first result.
CpuKernelInfo configure_cpu_kernels();

// What configure_cpu_kernels() did (the defaults if it was never called), with OpenBLAS's kernel set now.
CpuKernelInfo current_cpu_kernels();

}  // namespace finerl::nn
