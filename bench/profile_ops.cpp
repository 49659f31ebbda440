// Where an update's time goes (docs/benchmarks-profile.md): builds an agent through the registry on the
// synthetic data of the benchmarks (sac: obs 27, act 8, as bench_baselines' BM_SacUpdate; acerac: obs 17,
// act 6, as bench_acer's BM_Update), times updates (or batch-1 acting steps), then counts the ATen ops of one
// of them with a global RecordFunction callback: by name, by phase (forward with grad / autograd backward /
// no grad: targets, optimiser, Polyak), nested or top-level. Every GEMM it sees (mm, addmm, bmm, ...) is
// recorded with its shape and timed again alone through cblas_sgemm at that shape, which gives the update's
// FLOP-bound time at the measured single-thread sgemm rate of those shapes. --loop S only runs updates for S
// seconds (for perf record). Threads: FINERL_THREADS (default 1) via nn::configure_threads.
//   ./build/bench/profile_ops sac --hidden 32
//   ./build/bench/profile_ops acerac --hidden 256 --n 20
//   ./build/bench/profile_ops sac --hidden 256 --act
//   perf record -g ./build/bench/profile_ops acerac --hidden 64 --loop 10   (see perf_control below)
#include <ATen/record_function.h>
#include <dlfcn.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "finerl/algo/registry.hpp"
#include "finerl/core/config.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/nn/allocator.hpp"
#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/mlp.hpp"
#include "finerl/nn/optim.hpp"
#include "finerl/nn/threads.hpp"

using namespace finerl;

namespace {

// ---- options

struct ProfileOptions {
  std::string algo = "sac";
  int64_t hidden = 256;
  int n = 2;            // acerac window length
  int timed = 200;      // timed updates (acting steps: x 100)
  double loop_s = 0.0;  // > 0: only run updates (or acting steps) for this long
  bool act = false;     // batch-1 acting instead of updates
  bool explore = true;  // acting with exploration noise
  bool gemm_list = false;
};

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: profile_ops sac|acerac [--hidden H] [--n N] [--timed K] [--act] [--no-explore] "
               "[--loop SECONDS] [--gemms]\n"
               "  --gemms: also list every GEMM shape (rate alone) and the ops of one Adam step\n");
  std::exit(2);
}

ProfileOptions parse(int argc, char** argv) {
  ProfileOptions o;
  if (argc < 2) usage();
  o.algo = argv[1];
  if (o.algo != "sac" && o.algo != "acerac") usage();
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage();
      return argv[++i];
    };
    if (a == "--hidden")
      o.hidden = std::stoll(value());
    else if (a == "--n")
      o.n = std::stoi(value());
    else if (a == "--timed")
      o.timed = std::stoi(value());
    else if (a == "--loop")
      o.loop_s = std::stod(value());
    else if (a == "--act")
      o.act = true;
    else if (a == "--no-explore")
      o.explore = false;
    else if (a == "--gemms")
      o.gemm_list = true;
    else
      usage();
  }
  return o;
}

// ---- the agents, as the benchmarks build them

EnvSpec spec_for(const ProfileOptions& o) {
  EnvSpec s;
  s.id = "synthetic";
  const size_t obs = o.algo == "sac" ? 27 : 17, act = o.algo == "sac" ? 8 : 6;
  s.observation = Box::uniform(obs, -10.0f, 10.0f);
  s.action = Box::uniform(act, -1.0f, 1.0f);
  s.dt = o.algo == "sac" ? 0.05 : 0.0165;
  s.max_episode_steps = 1000;
  return s;
}

Config config_for(const ProfileOptions& o) {
  Config c;
  const auto h = std::to_string(o.hidden);
  if (o.algo == "sac") {  // bench_baselines' BM_SacUpdate
    c.set_list("sac.hidden", {h, h});
    c.set("sac.buffer_size", "20000");
    c.set("sac.batch_size", "256");
    c.set("sac.learning_starts", "0");
  } else {  // bench_acer's BM_Update / BM_Width
    c.set_list("acerac.actor_hidden", {h, h});
    c.set_list("acerac.critic_hidden", {h, h});
    c.set("acerac.memory_size", "50000");
    c.set("acerac.learning_starts", "0");
    c.set("acerac.n", std::to_string(o.n));
  }
  return c;
}

