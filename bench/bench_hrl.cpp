// Goal-conditioned hierarchies (docs/benchmarks.md, "Hierarchies"): one SAC update of a hierarchy level at the
// presets' sizes (32-32 networks on Drawbridge's level shapes at batch 256 and 1024; 64-64-64 on UR5Reacher's at
// batch 1024), with the FLOPs that bound it, and env steps/s of whole HAC and HiTS runs on Drawbridge with
// their presets (acting on two levels, hindsight storage, one learning pass per episode). Threads:
// FINERL_THREADS (default 1 here: the small GEMMs gain nothing from a second BLAS thread).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "finerl/algo/presets.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/nn/allocator.hpp"
#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/threads.hpp"

using namespace finerl;

namespace {

EnvSpec level_spec(size_t obs, size_t act) {
  EnvSpec s;
  s.id = "level";
  s.observation = Box::uniform(obs, -1.0f, 1.0f);
  s.action = Box::uniform(act, -1.0f, 1.0f);
  s.dt = 1.0;
  s.max_episode_steps = 1000;
  return s;
}

// FLOPs of one SAC update with `depth` hidden layers of width h (multiply-add = 2), counted as for the flat
// SAC benchmark: actor forward x2 and backward, target critics forward, critics forward + backward, the actor
// loss's critic forward + backward to the inputs.
double level_update_flops(int64_t b, int64_t obs, int64_t act, int64_t h, int64_t depth) {
  const double fa = 2.0 * b * (obs * h + (depth - 1) * h * h + h * 2 * act);
  const double fq = 2.0 * b * ((obs + act) * h + (depth - 1) * h * h + h);
  return 4 * fa + 2 * fq + 2 * 3 * fq + 2 * 2 * fq;
}

// args: width, depth, batch, obs, act (level shapes: Drawbridge level 0 = [subgoal 3, partial obs 4] -> 1;
// Drawbridge top = [goal 1, obs 4] -> 3; UR5Reacher level 0 = [subgoal 6, partial obs 6] -> 3).
void BM_LevelUpdate(benchmark::State& st) {
  const int64_t h = st.range(0), depth = st.range(1), batch = st.range(2), obs = st.range(3),
                act = st.range(4);
  const auto spec = level_spec(static_cast<size_t>(obs), static_cast<size_t>(act));
  Config c;
  c.set_list("sac.hidden", std::vector<std::string>(static_cast<size_t>(depth), std::to_string(h)));
  c.set("sac.buffer_size", "50000");
  c.set("sac.batch_size", std::to_string(batch));
  c.set("sac.negative_critic", "true");
  c.set("sac.auto_alpha", "false");
  auto agent = make_agent("sac", AgentContext{spec, c, 0});
  Rng rng(1);
  std::vector<float> o(static_cast<size_t>(obs)), o2(o.size()), a(static_cast<size_t>(act));
  for (int t = 0; t < 50000; ++t) {  // relabelled transitions: each with its own next observation
    for (auto& x : o) x = static_cast<float>(rng.uniform(-1, 1));
    for (auto& x : o2) x = static_cast<float>(rng.uniform(-1, 1));
    for (auto& x : a) x = static_cast<float>(rng.uniform(-1, 1));
    const bool done = rng.bernoulli(0.1);
    agent->observe(Transition{o, a, done ? 0.0 : -1.0, done, !done, o2});
  }
  for (int i = 0; i < 20; ++i) agent->update();
  for (auto _ : st) benchmark::DoNotOptimize(agent->update());
  const double flops = level_update_flops(batch, obs, act, h, depth);
  st.counters["MFLOP"] = flops / 1e6;
  st.counters["GFLOP/s"] = benchmark::Counter(flops, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LevelUpdate)
    ->Args({32, 2, 256, 7, 1})
    ->Args({32, 2, 1024, 7, 1})
    ->Args({32, 2, 1024, 5, 3})
    ->Args({64, 3, 1024, 12, 3})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

// A whole run's inner loop (act, env step, observe, learning after every episode) for `steps` env steps with
// the task preset (`task`: the preset's name, which make_env accepts too); reports env steps/s.
void BM_HierarchyRun(benchmark::State& st, const std::string& algo, const std::string& task) {
  const int64_t steps = 20000;
  Config c = preset_config(algo + "/" + task, task, 1);
  c.set("train.steps", "500000");
  EnvOptions eo;
  eo.goal_view = GoalView::Hierarchy;
  auto env = make_env(task, eo);
  auto agent = make_agent(algo, AgentContext{env->spec(), c, 0});
  std::vector<float> obs(env->spec().observation.dim()), next(obs.size()), action(env->spec().action.dim());
  Rng seeds(3);
  for (auto _ : st) {
    const auto t0 = std::chrono::steady_clock::now();
    int64_t t = 0;
    while (t < steps) {
      auto first = env->reset(seeds.next_u64());
      std::copy(first.begin(), first.end(), obs.begin());
      agent->on_episode_start();
      while (true) {
        agent->act(obs, true, action);
        const StepResult r = env->step(action);
        std::copy(r.obs.begin(), r.obs.end(), next.begin());
        agent->observe(Transition{obs, action, r.reward, r.terminated, r.truncated, next});
        agent->update();
        ++t;
        if (r.terminated || r.truncated || agent->ended_episode()) break;
        std::swap(obs, next);
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    st.counters["env_steps_per_s"] = static_cast<double>(t) / s;
  }
}
BENCHMARK_CAPTURE(BM_HierarchyRun, hac_drawbridge, std::string("hac"), std::string("drawbridge"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_HierarchyRun, hits_drawbridge, std::string("hits"), std::string("drawbridge"))
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  const auto kernels = nn::configure_cpu_kernels();
  std::printf("kernels: %s\n", kernels.describe().c_str());
  const char* t = std::getenv("FINERL_THREADS");
  const auto info = nn::configure_threads(t != nullptr ? std::atoi(t) : 1);
  nn::configure_allocator();
  std::printf("threads: %s\n", info.describe().c_str());
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
