// BLAS kernels (docs/benchmarks.md "CPU kernels"): is the kernel set this process runs correct and how fast is it?
// First a correctness sweep (sgemm in all four transpose combinations over the MLP shapes of training and 200
// random sizes, against a double-precision loop; exits 1 on a wrong entry), then sgemm timings at the shapes of
// a 256-256 MLP on a batch of 8000 states (ACER at d = 3) and of one acting step.
//   ./build/bench/bench_blas                               # the libraries' own kernels
//   FINERL_CPU_KERNELS=avx512 ./build/bench/bench_blas     # what finerl's opt-in switch selects
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/threads.hpp"

namespace {

// CBLAS row-major sgemm, resolved at run time like the rest of finerl's BLAS controls.
enum { kRowMajor = 101, kNoTrans = 111, kTrans = 112 };
using SgemmFn = void (*)(int, int, int, int, int, int, float, const float*, int, const float*, int, float,
                         float*, int);
SgemmFn sgemm() {
  static auto f = reinterpret_cast<SgemmFn>(dlsym(RTLD_DEFAULT, "cblas_sgemm"));
  return f;
}

void gemm(bool ta, bool tb, int m, int n, int k, const float* a, const float* b, float* c) {
  sgemm()(kRowMajor, ta ? kTrans : kNoTrans, tb ? kTrans : kNoTrans, m, n, k, 1.0f, a, ta ? m : k, b,
          tb ? k : n, 0.0f, c, n);
}

// Returns the number of wrong entries; prints the worst error relative to sqrt(k).
int correctness_sweep() {
  std::mt19937_64 gen(1);
  std::normal_distribution<float> normal;
  std::uniform_int_distribution<int> size(1, 300);
  std::vector<std::array<int, 3>> shapes = {{8000, 17, 256}, {8000, 256, 256}, {8000, 256, 6},
                                            {8000, 256, 1},  {256, 8000, 256}, {17, 8000, 256},
                                            {1, 17, 256},    {1, 256, 6}};
  for (int i = 0; i < 200; ++i) shapes.push_back({size(gen), size(gen), size(gen)});
  int bad = 0, count = 0;
  double worst = 0.0;
  for (const auto& [m, k, n] : shapes)
    for (int t = 0; t < 4; ++t) {
      const bool ta = (t & 1) != 0, tb = (t & 2) != 0;
      std::vector<float> a(static_cast<size_t>(m) * k), b(static_cast<size_t>(k) * n),
          c(static_cast<size_t>(m) * n);
      for (auto& x : a) x = normal(gen);
      for (auto& x : b) x = normal(gen);
      gemm(ta, tb, m, n, k, a.data(), b.data(), c.data());
      const int stride = m * n > 20000 ? 97 : 1;  // every entry of small products, a sample of large ones
      for (int idx = 0; idx < m * n; idx += stride) {
        const int i = idx / n, j = idx % n;
        double ref = 0.0;
        for (int l = 0; l < k; ++l)
          ref += static_cast<double>(ta ? a[static_cast<size_t>(l) * m + i]
                                        : a[static_cast<size_t>(i) * k + l]) *
                 (tb ? b[static_cast<size_t>(j) * k + l] : b[static_cast<size_t>(l) * n + j]);
        const double err = std::abs(ref - c[idx]) / std::sqrt(static_cast<double>(k));
        if (!(err <= 1e-4)) ++bad;  // fp32 rounding is ~1e-6 here; NaN counts as wrong
        if (!(err <= worst)) worst = err;
      }
      ++count;
    }
  std::printf("correctness: %d sgemm calls, %d wrong entries, worst |error| / sqrt(k) = %.2e\n", count, bad,
              worst);
  return bad;
}

void BM_Sgemm(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1)),
            n = static_cast<int>(state.range(2));
  std::vector<float> a(static_cast<size_t>(m) * k, 0.5f), b(static_cast<size_t>(k) * n, 0.25f),
      c(static_cast<size_t>(m) * n);
  for (auto _ : state) {
    gemm(false, true, m, n, k, a.data(), b.data(), c.data());  // x W^T, as torch's Linear
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(
      2.0 * m * n * k, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_Sgemm)->Args({8000, 17, 256})->Args({8000, 256, 256})->Args({8000, 256, 6})->Args({1, 256, 256});

}  // namespace

int main(int argc, char** argv) {
  const auto kernels = finerl::nn::configure_cpu_kernels();
  const char* t = std::getenv("FINERL_THREADS");
  finerl::nn::configure_threads(t ? std::atoi(t) : 1);
  std::printf("%s\n", kernels.describe().c_str());
  if (sgemm() == nullptr) {
    std::printf("the BLAS exports no cblas_sgemm\n");
    return 1;
  }
  if (correctness_sweep() != 0) return 1;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