// 20000 random steps, an episode end every 1000 (acting through the agent: the ACER family stores its
// behaviour per step).
void fill(Agent& agent, const EnvSpec& spec, bool through_act) {
  Rng rng(5);
  std::vector<float> obs(spec.observation.dim()), next(obs.size()), act(spec.action.dim());
  for (auto& x : obs) x = static_cast<float>(rng.normal());
  agent.on_episode_start();
  for (int t = 0; t < 20000; ++t) {
    if (through_act)
      agent.act(obs, true, act);
    else
      for (auto& x : act) x = static_cast<float>(rng.uniform(-1, 1));
    for (auto& x : next) x = static_cast<float>(rng.normal());
    const bool end = (t + 1) % 1000 == 0;
    agent.observe(Transition{obs, act, rng.normal(), false, end, next});
    obs = next;
    if (end) agent.on_episode_start();
  }
}

// ---- clocks

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// ---- the op counter

enum Phase { kForward = 0, kBackward = 1, kNoGrad = 2 };
const char* const kPhaseNames[] = {"forward (grad on)", "backward (autograd)",
                                   "no grad (targets, optim, ...)"};

struct Gemm {  // row-major C[m, n] = op(A)[m, k] op(B)[k, n]
  int64_t m, k, n;
  bool ta, tb;
  int64_t batch;
  bool operator<(const Gemm& o) const {
    return std::tie(m, k, n, ta, tb, batch) < std::tie(o.m, o.k, o.n, o.ta, o.tb, o.batch);
  }
};

struct OpCounts {
  std::map<std::string, int64_t> by_name[3];  // per phase
  int64_t phase_total[3] = {0, 0, 0};
  int64_t total = 0, top_level = 0, backward_nodes = 0;
  std::map<Gemm, int64_t> gemms;
};

OpCounts* g_counts = nullptr;
thread_local int t_depth = 0, t_backward_depth = 0;

bool is_transposed(const at::Tensor& t) {
  return t.dim() >= 2 && t.stride(-2) == 1 && t.size(-1) > 1;
}

void record_gemm(const at::RecordFunction& fn, const std::string& name) {
  const auto in = fn.inputs();
  const auto tensor = [&](size_t i) -> const at::Tensor* {
    return i < in.size() && in[i].isTensor() ? &in[i].toTensor() : nullptr;
  };
  size_t ia = 0;
  if (name == "aten::addmm" || name == "aten::baddbmm" || name == "aten::addmv") ia = 1;
  const auto* a = tensor(ia);
  const auto* b = tensor(ia + 1);
  if (a == nullptr || b == nullptr) return;
  Gemm g{};
  if (name == "aten::addmv" || name == "aten::mv") {
    g = Gemm{a->size(0), a->size(1), 1, is_transposed(*a), false, 1};
  } else if (a->dim() == 3) {
    g = Gemm{a->size(1), a->size(2), b->size(2), is_transposed(*a), is_transposed(*b), a->size(0)};
  } else if (a->dim() == 2 && b->dim() == 2) {
    g = Gemm{a->size(0), a->size(1), b->size(1), is_transposed(*a), is_transposed(*b), 1};
  } else {
    return;
  }
  ++g_counts->gemms[g];
}

bool is_gemm(const std::string& name) {
  return name == "aten::mm" || name == "aten::addmm" || name == "aten::bmm" || name == "aten::baddbmm" ||
         name == "aten::addmv" || name == "aten::mv";
}

// The autograd engine wraps each node it runs in a FUNCTION-scope range named
// "autograd::engine::evaluate_function: <Node>" and then records the node itself (BACKWARD_FUNCTION scope):
// both are bookkeeping of the backward pass, not ATen ops; the ops inside them are its ops.
bool is_engine_range(const at::RecordFunction& fn) {
  return fn.scope() == at::RecordScope::BACKWARD_FUNCTION ||
         std::string(fn.name()).rfind("autograd::engine::", 0) == 0;
}

