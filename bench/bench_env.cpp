// Env step throughput of the MuJoCo tasks with random actions, against a bare mj_step loop on the same model,
// and of the goal tasks (directly and through make_env) (docs/benchmarks-env.md). Torch-free: links finerl_env
// only.
//
// Both loops run 1000-step segments from the env's reset state with the same table of uniform random actions
// in the native box and ignore termination (the bare env keeps simulating), so they visit the same kind of
// states (contacts dominate mj_step's cost). The ratio env / bare is the cost of the env layer: action check
// and clip, observation, reward terms, blow-up checks.
#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/env/goal/tasks.hpp"
#include "finerl/env/mujoco/robots.hpp"

namespace {

using finerl::EnvOptions;
using finerl::MujocoEnv;

constexpr int kSegment = 1000;

std::unique_ptr<MujocoEnv> make_task(int task, int d) {
  const EnvOptions o{.time_divisor = d};
  switch (task) {
    case 0:
      return finerl::make_ant(o);
    case 1:
      return finerl::make_half_cheetah(o);
    case 2:
      return finerl::make_hopper(o);
    default:
      return finerl::make_walker2d(o);
  }
}

const char* task_name(int task) {
  static const char* names[] = {"Ant", "HalfCheetah", "Hopper", "Walker2d"};
  return names[task];
}

std::vector<std::vector<float>> action_table(size_t dim) {
  finerl::Rng rng(2024);
  std::vector<std::vector<float>> t(kSegment, std::vector<float>(dim));
  for (auto& a : t)
    for (auto& x : a) x = static_cast<float>(rng.uniform(-1.0, 1.0));
  return t;
}

void BM_EnvStep(benchmark::State& state) {
  const int task = static_cast<int>(state.range(0)), d = static_cast<int>(state.range(1));
  auto env = make_task(task, d);
  const auto actions = action_table(env->spec().action.dim());
  uint64_t seed = 0;
  int k = 0;
  for (auto _ : state) {
    if (k == 0) env->reset(seed++);
    benchmark::DoNotOptimize(env->step(actions[k]).reward);
    k = (k + 1) % kSegment;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(task_name(task)) + " d=" + std::to_string(d));
}

void BM_BareMjStep(benchmark::State& state) {
  const int task = static_cast<int>(state.range(0)), d = static_cast<int>(state.range(1));
  auto env = make_task(task, d);
  mjModel* m = mj_copyModel(nullptr, env->model());  // same model, timestep / d included
  mjData* data = mj_makeData(m);
  const auto actions = action_table(env->spec().action.dim());
  const int frame_skip = env->frame_skip();
  uint64_t seed = 0;
  int k = 0;
  for (auto _ : state) {
    if (k == 0) {  // the env's reset state (reset noise included)
      env->reset(seed++);
      mj_resetData(m, data);
      std::copy(env->data()->qpos, env->data()->qpos + m->nq, data->qpos);
      std::copy(env->data()->qvel, env->data()->qvel + m->nv, data->qvel);
    }
    for (int i = 0; i < m->nu; ++i) data->ctrl[i] = actions[k][i];
    for (int s = 0; s < frame_skip; ++s) mj_step(m, data);
    benchmark::DoNotOptimize(data->qpos[0]);
    k = (k + 1) % kSegment;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(task_name(task)) + " d=" + std::to_string(d));
  mj_deleteData(data);
  mj_deleteModel(m);
}

// Through make_env: TimeLimit + RescaleAction wrappers, resetting at episode ends (what a trainer sees).
void BM_MakeEnvStep(benchmark::State& state) {
  const int task = static_cast<int>(state.range(0));
  auto env = finerl::make_env(task_name(task));
  const auto actions = action_table(env->spec().action.dim());
  uint64_t seed = 0;
  int k = 0;
  bool done = true;
  for (auto _ : state) {
    if (done) env->reset(seed++);
    const auto r = env->step(actions[k]);
    done = r.terminated || r.truncated;
    k = (k + 1) % kSegment;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(task_name(task));
}

void BM_Render(benchmark::State& state) {
  const int task = static_cast<int>(state.range(0));
  const int w = static_cast<int>(state.range(1)), h = static_cast<int>(state.range(2));
  auto env = make_task(task, 1);
  env->reset(0);
  finerl::Frame f;
  if (!env->render(w, h, f)) {  // the first frame compiles the shaders: not timed
    state.SkipWithError("rendering unavailable");
    return;
  }
  for (auto _ : state) {
    env->render(w, h, f);
    benchmark::DoNotOptimize(f.rgb.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(task_name(task)) + " " + std::to_string(w) + "x" + std::to_string(h));
}

// Steps `sim` (a GoalTask or an Env: both have reset(seed) and step(action) returning terminated/truncated) with
// the fixed action table, resetting at its own episode ends.
template <class Sim>
void step_goal_task(benchmark::State& state, Sim& sim, size_t act_dim, const std::string& label) {
  const auto actions = action_table(act_dim);
  uint64_t seed = 0;
  int k = 0;
  bool done = true;
  for (auto _ : state) {
    if (done) sim.reset(seed++);
    const auto r = sim.step(actions[k]);
    done = r.terminated || r.truncated;
    k = (k + 1) % kSegment;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(label);
}

// A goal task stepped directly (GoalTask::step, no wrappers), resetting at its own episode ends (Platforms
// rebuilds its Box2D world at each reset: included). Indexed by the goal-task registry.
void BM_GoalTaskStep(benchmark::State& state) {
  const auto& entry = finerl::goal::goal_task_registry().at(static_cast<size_t>(state.range(0)));
  auto task = finerl::goal::make_goal_task(entry.name);
  step_goal_task(state, *task, task->spec().action.dim(), entry.name);
}

// The same task through make_env: FlatGoalEnv ([goal, observation], success info) and the standard wrappers.
void BM_GoalMakeEnvStep(benchmark::State& state) {
  const auto& entry = finerl::goal::goal_task_registry().at(static_cast<size_t>(state.range(0)));
  auto env = finerl::make_env(entry.name);
  step_goal_task(state, *env, env->spec().action.dim(), entry.name);
}

void goal_task_args(benchmark::internal::Benchmark* b) {
  const auto n = static_cast<int64_t>(finerl::goal::goal_task_registry().size());
  for (int64_t i = 0; i < n; ++i) b->Arg(i);
}

void task_divisor_args(benchmark::internal::Benchmark* b) {
  for (int task = 0; task < 4; ++task)
    for (int d : {1, 3, 10}) b->Args({task, d});
}

BENCHMARK(BM_EnvStep)->Apply(task_divisor_args);
BENCHMARK(BM_BareMjStep)->Apply(task_divisor_args);
BENCHMARK(BM_MakeEnvStep)->DenseRange(0, 3);
BENCHMARK(BM_GoalTaskStep)->Apply(goal_task_args);
BENCHMARK(BM_GoalMakeEnvStep)->Apply(goal_task_args);
BENCHMARK(BM_Render)
    ->Args({1, 320, 240})
    ->Args({1, 640, 480})
    ->Args({2, 320, 240})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();  // llvmpipe rasterises on worker threads: wall time is the cost

}  // namespace

BENCHMARK_MAIN();
