// Baseline speed (docs/benchmarks-baselines.md): SAC update at batch 256 with 256-256 networks (obs 27, act
// 8, the shapes of the reference measurement) next to the sgemm rate that bounds it, batch-1 acting,
// TD3/PPO/CDAU updates, end-to-end SAC steps/s on Pendulum and HalfCheetah, and the wall time of SAC on
// Pendulum for 10k steps with 64-64 networks. Threads: FINERL_THREADS (default 2) via nn::configure_threads
// (torch 1 intra-op, BLAS = threads).
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "finerl/algo/registry.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/nn/allocator.hpp"
#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/threads.hpp"

using namespace finerl;

namespace {

EnvSpec synthetic_spec(size_t obs, size_t act) {
  EnvSpec s;
  s.id = "synthetic";
  s.observation = Box::uniform(obs, -10.0f, 10.0f);
  s.action = Box::uniform(act, -1.0f, 1.0f);
  s.dt = 0.05;
  s.max_episode_steps = 1000;
  return s;
}

// Fills an agent's replay with random transitions of the spec's shapes (episodes of 1000 steps).
void fill(Agent& agent, const EnvSpec& spec, int64_t n) {
  Rng rng(1);
  std::vector<float> o(spec.observation.dim()), o2(o.size()), a(spec.action.dim());
  for (auto& x : o) x = static_cast<float>(rng.normal());
  for (int64_t t = 0; t < n; ++t) {
    for (auto& x : o2) x = static_cast<float>(rng.normal());
    for (auto& x : a) x = static_cast<float>(rng.uniform(-1, 1));
    const bool end = (t + 1) % 1000 == 0;
    agent.observe(Transition{o, a, rng.normal(), false, end, o2});
    std::swap(o, o2);
  }
}

// FLOPs of one SAC update (multiply-add = 2): actor fwd (grad) + actor fwd (next, no grad) + actor bwd (2x
// fwd); target critics fwd (2 nets); critics fwd + bwd (2 nets; bwd = 2x fwd); actor-loss critics fwd (2
// nets) + bwd through the critics' inputs only (1x fwd, first layer excluded: approximated as 1x).
double sac_update_flops(int64_t b, int64_t obs, int64_t act, int64_t h) {
  const double fa = 2.0 * b * (obs * h + h * h + h * 2 * act);
  const double fq = 2.0 * b * ((obs + act) * h + h * h + h);
  return 4 * fa + 2 * fq + 2 * 3 * fq + 2 * 2 * fq;
}

void BM_SacUpdate(benchmark::State& st) {
  const int64_t h = st.range(0);
  const auto spec = synthetic_spec(27, 8);
  Config c;
  c.set_list("sac.hidden", {std::to_string(h), std::to_string(h)});
  c.set("sac.buffer_size", "20000");
  c.set("sac.batch_size", "256");
  auto agent = make_agent("sac", AgentContext{spec, c, 0});
  fill(*agent, spec, 20000);
  for (int i = 0; i < 20; ++i) agent->update();  // warm-up (allocator, Adam state)
  for (auto _ : st) benchmark::DoNotOptimize(agent->update());
  const double flops = sac_update_flops(256, 27, 8, h);
  st.counters["MFLOP"] = flops / 1e6;
  st.counters["GFLOP/s"] = benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SacUpdate)->Arg(256)->Arg(64)->Arg(32)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_UpdateOther(benchmark::State& st, const std::string& algo) {
  const auto spec = synthetic_spec(27, 8);
  Config c;
  c.set(algo + ".buffer_size", "20000");
  auto agent = make_agent(algo, AgentContext{spec, c, 0});
  fill(*agent, spec, 20000);
  for (int i = 0; i < 10; ++i) agent->update();
  for (auto _ : st) benchmark::DoNotOptimize(agent->update());
}
BENCHMARK_CAPTURE(BM_UpdateOther, td3, std::string("td3"))->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_UpdateOther, cdau, std::string("cdau"))->Unit(benchmark::kMillisecond)->MinTime(1.0);

// One PPO iteration (2048 steps, 10 epochs x 32 minibatches of 64, 64-64 nets) on a synthetic rollout.
void BM_PpoIteration(benchmark::State& st) {
  const auto spec = synthetic_spec(27, 8);
  Config c;
  c.set("ppo.target_kl", "0");  // always all epochs
  auto agent = make_agent("ppo", AgentContext{spec, c, 0});
  for (auto _ : st) {
    st.PauseTiming();
    fill(*agent, spec, 2048);
    st.ResumeTiming();
    benchmark::DoNotOptimize(agent->update());
  }
}
BENCHMARK(BM_PpoIteration)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SacActBatch1(benchmark::State& st) {
  const auto spec = synthetic_spec(27, 8);
  Config c;
  c.set("sac.buffer_size", "1000");
  c.set("sac.learning_starts", "0");
  c.set_list("sac.hidden", {std::to_string(st.range(0)), std::to_string(st.range(0))});
  auto agent = make_agent("sac", AgentContext{spec, c, 0});
  fill(*agent, spec, 300);
  agent->update();  // past the uniform warm-up: act() runs the network
  std::vector<float> o(27, 0.1f), a(8);
  for (auto _ : st) {
    agent->act(o, st.range(1) != 0, a);
    benchmark::DoNotOptimize(a.data());
  }
}
// Batch-1 acting after the first update (the network runs): {hidden width, explore}.
BENCHMARK(BM_SacActBatch1)->Args({256, 1})->Args({256, 0})->Args({64, 1})->Unit(benchmark::kMicrosecond);