std::unique_ptr<at::ObserverContext> on_start(const at::RecordFunction& fn) {
  if (g_counts == nullptr) return nullptr;
  auto& c = *g_counts;
  if (is_engine_range(fn)) {
    if (fn.scope() == at::RecordScope::BACKWARD_FUNCTION) ++c.backward_nodes;
    ++t_backward_depth;
    return nullptr;
  }
  const std::string name = fn.name();
  const Phase p = t_backward_depth > 0 ? kBackward : (c10::GradMode::is_enabled() ? kForward : kNoGrad);
  ++c.by_name[p][name];
  ++c.phase_total[p];
  ++c.total;
  if (t_depth == 0 && t_backward_depth == 0) ++c.top_level;  // called by the agent's code
  if (is_gemm(name)) record_gemm(fn, name);
  ++t_depth;
  return nullptr;
}

void on_end(const at::RecordFunction& fn, at::ObserverContext*) {
  if (g_counts == nullptr) return;
  if (is_engine_range(fn))
    --t_backward_depth;
  else
    --t_depth;
}

template <typename F>
OpCounts count_ops(F&& body) {
  OpCounts c;
  g_counts = &c;
  t_depth = t_backward_depth = 0;
  auto handle = at::addGlobalCallback(at::RecordFunctionCallback(on_start, on_end).needsInputs(true));
  body();
  at::removeCallback(handle);
  g_counts = nullptr;
  return c;
}

// ---- sgemm at one shape, alone (CBLAS row-major, resolved at run time as nn/threads.cpp resolves OpenBLAS)

enum { kRowMajor = 101, kNoTrans = 111, kTrans = 112 };
using SgemmFn = void (*)(int, int, int, int, int, int, float, const float*, int, const float*, int, float,
                         float*, int);

// Seconds per call of C[m, n] = op(A) op(B), median of 5 batches of >= 2 ms each.
double time_sgemm(const Gemm& g) {
  static auto sgemm = reinterpret_cast<SgemmFn>(dlsym(RTLD_DEFAULT, "cblas_sgemm"));
  if (sgemm == nullptr) return 0.0;
  const int m = static_cast<int>(g.m), k = static_cast<int>(g.k), n = static_cast<int>(g.n);
  std::vector<float> a(static_cast<size_t>(m) * k, 0.5f), b(static_cast<size_t>(k) * n, 0.25f),
      c(static_cast<size_t>(m) * n);
  const auto call = [&] {
    sgemm(kRowMajor, g.ta ? kTrans : kNoTrans, g.tb ? kTrans : kNoTrans, m, n, k, 1.0f, a.data(),
          g.ta ? m : k, b.data(), g.tb ? k : n, 0.0f, c.data(), n);
  };
  call();
  int reps = 1;
  for (double t0 = wall_now(); wall_now() - t0 < 2e-3; ++reps) call();
  std::vector<double> per_call;
  for (int r = 0; r < 5; ++r) {
    const double t0 = cpu_now();
    for (int i = 0; i < reps; ++i) call();
    per_call.push_back((cpu_now() - t0) / reps);
  }
  std::sort(per_call.begin(), per_call.end());
  return per_call[2];
}

// Seconds per call of the same product as a matrix-vector product (m = 1: y[n] = op(B)^T x[k]), via cblas_sgemv.
double time_sgemv(const Gemm& g) {
  using SgemvFn =
      void (*)(int, int, int, int, float, const float*, int, const float*, int, float, float*, int);
  static auto sgemv = reinterpret_cast<SgemvFn>(dlsym(RTLD_DEFAULT, "cblas_sgemv"));
  if (sgemv == nullptr || g.m != 1) return 0.0;
  const int k = static_cast<int>(g.k), n = static_cast<int>(g.n);
  std::vector<float> b(static_cast<size_t>(k) * n, 0.25f), x(static_cast<size_t>(k), 0.5f),
      y(static_cast<size_t>(n));
  // B stored [n, k] (tb: torch's Linear weight) gives y = B x; stored [k, n] gives y = B^T x.
  const auto call = [&] {
    if (g.tb)
      sgemv(kRowMajor, kNoTrans, n, k, 1.0f, b.data(), k, x.data(), 1, 0.0f, y.data(), 1);
    else
      sgemv(kRowMajor, kTrans, k, n, 1.0f, b.data(), n, x.data(), 1, 0.0f, y.data(), 1);
  };
  call();
  int reps = 1;
  for (double t0 = wall_now(); wall_now() - t0 < 2e-3; ++reps) call();
  std::vector<double> per_call;
  for (int r = 0; r < 5; ++r) {
    const double t0 = cpu_now();
    for (int i = 0; i < reps; ++i) call();
    per_call.push_back((cpu_now() - t0) / reps);
  }
  std::sort(per_call.begin(), per_call.end());
  return per_call[2];
}

