// A program around one generated policy header (finerl export --format header), compiled at test or bench time
// with the system compiler: -DPOLICY_HEADER='"path"' -DPOLICY_NS=<namespace> [-DPOLICY_AR1].
//   driver forward OBS OUT            observations (float32, n x kObsDim) -> forward() actions (n x kActDim)
//   driver behaviour OBS OUT SEED     the same through behaviour(), reset(SEED) once before the first
//   driver time ITERATIONS            ns per forward() call: the median of 15 batches of ITERATIONS calls
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include POLICY_HEADER

namespace P = POLICY_NS;

namespace {

std::vector<float> read_floats(const char* path) {
  std::vector<float> v;
  if (std::FILE* f = std::fopen(path, "rb")) {
    float x;
    while (std::fread(&x, sizeof x, 1, f) == 1) v.push_back(x);
    std::fclose(f);
  }
  return v;
}

int write_floats(const char* path, const std::vector<float>& v) {
  std::FILE* f = std::fopen(path, "wb");
  if (f == nullptr) return 1;
  const size_t n = std::fwrite(v.data(), sizeof(float), v.size(), f);
  std::fclose(f);
  return n == v.size() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return 2;
  const std::string mode = argv[1];
  if (mode == "time") {
    const long iters = std::atol(argv[2]);
    float obs[P::kObsDim], action[P::kActDim];
    for (int i = 0; i < P::kObsDim; ++i) obs[i] = 0.1f * static_cast<float>(i % 7) - 0.3f;
    std::vector<double> ns;
    float sink = 0.0f;
    for (int b = 0; b < 15; ++b) {
      const auto t0 = std::chrono::steady_clock::now();
      for (long k = 0; k < iters; ++k) {
        obs[k % P::kObsDim] += 1e-3f;  // a new input every call: nothing to hoist out of the loop
        P::forward(obs, action);
        sink += action[0];
      }
      const auto t1 = std::chrono::steady_clock::now();
      ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(iters));
    }
    std::sort(ns.begin(), ns.end());
    std::printf("%.1f ns per forward (median of 15 x %ld calls; min %.1f, max %.1f) [%g]\n", ns[7], iters,
                ns[0], ns[14], static_cast<double>(sink) * 0.0);
    return 0;
  }
  if (argc < 4 || (mode == "behaviour" && argc < 5)) return 2;
  const std::vector<float> obs = read_floats(argv[2]);
  const size_t n = obs.size() / P::kObsDim;
  std::vector<float> out(n * P::kActDim);
#ifdef POLICY_AR1
  P::NoiseState state;
  if (mode == "behaviour") P::reset(state, std::strtoull(argv[4], nullptr, 10));
#endif
  for (size_t k = 0; k < n; ++k) {
#ifdef POLICY_AR1
    if (mode == "behaviour") {
      P::behaviour(&obs[k * P::kObsDim], &out[k * P::kActDim], state);
      continue;
    }
#endif
    P::forward(&obs[k * P::kObsDim], &out[k * P::kActDim]);
  }
  return write_floats(argv[3], out);
}
