// ACER-family benchmarks (docs/benchmarks-acer.md): one update of each agent at window length n = 2, 6, 20
// with 256-256 networks and batch 256 on HalfCheetah-sized data (obs 17, action 6), and end-to-end env
// steps/s on Pendulum and HalfCheetah (acting + storing + one update per step). FINERL_THREADS sets the BLAS
// threads (default: all cores); FINERL_BENCH_GLIBC_MALLOC=1 skips nn::configure_allocator (A/B);
// FINERL_CPU_KERNELS=avx512 switches to the AVX-512 kernels (A/B of nn::configure_cpu_kernels). BM_Width runs
// ACERAC's update at n = 2 and 20 with 32-32, 64-64 and 256-256 networks and BM_Act one batch-1 acting step
// (docs/benchmarks-profile.md); their names match neither the Update nor the EnvSteps filter.
//   ./build/bench/bench_acer --benchmark_filter=Update
//   FINERL_THREADS=1 ./build/bench/bench_acer --benchmark_filter='BM_Width|BM_Act'
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "finerl/algo/registry.hpp"
#include "finerl/core/config.hpp"
#include "finerl/env/env.hpp"
#include "finerl/nn/allocator.hpp"
#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/threads.hpp"

namespace {

// FINERL_THREADS (default 0 = all cores): BLAS threads; torch intra-op is always 1 (nn/threads.hpp).
int bench_threads() {
  const char* t = std::getenv("FINERL_THREADS");
  return t ? std::atoi(t) : 0;
}

using namespace finerl;

std::unique_ptr<Agent> make(const std::string& algo, const EnvSpec& spec, const Config& cfg) {
  for (auto& e : acer_family_agents())
    if (e.name == algo) return e.make(AgentContext{spec, cfg, 1});
  return nullptr;
}

// hidden > 0: actor and critic hidden layers hidden-hidden (`<algo>.actor_hidden`, `<algo>.critic_hidden`);
// 0 keeps the agent's default (256-256).
Config config_for(const std::string& algo, int n, int64_t hidden = 0) {
  Config c;
  if (hidden > 0) {
    const auto h = std::to_string(hidden);
    c.set_list(algo + ".actor_hidden", {h, h});
    c.set_list(algo + ".critic_hidden", {h, h});
  }
  c.set(algo + ".memory_size", "50000");
  c.set(algo + ".learning_starts", "0");
  if (algo == "acer")  // mean trajectory length 1 + 1/(1 - lambda) = n
    c.set("acer.lambda", std::to_string(n <= 2 ? 0.0 : 1.0 - 1.0 / (n - 1)));
  else
    c.set(algo + ".n", std::to_string(n));
  return c;
}

void fill(Agent& agent, const EnvSpec& spec, int steps) {
  Rng rng(5);
  std::vector<float> obs(spec.observation.dim()), next(obs.size()), act(spec.action.dim());
  for (auto& x : obs) x = static_cast<float>(rng.normal());
  agent.on_episode_start();
  for (int t = 0; t < steps; ++t) {
    agent.act(obs, true, act);
    for (auto& x : next) x = static_cast<float>(rng.normal());
    const bool end = (t + 1) % 1000 == 0;
    agent.observe(Transition{obs, act, rng.normal(), false, end, next});
    obs = next;
    if (end) agent.on_episode_start();
  }
}

EnvSpec synthetic_spec() {
  EnvSpec spec;
  spec.id = "synthetic";
  spec.observation = Box::uniform(17, -10.0f, 10.0f);
  spec.action = Box::uniform(6, -1.0f, 1.0f);
  spec.dt = 0.0165;
  return spec;
}

void BM_Update(benchmark::State& state, const std::string& algo) {
  nn::configure_threads(bench_threads());
  if (std::getenv("FINERL_BENCH_GLIBC_MALLOC") == nullptr) nn::configure_allocator();  // A/B of the allocator
  const auto spec = synthetic_spec();
  const int n = static_cast<int>(state.range(0));
  auto agent = make(algo, spec, config_for(algo, n));
  fill(*agent, spec, 20000);
  for (auto _ : state) benchmark::DoNotOptimize(agent->update());
  state.counters["n"] = n;
}

// FLOPs of one ACERAC update's GEMMs (multiply-add = 2; B windows of n steps, obs 17, act 6, hidden h-h), as
// acerac_gradients runs them on the engine: the actor forward on the B previous states (no backward) and on the
// B (n + 1) window states, whose backward takes the weight gradients of every layer and the input gradients of
// every layer but the first; the critic W(u, s) forward on B rows twice ([s_j, u_{j-1}], [s_{j+L}, u_{j+L-1}]),
// the first pass's backward with weight gradients (input gradients but the first layer's), the second's with
// input gradients only, down to u.
double acerac_update_flops(int64_t b, int64_t n, int64_t obs, int64_t act, int64_t h) {
  const double rows = static_cast<double>(b * (n + 1));
  const double fa = 2.0 * (obs * h + h * h + h * act);        // actor forward, per row
  const double da = 2.0 * (h * h + h * act);                  // actor input gradients past the first layer
  const double fw = 2.0 * ((obs + act) * h + h * h + h * 1);  // critic forward, per row
  const double dw = 2.0 * (h * h + h * 1);
  return fa * (2 * rows + b) + da * rows + fw * 4 * b + dw * b;
}

// ACERAC's update at window n = range(0) with range(1)-range(1) networks (batch 256, the data of BM_Update).
void BM_Width(benchmark::State& state, const std::string& algo) {
  nn::configure_threads(bench_threads());
  nn::configure_allocator();
  const auto spec = synthetic_spec();
  const int n = static_cast<int>(state.range(0));
  const int64_t h = state.range(1);
  auto agent = make(algo, spec, config_for(algo, n, h));
  fill(*agent, spec, 20000);
  for (int i = 0; i < 10; ++i) agent->update();  // warm-up (allocator, Adam state)
  for (auto _ : state) benchmark::DoNotOptimize(agent->update());
  const double flops = acerac_update_flops(256, n, 17, 6, h);
  state.counters["MFLOP"] = flops / 1e6;
  state.counters["GFLOP/s"] = benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
}

// One batch-1 acting step (actor forward under InferenceMode + the exploration noise) after a first update,
// {hidden width, explore}.
void BM_Act(benchmark::State& state, const std::string& algo) {
  nn::configure_threads(bench_threads());
  nn::configure_allocator();
  const auto spec = synthetic_spec();
  auto agent = make(algo, spec, config_for(algo, 2, state.range(0)));
  fill(*agent, spec, 1000);
  agent->update();
  std::vector<float> obs(spec.observation.dim(), 0.1f), act(spec.action.dim());
  for (auto _ : state) {
    agent->act(obs, state.range(1) != 0, act);
    benchmark::DoNotOptimize(act.data());
  }
}

// Acting + storing + one update per env step, the agent's defaults (the papers' 256-256 networks).
void BM_EnvSteps(benchmark::State& state, const std::string& algo, const std::string& env_name) {
  nn::configure_threads(bench_threads());
  if (std::getenv("FINERL_BENCH_GLIBC_MALLOC") == nullptr) nn::configure_allocator();  // A/B of the allocator
  auto env = make_env(env_name);
  Config cfg;
  cfg.set(algo + ".memory_size", "100000");
  cfg.set(algo + ".learning_starts", "0");
  auto agent = make(algo, env->spec(), cfg);
  std::vector<float> obs, act(env->spec().action.dim());
  uint64_t ep = 0;
  bool reset = true;
  int64_t steps = 0;
  for (auto _ : state) {
    if (reset) {
      auto o = env->reset(ep++);
      obs.assign(o.begin(), o.end());
      agent->on_episode_start();
    }
    agent->act(obs, true, act);
    const auto r = env->step(act);
    agent->observe(Transition{obs, act, r.reward, r.terminated, r.truncated, r.obs});
    obs.assign(r.obs.begin(), r.obs.end());
    reset = r.terminated || r.truncated;
    if (++steps > 64) agent->update();  // one update per env step once a few steps are stored
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

}  // namespace

#define ACER_BENCH(name, algo)                                                                               \
  BENCHMARK_CAPTURE(BM_Update, name, std::string(algo))                                                      \
      ->Arg(2)                                                                                               \
      ->Arg(6)                                                                                               \
      ->Arg(20)                                                                                              \
      ->Unit(benchmark::kMillisecond);                                                                       \
  BENCHMARK_CAPTURE(BM_EnvSteps, name##_Pendulum, std::string(algo), std::string("Pendulum"))->MinTime(3.0); \
  BENCHMARK_CAPTURE(BM_EnvSteps, name##_HalfCheetah, std::string(algo), std::string("HalfCheetah"))          \
      ->MinTime(3.0)

ACER_BENCH(acer, "acer");
ACER_BENCH(acer_n, "acer-n");
ACER_BENCH(acerac, "acerac");
ACER_BENCH(acerac2020, "acerac2020");
ACER_BENCH(susacer, "susacer");

BENCHMARK_CAPTURE(BM_Width, acerac, std::string("acerac"))
    ->ArgsProduct({{2, 20}, {32, 64, 256}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Act, acerac, std::string("acerac"))
    ->Args({256, 1})
    ->Args({256, 0})
    ->Args({64, 1})
    ->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  const auto kernels = finerl::nn::configure_cpu_kernels();  // as the CLI does, before any BLAS call
  std::printf("kernels: %s\n", kernels.describe().c_str());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