void BM_Sgemm(benchmark::State& st) {
  const int64_t m = st.range(0), k = 256, n = 256;
  auto a = torch::randn({m, k}), b = torch::randn({k, n}), out = torch::empty({m, n});
  for (auto _ : st) {
    torch::mm_out(out, a, b);
    benchmark::DoNotOptimize(out.data_ptr<float>());
  }
  st.counters["GFLOP/s"] = benchmark::Counter(2.0 * m * k * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Sgemm)->Arg(256)->Arg(1024)->Unit(benchmark::kMicrosecond);

// End to end: act -> env.step -> observe -> update every step (the Trainer's loop without evaluation).
void run_env(Env& env, Agent& agent, int64_t steps) {
  const auto sch = agent.schedule();
  std::vector<float> obs(env.spec().observation.dim()), next(obs.size()), act(env.spec().action.dim());
  bool in_ep = false;
  Rng seeds(3);
  for (int64_t t = 1; t <= steps; ++t) {
    if (!in_ep) {
      const auto o = env.reset(seeds.next_u64());
      std::copy(o.begin(), o.end(), obs.begin());
      agent.on_episode_start();
      in_ep = true;
    }
    agent.act(obs, true, act);
    const auto r = env.step(act);
    std::copy(r.obs.begin(), r.obs.end(), next.begin());
    agent.observe(Transition{obs, act, r.reward, r.terminated, r.truncated, next});
    if (r.terminated || r.truncated)
      in_ep = false;
    else
      std::swap(obs, next);
    if (t >= sch.learning_starts && t % sch.update_every == 0)
      for (int64_t u = 0; u < sch.updates_per_call; ++u) agent.update();
  }
}

void BM_SacEndToEnd(benchmark::State& st, const std::string& env_name) {
  std::unique_ptr<Env> env;
  try {
    env = make_env(env_name);
  } catch (const std::exception& e) {
    st.SkipWithError(e.what());
    return;
  }
  Config c;
  c.set("sac.learning_starts", "100");
  c.set("sac.buffer_size", "100000");
  auto agent = make_agent("sac", AgentContext{env->spec(), c, 0});
  run_env(*env, *agent, 200);  // past learning start
  const int64_t chunk = 500;
  for (auto _ : st) run_env(*env, *agent, chunk);
  st.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(chunk), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_SacEndToEnd, Pendulum, std::string("Pendulum"))->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_SacEndToEnd, HalfCheetah, std::string("HalfCheetah"))
    ->Unit(benchmark::kSecond)
    ->Iterations(3);

// SAC on Pendulum, 10k steps, with RLtools' example settings (64-64 networks, batch 100, learning start 100,
// buffer 10k, lr 1e-3, Adam eps 1e-7, initial alpha 0.5; docs/benchmarks-rltools.md); includes agent
// construction, excludes process start.
void BM_SacPendulum10k64(benchmark::State& st) {
  for (auto _ : st) {
    auto env = make_env("Pendulum");
    Config c;
    c.set_list("sac.hidden", {"64", "64"});
    c.set("sac.learning_starts", "100");
    c.set("sac.buffer_size", "10000");
    c.set("sac.batch_size", "100");
    c.set("sac.lr", "1e-3");
    c.set("sac.adam_eps", "1e-7");
    c.set("sac.alpha", "0.5");
    auto agent = make_agent("sac", AgentContext{env->spec(), c, 0});
    run_env(*env, *agent, 10000);
  }
}
BENCHMARK(BM_SacPendulum10k64)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  const auto kernels = nn::configure_cpu_kernels();  // as the CLI does (A/B: FINERL_CPU_KERNELS=avx512)
  std::printf("kernels: %s\n", kernels.describe().c_str());
  const char* t = std::getenv("FINERL_THREADS");
  const auto info = nn::configure_threads(t ? std::atoi(t) : 2);
  if (std::getenv("FINERL_BENCH_GLIBC_MALLOC") == nullptr) nn::configure_allocator();  // A/B of the allocator
  std::printf("threads: %s\n", info.describe().c_str());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