// The ops of one Adam step (nn::make_adam) on a 2-layer MLP (6 tensors) after a backward.
OpCounts adam_step_ops(size_t& tensors) {
  nn::Mlp net(nn::MlpSpec{4, {8, 8}, 2});
  auto opt = nn::make_adam(net->parameters(), {});
  for (int i = 0; i < 2; ++i) {  // the first step creates the state
    opt->zero_grad();
    net->forward(torch::ones({3, 4})).sum().backward();
    opt->step();
  }
  opt->zero_grad();
  net->forward(torch::ones({3, 4})).sum().backward();
  tensors = net->parameters().size();
  return count_ops([&] { opt->step(); });
}

void print_counts(const OpCounts& c, double per_unit_ms, const char* unit) {
  std::printf("ops of one %s: %lld dispatched ATen ops (%lld top-level), %lld autograd nodes\n", unit,
              static_cast<long long>(c.total), static_cast<long long>(c.top_level),
              static_cast<long long>(c.backward_nodes));
  for (int p = 0; p < 3; ++p)
    std::printf("  %-30s %6lld\n", kPhaseNames[p], static_cast<long long>(c.phase_total[p]));
  if (c.total > 0)
    std::printf("time / op: %.2f us per dispatched op, %.2f us per (dispatched op + autograd node)\n",
                1e3 * per_unit_ms / static_cast<double>(c.total),
                1e3 * per_unit_ms / static_cast<double>(c.total + c.backward_nodes));
  for (int p = 0; p < 3; ++p) {
    std::vector<std::pair<int64_t, std::string>> v;
    for (const auto& [name, k] : c.by_name[p]) v.emplace_back(k, name);
    std::sort(v.rbegin(), v.rend());
    std::printf("-- %s: %lld ops\n", kPhaseNames[p], static_cast<long long>(c.phase_total[p]));
    for (const auto& [k, name] : v) std::printf("  %6lld %s\n", static_cast<long long>(k), name.c_str());
  }
}

void print_gemms(const OpCounts& c, double per_unit_ms, double peak_gflops, bool list) {
  double flops = 0.0, alone_s = 0.0, gemv_s = 0.0;
  int64_t calls = 0;
  if (list) std::printf("-- GEMMs (m x k @ k x n, transposes, batch): calls, MFLOP each, GFLOP/s alone\n");
  for (const auto& [g, k] : c.gemms) {
    const double f = 2.0 * static_cast<double>(g.m * g.k * g.n * g.batch);
    const double t = time_sgemm(Gemm{g.m, g.k, g.n, g.ta, g.tb, 1}) * static_cast<double>(g.batch);
    flops += f * static_cast<double>(k);
    alone_s += t * static_cast<double>(k);
    calls += k;
    gemv_s += (g.m == 1 ? time_sgemv(g) : t) * static_cast<double>(k);
    if (list)
      std::printf("  %5lld x %5lld @ %5lld x %5lld %c%c b%lld: %3lld calls, %8.3f MFLOP, %6.1f GFLOP/s\n",
                  static_cast<long long>(g.m), static_cast<long long>(g.k), static_cast<long long>(g.k),
                  static_cast<long long>(g.n), g.ta ? 'T' : 'N', g.tb ? 'T' : 'N',
                  static_cast<long long>(g.batch), static_cast<long long>(k), f / 1e6,
                  t > 0 ? f / t / 1e9 : 0.0);
  }
  std::printf("GEMMs: %lld calls, %.2f MFLOP\n", static_cast<long long>(calls), flops / 1e6);
  if (calls == 0) {  // e.g. a network that runs outside ATen: its products are not seen here
    std::printf("FLOP bound: no GEMM went through ATen\n");
    return;
  }
  std::printf(
      "FLOP bound at these shapes (each sgemm alone, 1 thread): %.3f ms (%.1f GFLOP/s); measured / bound "
      "= %.2f\n",
      1e3 * alone_s, flops / alone_s / 1e9, per_unit_ms / (1e3 * alone_s));
  if (gemv_s != alone_s)
    std::printf("the same with the m = 1 products as sgemv: %.4f ms (%.1f GFLOP/s)\n", 1e3 * gemv_s,
                flops / gemv_s / 1e9);
  std::printf("FLOP bound at the 1024x256x256 rate (%.1f GFLOP/s): %.3f ms; measured / bound = %.2f\n",
              peak_gflops, 1e3 * flops / (peak_gflops * 1e9),
              per_unit_ms / (1e3 * flops / (peak_gflops * 1e9)));
}

