// Replay buffer benchmarks at HalfCheetah sizes (obs 17, act 6, behaviour 6 floats), 1000-step episodes.
//   push:           one env step into a full (wrapping) buffer
//   sample_windows: 256 windows of up to n = 20 steps (ACERAC / SusACER batch), uniform or flagged starts
//   sample_transitions: 256 single transitions (SAC / TD3 batch)
#include <benchmark/benchmark.h>

#include <vector>

#include "finerl/replay/replay_buffer.hpp"

namespace {

constexpr int kObs = 17, kAct = 6, kBeh = 6;

struct Filled {
  explicit Filled(int64_t capacity) : buf({capacity, kObs, kAct, kBeh}) {
    finerl::Rng rng(1);
    for (int64_t i = 0; i < capacity + capacity / 3; ++i) push(i, rng);
  }
  void push(int64_t i, finerl::Rng& rng) {
    obs[static_cast<size_t>(i % kObs)] =
        static_cast<float>(rng.uniform());  // cheap: time the buffer, not the Rng
    const bool end = i % 1000 == 999;
    buf.push({obs, act, 1.f, false, end, end ? std::span<const float>(obs) : std::span<const float>(), beh,
              i % 3 == 0});
  }
  std::vector<float> obs = std::vector<float>(kObs), act = std::vector<float>(kAct),
                     beh = std::vector<float>(kBeh);
  finerl::ReplayBuffer buf;
};

void BM_Push(benchmark::State& state) {
  Filled f(state.range(0));
  finerl::Rng rng(2);
  int64_t i = 0;
  for (auto _ : state) f.push(i++, rng);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Push)->Arg(1 << 16)->Arg(1 << 20);

void BM_SampleWindows(benchmark::State& state) {
  Filled f(state.range(0));
  finerl::Rng rng(3);
  finerl::WindowBatch w;
  const finerl::WindowRequest req{256, 20, {}, state.range(1) != 0};
  for (auto _ : state) {
    f.buf.sample_windows(req, rng, w);
    benchmark::DoNotOptimize(w.obs.data());
  }
  state.SetItemsProcessed(state.iterations() * 256);
}
BENCHMARK(BM_SampleWindows)
    ->Args({1 << 16, 0})
    ->Args({1 << 20, 0})
    ->Args({1 << 20, 1})
    ->Unit(benchmark::kMicrosecond);

void BM_SampleTransitions(benchmark::State& state) {
  Filled f(state.range(0));
  finerl::Rng rng(4);
  finerl::TransitionBatch t;
  for (auto _ : state) {
    f.buf.sample_transitions(256, rng, t);
    benchmark::DoNotOptimize(t.obs.data());
  }
  state.SetItemsProcessed(state.iterations() * 256);
}
BENCHMARK(BM_SampleTransitions)->Arg(1 << 20)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
