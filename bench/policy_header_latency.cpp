// Latency of the exported policy header's forward() (docs/deploy.md, docs/benchmarks.md): generates headers
// for random tanh actors of HalfCheetah's sizes (17 -> H -> H -> 6, with an observation normaliser and the
// action rescaling, as `finerl export --format header` writes them), compiles the timing driver
// (tests/policy/header_driver.cpp) against each with the system compiler and prints ns per call.
//   policy_header_latency [CXX_FLAGS...]     default flags: -O3 -march=native
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "finerl/algo/policy.hpp"
#include "finerl/algo/policy_export.hpp"

namespace {

finerl::PolicyDescription actor(int obs, int hidden, int act) {
  std::mt19937 gen(1);
  std::normal_distribution<float> n(0.0f, 1.0f);
  finerl::PolicyDescription p;
  p.algo = "acerac";
  p.env = "HalfCheetah";
  p.obs_dim = obs;
  p.act_dim = act;
  p.normalizer =
      finerl::PolicyNormalizer{std::vector<double>(obs, 0.1), std::vector<double>(obs, 2.0), 10.0, 1e-8};
  const std::vector<int> widths = {hidden, hidden, act};
  int in = obs;
  for (size_t l = 0; l < widths.size(); ++l) {
    finerl::PolicyLayer L;
    L.in = in;
    L.out = widths[l];
    for (int k = 0; k < L.in * L.out; ++k) L.weight.push_back(n(gen) / std::sqrt(static_cast<float>(in)));
    L.bias.assign(static_cast<size_t>(L.out), 0.01f);
    L.activation = l + 1 == widths.size() ? finerl::PolicyActivation::None : finerl::PolicyActivation::Tanh;
    p.layers.push_back(std::move(L));
    in = widths[l];
  }
  p.output = finerl::PolicyOutput::Clip;
  p.rescale = true;
  p.low.assign(static_cast<size_t>(act), -1.0f);
  p.high.assign(static_cast<size_t>(act), 1.0f);
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  std::string flags;
  for (int i = 1; i < argc; ++i) flags += std::string(" ") + argv[i];
  if (flags.empty()) flags = " -O3 -march=native";
  const auto dir = std::filesystem::temp_directory_path() / "finerl_policy_latency";
  std::filesystem::create_directories(dir);
  std::printf("compiler %s, flags%s\n", FINERL_CXX, flags.c_str());
  for (int hidden : {64, 256}) {
    const auto header = dir / ("p" + std::to_string(hidden) + ".hpp");
    std::ofstream(header) << finerl::policy_header(actor(17, hidden, 6), {});
    const auto bin = dir / ("driver" + std::to_string(hidden));
    const std::string compile = std::string(FINERL_CXX) + " -std=c++17" + flags + " -DPOLICY_HEADER='\"" +
                                header.string() + "\"' -DPOLICY_NS=finerl_policy " + FINERL_HEADER_DRIVER +
                                " -o " + bin.string();
    if (std::system(compile.c_str()) != 0) {
      std::fprintf(stderr, "compiling failed: %s\n", compile.c_str());
      return 1;
    }
    std::printf("17-%d-%d-6 tanh: ", hidden, hidden);
    std::fflush(stdout);
    if (std::system((bin.string() + " time " + (hidden == 64 ? "200000" : "20000")).c_str()) != 0) return 1;
  }
  std::filesystem::remove_all(dir);
  return 0;
}