// ACERAC's update runs its networks on the engine (acerac_gradients), outside ATen, so its GEMMs are not
// recorded: these are the engine's sgemm calls of one update, by the shapes nn::DenseMlp uses (forward
// Y = X W^T; backward dW += dZ^T X, dX = dZ W, no input gradient of the first layer unless asked for).
void add_acerac_engine_gemms(OpCounts& c, int64_t B, int64_t n, int64_t obs, int64_t act, int64_t h) {
  struct Layer {
    int64_t in, out;
  };
  const std::vector<Layer> actor = {{obs, h}, {h, h}, {h, act}}, critic = {{obs + act, h}, {h, h}, {h, 1}};
  const auto forward = [&](const std::vector<Layer>& net, int64_t rows) {
    for (const auto& l : net) ++c.gemms[Gemm{rows, l.in, l.out, false, true, 1}];
  };
  const auto backward = [&](const std::vector<Layer>& net, int64_t rows, bool weights, bool first_dx) {
    for (size_t i = 0; i < net.size(); ++i) {
      if (weights) ++c.gemms[Gemm{net[i].out, rows, net[i].in, true, false, 1}];
      if (i > 0 || first_dx) ++c.gemms[Gemm{rows, net[i].out, net[i].in, false, false, 1}];
    }
  };
  forward(actor, B);  // A(s_{j-1})
  forward(actor, B * (n + 1));
  forward(critic, B);  // W_prev
  forward(critic, B);  // W_last
  backward(critic, B, true, false);
  backward(critic, B, false, true);
  backward(actor, B * (n + 1), true, false);
}

// With FINERL_PERF_CTL (and FINERL_PERF_ACK) naming perf record's --control fifos, the loop tells perf when to
// sample, so the set-up (filling the replay, warm-up) stays out of the profile:
//   mkfifo ctl ack; FINERL_PERF_CTL=ctl FINERL_PERF_ACK=ack perf record -D -1 --control fifo:ctl,ack -g ...
void perf_control(const char* command) {
  const char* ctl = std::getenv("FINERL_PERF_CTL");
  if (ctl == nullptr) return;
  if (FILE* f = std::fopen(ctl, "w")) {
    std::fprintf(f, "%s\n", command);
    std::fclose(f);
  }
  if (const char* ack = std::getenv("FINERL_PERF_ACK"))
    if (FILE* f = std::fopen(ack, "r")) {
      char buf[16];
      if (std::fgets(buf, sizeof buf, f) == nullptr) buf[0] = 0;
      std::fclose(f);
    }
}

int env_threads() {
  const char* t = std::getenv("FINERL_THREADS");
  return t ? std::atoi(t) : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const ProfileOptions o = parse(argc, argv);
  const auto kernels = nn::configure_cpu_kernels();  // as the CLI does, before any BLAS call
  const auto threads = nn::configure_threads(env_threads());
  nn::configure_allocator();
  std::printf("kernels: %s\nthreads: %s\n", kernels.describe().c_str(), threads.describe().c_str());

  const auto spec = spec_for(o);
  const auto cfg = config_for(o);
  auto agent = make_agent(o.algo, AgentContext{spec, cfg, o.algo == "sac" ? 0u : 1u});
  fill(*agent, spec, o.algo != "sac");
  for (int i = 0; i < 20; ++i) agent->update();  // warm-up: allocator, Adam state, past SAC's uniform acting
  std::printf("%s, hidden %lld-%lld, batch 256%s, %s\n", o.algo.c_str(), static_cast<long long>(o.hidden),
              static_cast<long long>(o.hidden),
              o.algo == "acerac" ? (", n = " + std::to_string(o.n)).c_str() : "",
              o.act ? (o.explore ? "batch-1 act (explore)" : "batch-1 act (deterministic)") : "update");

  std::vector<float> obs(spec.observation.dim(), 0.1f), act(spec.action.dim());
  const auto unit = [&] {
    if (o.act)
      agent->act(obs, o.explore, act);
    else
      agent->update();
  };
  if (o.loop_s > 0) {
    perf_control("enable");
    int64_t k = 0;
    const double t0 = wall_now(), c0 = cpu_now();
    while (wall_now() - t0 < o.loop_s) {
      unit();
      ++k;
    }
    perf_control("disable");
    std::printf("loop: %lld in %.2f s wall, %.4f ms wall / %.4f ms CPU each\n", static_cast<long long>(k),
                wall_now() - t0, 1e3 * (wall_now() - t0) / static_cast<double>(k),
                1e3 * (cpu_now() - c0) / static_cast<double>(k));
    return 0;
  }

  // Time: median of 5 batches (an update: `timed` each; an acting step: 100 x `timed` each).
  const int per_batch = o.act ? 100 * o.timed / 5 : o.timed / 5;
  std::vector<double> wall, cpu;
  for (int r = 0; r < 5; ++r) {
    const double t0 = wall_now(), c0 = cpu_now();
    for (int i = 0; i < per_batch; ++i) unit();
    wall.push_back(1e3 * (wall_now() - t0) / per_batch);
    cpu.push_back(1e3 * (cpu_now() - c0) / per_batch);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  std::printf("time: %.4f ms wall (%.4f-%.4f), %.4f ms CPU per %s (median of 5 x %d)\n", wall[2], wall[0],
              wall[4], cpu[2], o.act ? "acting step" : "update", per_batch);

  OpCounts c = count_ops(unit);
  if (o.algo == "acerac" && !o.act) add_acerac_engine_gemms(c, 256, o.n, 17, 6, o.hidden);
  print_counts(c, cpu[2], o.act ? "acting step" : "update");
  size_t adam_tensors = 0;
  const OpCounts adam_counts = adam_step_ops(adam_tensors);
  const double adam = static_cast<double>(adam_counts.total) / static_cast<double>(adam_tensors);
  // Parameter tensors of the agents' optimisers (2 hidden layers): sac actor 6, twin critics 12, log alpha 1;
  // acerac actor 6, critic 6.
  const int64_t tensors = o.act ? 0 : (o.algo == "sac" ? 6 + 12 + 1 : 6 + 6);
  if (!o.act && c.total > 0)
    std::printf(
        "Adam: %.1f ops per parameter tensor (one torch::optim::Adam step from nn::make_adam), x %lld "
        "tensors = "
        "%.0f ops, %.0f%% of this update's if its optimisers are torch::optim::Adam\n",
        adam, static_cast<long long>(tensors), adam * static_cast<double>(tensors),
        100.0 * adam * static_cast<double>(tensors) / static_cast<double>(c.total));
  if (o.gemm_list) {
    std::printf("-- one Adam step on %zu tensors:", adam_tensors);
    for (const auto& [name, k] : adam_counts.by_name[kNoGrad])
      std::printf(" %s %lld", name.c_str(), static_cast<long long>(k));
    std::printf("\n");
  }
  const double peak = 2.0 * 1024 * 256 * 256 / time_sgemm(Gemm{1024, 256, 256, false, true, 1}) / 1e9;
  print_gemms(c, cpu[2], peak, o.gemm_list);
  return 0;
}
