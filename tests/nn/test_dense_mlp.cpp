// The flat-buffer MLP engine (nn/dense_mlp.hpp) and its bridge to LibTorch (nn/flat_params.hpp) against
// LibTorch itself: forward, parameter gradients and input gradients against torch autograd on the same memory,
// DenseAdam against torch::optim::Adam, polyak_average against nn::polyak_update, the re-homing of a module's
// parameters into one buffer, and DenseAdam checkpoints in torch::optim::Adam's format (old checkpoints
// resume on the engine, and the other way round).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"
#include "finerl/nn/dense_mlp.hpp"
#include "finerl/nn/flat_params.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/mlp.hpp"
#include "finerl/nn/optim.hpp"

using namespace finerl;

namespace {

// max_i |a_i - b_i| / max_i |b_i|: the error relative to the reference's scale (0/0 = 0).
double rel_err(const float* a, const float* b, size_t n) {
  double d = 0.0, s = 0.0;
  for (size_t i = 0; i < n; ++i) {
    d = std::max(d, std::fabs(static_cast<double>(a[i]) - static_cast<double>(b[i])));
    s = std::max(s, std::fabs(static_cast<double>(b[i])));
  }
  return s > 0.0 ? d / s : d;
}

double rel_err(const float* a, const torch::Tensor& b) {
  const auto c = b.contiguous();
  return rel_err(a, c.data_ptr<float>(), static_cast<size_t>(c.numel()));
}

double max_abs_diff(std::span<const float> a, std::span<const float> b) {
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    d = std::max(d, std::fabs(static_cast<double>(a[i]) - static_cast<double>(b[i])));
  return d;
}

std::vector<float> to_vector(const torch::Tensor& t) {
  const auto c = t.detach().contiguous().reshape(-1);
  return {c.data_ptr<float>(), c.data_ptr<float>() + c.numel()};
}

// The module's parameters (or their gradients), flattened and concatenated in named_parameters() order.
std::vector<float> concat(const std::vector<torch::Tensor>& ts) {
  std::vector<float> r;
  for (const auto& t : ts) {
    const auto v = to_vector(t);
    r.insert(r.end(), v.begin(), v.end());
  }
  return r;
}

std::vector<torch::Tensor> grads_of(torch::nn::Module& m) {
  std::vector<torch::Tensor> g;
  for (const auto& p : m.named_parameters()) g.push_back(p.value().grad());
  return g;
}

std::vector<torch::Tensor> values_of(torch::nn::Module& m) {
  std::vector<torch::Tensor> g;
  for (const auto& p : m.named_parameters()) g.push_back(p.value());
  return g;
}

nn::Mlp make_mlp(int in, const std::vector<int>& hidden, int out, nn::Activation act, uint64_t seed) {
  nn::MlpSpec s;
  s.in = in;
  s.hidden.assign(hidden.begin(), hidden.end());
  s.out = out;
  s.activation = act;
  s.init = nn::Init::TorchDefault;
  return nn::Mlp(s, nn::make_generator(seed));
}

nn::DenseMlp make_dense(int in, const std::vector<int>& hidden, int out, nn::Activation act) {
  return nn::DenseMlp({in, hidden, out, act});
}

std::string shape_text(int in, const std::vector<int>& hidden, int out, nn::Activation act, int batch) {
  std::string s = "in " + std::to_string(in) + " hidden [";
  for (size_t i = 0; i < hidden.size(); ++i) {
    if (i > 0) s += ",";
    s += std::to_string(hidden[i]);
  }
  return s + "] out " + std::to_string(out) + (act == nn::Activation::ReLU ? " relu" : " tanh") + " batch " +
         std::to_string(batch);
}

// The magnitude of the head layer's computation, max over [r, j] of sum_k |W_jk h_rk| + |b_j| (h: the head's
// input, from the engine's tape): the scale the forward error is measured against, so that a small output
// reached by cancellation (a single output at batch 1) is not held to a relative precision float cannot give.
double head_scale(const nn::DenseMlp& d, const float* params, const nn::DenseTape& tape) {
  const int in = d.shape().hidden.empty() ? d.in() : d.shape().hidden.back(), out = d.out();
  const float* h = d.layers() == 1 ? tape.input : tape.output[static_cast<size_t>(d.layers()) - 2].data();
  const float* w = params + d.size() - static_cast<size_t>(out) * (in + 1);
  const float* b = w + static_cast<size_t>(out) * in;
  double s = 0.0;
  for (int r = 0; r < tape.batch; ++r)
    for (int j = 0; j < out; ++j) {
      double t = std::fabs(b[j]);
      for (int k = 0; k < in; ++k) t += std::fabs(static_cast<double>(w[j * in + k]) * h[r * in + k]);
      s = std::max(s, t);
    }
  return s;
}

// One torch autograd pass on a flattened module: y, dL/dparams (named_parameters order) and dx for L = <y, dy>.
struct TorchPass {
  std::vector<float> y, grads, dx;
};

TorchPass torch_pass(nn::Mlp& mlp, const torch::Tensor& x, const torch::Tensor& dy) {
  for (auto& p : mlp->parameters()) p.mutable_grad() = torch::Tensor();
  const auto xr = x.clone().requires_grad_(true);
  const auto y = mlp->forward(xr);
  y.backward(dy);
  return {to_vector(y), concat(grads_of(*mlp)), to_vector(xr.grad())};
}

constexpr double kTol =
    1e-5;  // relative to the largest magnitude of the compared quantity (forward: head_scale)

TEST(DenseMlp, ForwardAndBackwardMatchTorchAutograd) {
  const std::vector<int> ins = {3, 11, 27}, outs = {1, 6, 16}, batches = {1, 2, 37};
  const std::vector<std::vector<int>> hiddens = {{}, {5}, {32, 32}, {64, 17}};
  double worst_y = 0.0, worst_g = 0.0, worst_dx = 0.0;
  std::string worst_y_at, worst_g_at, worst_dx_at;
  int cases = 0;
  uint64_t seed = 1;
  for (int in : ins)
    for (int out : outs)
      for (const auto& hidden : hiddens)
        for (auto act : {nn::Activation::ReLU, nn::Activation::Tanh}) {
          auto mlp = make_mlp(in, hidden, out, act, seed++);
          const auto dense = make_dense(in, hidden, out, act);
          nn::FlatParams flat(*mlp, dense.tensor_sizes());
          ASSERT_EQ(flat.size(), dense.size());
          for (int batch : batches) {
            const std::string at = shape_text(in, hidden, out, act, batch);
            auto gen = nn::make_generator(seed++);
            const auto x = torch::randn({batch, in}, gen);
            const auto dy = torch::randn({batch, out}, gen);
            const auto ref = torch_pass(mlp, x, dy);

            nn::DenseTape tape;
            const float* y = dense.forward(flat.data(), x.data_ptr<float>(), batch, tape);
            std::vector<float> grads(dense.size(), 0.0f), dx(static_cast<size_t>(batch) * in, 0.0f);
            dense.backward(flat.data(), tape, dy.data_ptr<float>(), grads.data(), dx.data());

            double dy_max = 0.0;  // forward: max |y - y_torch| / head_scale
            for (size_t i = 0; i < ref.y.size(); ++i)
              dy_max = std::max(dy_max, std::fabs(static_cast<double>(y[i]) - ref.y[i]));
            const double ey = dy_max / head_scale(dense, flat.data(), tape);
            const double eg = rel_err(grads.data(), ref.grads.data(), ref.grads.size());
            const double edx = rel_err(dx.data(), ref.dx.data(), ref.dx.size());
            EXPECT_LE(ey, kTol) << "forward, " << at;
            EXPECT_LE(eg, kTol) << "parameter gradients, " << at;
            EXPECT_LE(edx, kTol) << "input gradient, " << at;
            if (ey > worst_y) worst_y = ey, worst_y_at = at;
            if (eg > worst_g) worst_g = eg, worst_g_at = at;
            if (edx > worst_dx) worst_dx = edx, worst_dx_at = at;
            ++cases;
          }
        }
  std::printf("[ worst    ] %d cases: forward %.2e (%s), dparams %.2e (%s), dx %.2e (%s)\n", cases, worst_y,
              worst_y_at.c_str(), worst_g, worst_g_at.c_str(), worst_dx, worst_dx_at.c_str());
}

// Large pre-activations: saturated tanh units (the engine's vectorised tanh against torch's) and many dead ReLUs.
TEST(DenseMlp, SaturatedUnitsMatchTorchAutograd) {
  for (auto act : {nn::Activation::Tanh, nn::Activation::ReLU}) {
    const std::vector<int> hidden = {32, 32};
    auto mlp = make_mlp(8, hidden, 3, act, 81);
    const auto dense = make_dense(8, hidden, 3, act);
    nn::FlatParams flat(*mlp, dense.tensor_sizes());
    auto gen = nn::make_generator(82);
    const int batch = 64;
    const auto x = 20.0 * torch::randn({batch, 8}, gen);
    const auto dy = torch::randn({batch, 3}, gen);
    const auto ref = torch_pass(mlp, x, dy);
    nn::DenseTape tape;
    const float* y = dense.forward(flat.data(), x.data_ptr<float>(), batch, tape);
    std::vector<float> grads(dense.size(), 0.0f), dx(static_cast<size_t>(batch) * 8);
    dense.backward(flat.data(), tape, dy.data_ptr<float>(), grads.data(), dx.data());
    const char* name = act == nn::Activation::Tanh ? "tanh" : "relu";
    EXPECT_LE(rel_err(y, ref.y.data(), ref.y.size()), kTol) << name;
    EXPECT_LE(rel_err(grads.data(), ref.grads.data(), ref.grads.size()), kTol) << name;
    EXPECT_LE(rel_err(dx.data(), ref.dx.data(), ref.dx.size()), kTol) << name;
  }
}

TEST(DenseMlp, BackwardWithoutGradsWritesOnlyDxAndWithoutDxOnlyGrads) {
  for (auto act : {nn::Activation::ReLU, nn::Activation::Tanh}) {
    const std::vector<int> hidden = {32, 17};
    auto mlp = make_mlp(9, hidden, 4, act, 3);
    const auto dense = make_dense(9, hidden, 4, act);
    nn::FlatParams flat(*mlp, dense.tensor_sizes());
    auto gen = nn::make_generator(4);
    const int batch = 13;
    const auto x = torch::randn({batch, 9}, gen);
    const auto dy = torch::randn({batch, 4}, gen);
    const auto x0 = to_vector(x), dy0 = to_vector(dy);
    const auto ref = torch_pass(mlp, x, dy);
    const std::vector<float> params0(flat.values().begin(), flat.values().end());

    // grads == nullptr: dx (and nothing past its end) is written; parameters, x and dy stay as they were.
    constexpr float kGuard = 12345.0f;
    const size_t n_dx = static_cast<size_t>(batch) * 9;
    std::vector<float> dx(n_dx + 64, kGuard);
    nn::DenseTape tape;
    dense.forward(flat.data(), x.data_ptr<float>(), batch, tape);
    dense.backward(flat.data(), tape, dy.data_ptr<float>(), nullptr, dx.data());
    EXPECT_LE(rel_err(dx.data(), ref.dx.data(), n_dx), kTol);
    for (size_t i = n_dx; i < dx.size(); ++i) ASSERT_EQ(dx[i], kGuard) << "write past dx at " << i;
    EXPECT_EQ(max_abs_diff(flat.values(), params0), 0.0);
    EXPECT_EQ(max_abs_diff(to_vector(x), x0), 0.0);
    EXPECT_EQ(max_abs_diff(to_vector(dy), dy0), 0.0);

    // dx == nullptr: the parameter gradients alone, and nothing written past them.
    std::vector<float> grads(dense.size() + 64, 0.0f);
    std::fill(grads.begin() + static_cast<std::ptrdiff_t>(dense.size()), grads.end(), kGuard);
    dense.backward(flat.data(), tape, dy.data_ptr<float>(), grads.data(), nullptr);
    EXPECT_LE(rel_err(grads.data(), ref.grads.data(), dense.size()), kTol);
    for (size_t i = dense.size(); i < grads.size(); ++i) ASSERT_EQ(grads[i], kGuard) << "write past grads";
    EXPECT_EQ(max_abs_diff(flat.values(), params0), 0.0);
  }
}

TEST(DenseMlp, BackwardAccumulatesIntoGrads) {
  const std::vector<int> hidden = {32, 32};
  auto mlp = make_mlp(7, hidden, 3, nn::Activation::Tanh, 5);
  const auto dense = make_dense(7, hidden, 3, nn::Activation::Tanh);
  nn::FlatParams flat(*mlp, dense.tensor_sizes());
  auto gen = nn::make_generator(6);
  const int batch = 21;
  const auto x = torch::randn({batch, 7}, gen);
  const auto dy = torch::randn({batch, 3}, gen);
  const auto ref = torch_pass(mlp, x, dy);
  nn::DenseTape tape;
  dense.forward(flat.data(), x.data_ptr<float>(), batch, tape);
  std::vector<float> grads(dense.size(), 0.0f);
  dense.backward(flat.data(), tape, dy.data_ptr<float>(), grads.data(), nullptr);
  dense.backward(flat.data(), tape, dy.data_ptr<float>(), grads.data(), nullptr);
  std::vector<float> twice(ref.grads.size());
  for (size_t i = 0; i < twice.size(); ++i) twice[i] = 2.0f * ref.grads[i];
  EXPECT_LE(rel_err(grads.data(), twice.data(), twice.size()), kTol);
  // And onto a non-zero start: g0 + g.
  std::vector<float> start(dense.size()), expect(dense.size());
  for (size_t i = 0; i < start.size(); ++i) {
    start[i] = static_cast<float>(i % 7) - 3.0f;
    expect[i] = start[i] + ref.grads[i];
  }
  dense.backward(flat.data(), tape, dy.data_ptr<float>(), start.data(), nullptr);
  EXPECT_LE(rel_err(start.data(), expect.data(), expect.size()), kTol);
}

TEST(DenseMlp, TapeReusedAtASmallerBatchGivesTheSameNumbers) {
  for (auto act : {nn::Activation::ReLU, nn::Activation::Tanh}) {
    const std::vector<int> hidden = {64, 17};
    auto mlp = make_mlp(10, hidden, 5, act, 8);
    const auto dense = make_dense(10, hidden, 5, act);
    nn::FlatParams flat(*mlp, dense.tensor_sizes());
    auto gen = nn::make_generator(9);
    const auto x_big = torch::randn({37, 10}, gen), dy_big = torch::randn({37, 5}, gen);
    nn::DenseTape reused;
    std::vector<float> g_big(dense.size(), 0.0f), dx_big(37 * 10);
    dense.forward(flat.data(), x_big.data_ptr<float>(), 37, reused);
    dense.backward(flat.data(), reused, dy_big.data_ptr<float>(), g_big.data(), dx_big.data());
    for (int batch : {2, 1}) {
      const auto x = torch::randn({batch, 10}, gen), dy = torch::randn({batch, 5}, gen);
      const auto ref = torch_pass(mlp, x, dy);
      nn::DenseTape fresh;
      std::vector<float> g_reused(dense.size(), 0.0f), g_fresh(dense.size(), 0.0f);
      std::vector<float> dx_reused(static_cast<size_t>(batch) * 10), dx_fresh(dx_reused.size());
      const float* y_reused = dense.forward(flat.data(), x.data_ptr<float>(), batch, reused);
      const std::vector<float> yr(y_reused, y_reused + batch * 5);
      dense.backward(flat.data(), reused, dy.data_ptr<float>(), g_reused.data(), dx_reused.data());
      const float* y_fresh = dense.forward(flat.data(), x.data_ptr<float>(), batch, fresh);
      dense.backward(flat.data(), fresh, dy.data_ptr<float>(), g_fresh.data(), dx_fresh.data());
      EXPECT_EQ(rel_err(yr.data(), y_fresh, yr.size()), 0.0) << "batch " << batch;
      EXPECT_EQ(rel_err(g_reused.data(), g_fresh.data(), g_fresh.size()), 0.0) << "batch " << batch;
      EXPECT_EQ(rel_err(dx_reused.data(), dx_fresh.data(), dx_fresh.size()), 0.0) << "batch " << batch;
      EXPECT_LE(rel_err(yr.data(), ref.y.data(), ref.y.size()), kTol) << "batch " << batch;
      EXPECT_LE(rel_err(g_reused.data(), ref.grads.data(), ref.grads.size()), kTol) << "batch " << batch;
      EXPECT_LE(rel_err(dx_reused.data(), ref.dx.data(), ref.dx.size()), kTol) << "batch " << batch;
    }
  }
}

TEST(DenseMlp, InvalidSizesThrow) {
  EXPECT_THROW(make_dense(0, {4}, 1, nn::Activation::ReLU), std::invalid_argument);
  EXPECT_THROW(make_dense(3, {4}, 0, nn::Activation::ReLU), std::invalid_argument);
  EXPECT_THROW(make_dense(3, {4, 0}, 1, nn::Activation::ReLU), std::invalid_argument);
  const auto d = make_dense(3, {4, 5}, 2, nn::Activation::ReLU);
  EXPECT_EQ(d.size(), 3u * 4 + 4 + 4 * 5 + 5 + 5 * 2 + 2);
  EXPECT_EQ(d.layers(), 3);
  EXPECT_EQ(d.tensor_sizes(), (std::vector<std::vector<int64_t>>{{4, 3}, {4}, {5, 4}, {5}, {2, 5}, {2}}));
}

// ---- DenseAdam --------------------------------------------------------------------------------------------

// Random gradients at three scales (O(1), O(1e-3), O(eps)) and some exact zeros, so the eps term matters.
torch::Tensor random_grad(const torch::Tensor& like, at::Generator& gen) {
  auto g = torch::randn(like.sizes(), gen);
  const auto u = torch::rand(like.sizes(), gen);
  g = torch::where(u < 0.25, g * 1e-3, g);
  g = torch::where((u >= 0.25) & (u < 0.4), g * 1e-8, g);
  g = torch::where((u >= 0.4) & (u < 0.45), torch::zeros_like(g), g);
  return g;
}

TEST(DenseAdam, MatchesTorchAdamOverTenSteps) {
  struct Case {
    double lr, b1, b2, eps;
  };
  const Case cases[] = {
      {1e-3, 0.9, 0.999, 1e-8}, {1e-3, 0.9, 0.999, 1e-7}, {3e-4, 0.9, 0.999, 1e-8}, {1e-2, 0.5, 0.9, 1e-7}};
  constexpr double kTolMoments = 1e-6;  // max |m - m_torch| / max |m_torch| per tensor; float rounding ~1e-7
  double worst = 0.0, worst_m = 0.0, worst_v = 0.0;
  for (const auto& c : cases) {
    auto mlp = make_mlp(6, {32, 32}, 3, nn::Activation::ReLU, 11);
    auto torch_params = values_of(*mlp);  // trained by torch::optim::Adam
    auto copy = make_mlp(6, {32, 32}, 3, nn::Activation::ReLU, 11);
    const auto dense = make_dense(6, {32, 32}, 3, nn::Activation::ReLU);
    nn::FlatParams flat(*copy, dense.tensor_sizes());  // trained by DenseAdam
    ASSERT_EQ(max_abs_diff(flat.values(), concat(torch_params)), 0.0);
    torch::optim::AdamOptions o(c.lr);
    o.betas({c.b1, c.b2});
    o.eps(c.eps);
    torch::optim::Adam adam(torch_params, o);
    nn::DenseAdam dadam(flat.size(), {c.lr, c.b1, c.b2, c.eps});
    auto gen = nn::make_generator(12);
    for (int step = 0; step < 10; ++step) {
      std::vector<torch::Tensor> g;
      for (auto& p : torch_params) {
        g.push_back(random_grad(p, gen));
        p.mutable_grad() = g.back().clone();
      }
      adam.step();
      dadam.step(flat.values(), concat(g));
    }
    EXPECT_EQ(dadam.steps, 10);
    const std::string at = "lr " + std::to_string(c.lr) + " betas " + std::to_string(c.b1) + ", " +
                           std::to_string(c.b2) + " eps " + std::to_string(c.eps);
    const double d = max_abs_diff(flat.values(), concat(torch_params));
    EXPECT_LT(d, 1e-6) << at;
    worst = std::max(worst, d);
    // The moments themselves, tensor by tensor (the parameters hide an error in v: the step goes as 1/sqrt(v)
    // times lr, far below 1e-6).
    size_t off = 0;
    for (size_t i = 0; i < torch_params.size(); ++i) {
      const auto& st = static_cast<const torch::optim::AdamParamState&>(
          *adam.state().at(c10::guts::to_string(torch_params[i].unsafeGetTensorImpl())));
      const double em = rel_err(dadam.m.data() + off, st.exp_avg());
      const double ev = rel_err(dadam.v.data() + off, st.exp_avg_sq());
      EXPECT_LE(em, kTolMoments) << "exp_avg, tensor " << i << ", " << at;
      EXPECT_LE(ev, kTolMoments) << "exp_avg_sq, tensor " << i << ", " << at;
      worst_m = std::max(worst_m, em);
      worst_v = std::max(worst_v, ev);
      off += static_cast<size_t>(torch_params[i].numel());
    }
  }
  std::printf(
      "[ worst    ] after 10 steps: max |p_dense - p_torch| %.2e; moments relative to torch's: m %.2e, v "
      "%.2e\n",
      worst, worst_m, worst_v);
}

TEST(DenseAdam, SizeMismatchThrows) {
  nn::DenseAdam opt(5, {});
  std::vector<float> p(5), g(4);
  EXPECT_THROW(opt.step(p, g), std::invalid_argument);
  std::vector<float> p6(6), g6(6);
  EXPECT_THROW(opt.step(p6, g6), std::invalid_argument);
  EXPECT_EQ(opt.steps, 0);
}

// ---- polyak_average ---------------------------------------------------------------------------------------

TEST(DensePolyak, MatchesPolyakUpdate) {
  for (double tau : {0.005, 0.3, 1.0}) {
    auto target = make_mlp(5, {16, 16}, 2, nn::Activation::ReLU, 21);
    auto source = make_mlp(5, {16, 16}, 2, nn::Activation::ReLU, 22);
    auto flat_target_m = make_mlp(5, {16, 16}, 2, nn::Activation::ReLU, 21);
    auto flat_source_m = make_mlp(5, {16, 16}, 2, nn::Activation::ReLU, 22);
    const auto dense = make_dense(5, {16, 16}, 2, nn::Activation::ReLU);
    nn::FlatParams ft(*flat_target_m, dense.tensor_sizes()), fs(*flat_source_m, dense.tensor_sizes());
    nn::polyak_update(*target, *source, tau);
    nn::polyak_average(ft.values(), fs.values(), tau);
    EXPECT_LT(max_abs_diff(ft.values(), concat(values_of(*target))), 1e-7) << "tau " << tau;
    EXPECT_EQ(max_abs_diff(fs.values(), concat(values_of(*source))), 0.0) << "source unchanged";
  }
  std::vector<float> a(4), b(5);
  EXPECT_THROW(nn::polyak_average(a, b, 0.1), std::invalid_argument);
}

// ---- FlatParams -------------------------------------------------------------------------------------------

TEST(FlatParams, SharesMemoryWithTheModuleAndKeepsValues) {
  auto mlp = make_mlp(4, {8, 6}, 3, nn::Activation::Tanh, 31);
  const auto before = concat(values_of(*mlp));
  const auto names_before = mlp->named_parameters().keys();
  const auto dense = make_dense(4, {8, 6}, 3, nn::Activation::Tanh);
  nn::FlatParams flat(*mlp, dense.tensor_sizes());
  ASSERT_EQ(flat.size(), before.size());
  EXPECT_EQ(max_abs_diff(flat.values(), before), 0.0);
  EXPECT_EQ(max_abs_diff(concat(values_of(*mlp)), before), 0.0);
  EXPECT_EQ(mlp->named_parameters().keys(), names_before);
  // Every parameter is a view into values(), in layout order, contiguous and requiring grad as before.
  size_t off = 0;
  for (const auto& p : mlp->parameters()) {
    EXPECT_EQ(p.data_ptr<float>(), flat.data() + off);
    EXPECT_TRUE(p.is_contiguous());
    EXPECT_TRUE(p.requires_grad());
    off += static_cast<size_t>(p.numel());
  }
  // Writing the span changes the module, and the other way round.
  auto params = mlp->parameters();
  flat.values()[0] = 42.0f;
  flat.values()[flat.size() - 1] = -7.0f;
  EXPECT_EQ(params.front().view(-1)[0].item<float>(), 42.0f);
  EXPECT_EQ(params.back().view(-1)[params.back().numel() - 1].item<float>(), -7.0f);
  {
    torch::NoGradGuard no_grad;
    params[2].fill_(0.5f);  // linear1.weight
  }
  const size_t w1_off = 8 * 4 + 8;
  EXPECT_EQ(flat.values()[w1_off], 0.5f);
  EXPECT_EQ(flat.values()[w1_off + 6 * 8 - 1], 0.5f);
  EXPECT_NE(flat.values()[w1_off + 6 * 8], 0.5f);  // linear1.bias untouched
  // The module's forward reads the buffer.
  const auto x = torch::randn({3, 4});
  nn::DenseTape tape;
  const float* y = dense.forward(flat.data(), x.data_ptr<float>(), 3, tape);
  EXPECT_LE(rel_err(y, mlp->forward(x).detach()), kTol);
}

TEST(FlatParams, RequiresGradOffIsKept) {
  auto mlp = make_mlp(4, {8}, 1, nn::Activation::ReLU, 32);
  for (auto& p : mlp->parameters()) p.requires_grad_(false);
  nn::FlatParams flat(*mlp, make_dense(4, {8}, 1, nn::Activation::ReLU).tensor_sizes());
  for (const auto& p : mlp->parameters()) EXPECT_FALSE(p.requires_grad());
}

TEST(FlatParams, SaveAndLoadModuleRoundTripIntoAFlattenedModule) {
  const auto dense = make_dense(4, {8, 6}, 3, nn::Activation::ReLU);
  auto src = make_mlp(4, {8, 6}, 3, nn::Activation::ReLU, 33);
  auto dst = make_mlp(4, {8, 6}, 3, nn::Activation::ReLU, 34);
  nn::FlatParams flat_src(*src, dense.tensor_sizes());
  nn::FlatParams flat_dst(*dst, dense.tensor_sizes());
  Archive ar;
  nn::save_module(ar, "net", *src);  // written from a flattened module
  const Archive back = Archive::deserialize(ar.serialize());
  const float* buffer = flat_dst.data();
  nn::load_module(back, "net", *dst);
  EXPECT_EQ(flat_dst.data(), buffer);
  EXPECT_EQ(max_abs_diff(flat_dst.values(), flat_src.values()), 0.0) << "load_module must write the buffer";
  size_t off = 0;
  for (const auto& p : dst->parameters()) {
    EXPECT_EQ(p.data_ptr<float>(), flat_dst.data() + off);
    off += static_cast<size_t>(p.numel());
  }
  // A plain (never flattened) module reads the checkpoint of a flattened one, and the other way round.
  auto plain = make_mlp(4, {8, 6}, 3, nn::Activation::ReLU, 35);
  nn::load_module(back, "net", *plain);
  EXPECT_EQ(max_abs_diff(concat(values_of(*plain)), flat_src.values()), 0.0);
  auto plain2 = make_mlp(4, {8, 6}, 3, nn::Activation::ReLU, 36);
  Archive ar2;
  nn::save_module(ar2, "net", *plain2);
  nn::load_module(ar2, "net", *dst);
  EXPECT_EQ(max_abs_diff(flat_dst.values(), concat(values_of(*plain2))), 0.0);
  // hard_update into a flattened module writes the buffer too.
  nn::hard_update(*dst, *src);
  EXPECT_EQ(max_abs_diff(flat_dst.values(), flat_src.values()), 0.0);
}

TEST(FlatParams, LayoutMismatchIsALogicError) {
  auto mlp = make_mlp(4, {8}, 2, nn::Activation::ReLU, 37);
  const auto ok = make_dense(4, {8}, 2, nn::Activation::ReLU).tensor_sizes();
  const auto before = concat(values_of(*mlp));
  auto flatten = [&mlp](const std::vector<std::vector<int64_t>>& layout) { nn::FlatParams f(*mlp, layout); };
  EXPECT_THROW(flatten(make_dense(4, {9}, 2, nn::Activation::ReLU).tensor_sizes()), std::logic_error);
  EXPECT_THROW(flatten(make_dense(4, {8, 8}, 2, nn::Activation::ReLU).tensor_sizes()), std::logic_error);
  EXPECT_THROW(flatten(make_dense(5, {8}, 2, nn::Activation::ReLU).tensor_sizes()), std::logic_error);
  auto transposed = ok;
  std::swap(transposed[0][0], transposed[0][1]);  // [4, 8] instead of [8, 4]: same count, other shape
  EXPECT_THROW(flatten(transposed), std::logic_error);
  EXPECT_THROW(flatten(nn::repeat_layout(ok, 2)), std::logic_error);
  EXPECT_EQ(max_abs_diff(concat(values_of(*mlp)), before), 0.0) << "a refused layout changes nothing";
  EXPECT_NO_THROW(flatten(ok));
}

TEST(FlatParams, RepeatLayoutRepeatsInOrder) {
  const auto l = make_dense(3, {4}, 1, nn::Activation::ReLU).tensor_sizes();
  const auto r = nn::repeat_layout(l, 2);
  ASSERT_EQ(r.size(), 2 * l.size());
  for (size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r[i], l[i % l.size()]);
  EXPECT_TRUE(nn::repeat_layout(l, 0).empty());
}

// ---- DenseAdam checkpoints --------------------------------------------------------------------------------

void fill_random(nn::DenseAdam& opt, uint64_t seed) {
  auto gen = nn::make_generator(seed);
  const auto n = static_cast<int64_t>(opt.m.size());
  const auto m = torch::randn({n}, gen), v = torch::rand({n}, gen);
  opt.m = to_vector(m);
  opt.v = to_vector(v);
}

TEST(DenseAdamCheckpoint, RoundTripKeepsMomentsAndSteps) {
  auto mlp = make_mlp(5, {16, 16}, 4, nn::Activation::ReLU, 41);
  const auto dense = make_dense(5, {16, 16}, 4, nn::Activation::ReLU);
  nn::FlatParams flat(*mlp, dense.tensor_sizes());
  nn::DenseAdam opt(flat.size(), {1e-3, 0.9, 0.999, 1e-7});
  fill_random(opt, 42);
  opt.steps = 7;
  Archive ar;
  nn::save_dense_adam(ar, "opt", mlp->parameters(), opt);
  const Archive back = Archive::deserialize(ar.serialize());
  nn::DenseAdam loaded(flat.size(), opt.spec);
  fill_random(loaded, 43);  // overwritten by the load
  nn::load_dense_adam(back, "opt", mlp->parameters(), loaded);
  EXPECT_EQ(loaded.steps, 7);
  EXPECT_EQ(loaded.m, opt.m);
  EXPECT_EQ(loaded.v, opt.v);
}

TEST(DenseAdamCheckpoint, AtStepZeroLoadsAsFresh) {
  auto mlp = make_mlp(5, {16}, 2, nn::Activation::ReLU, 44);
  nn::FlatParams flat(*mlp, make_dense(5, {16}, 2, nn::Activation::ReLU).tensor_sizes());
  nn::DenseAdam opt(flat.size(), {});
  Archive ar;
  nn::save_dense_adam(ar, "opt", mlp->parameters(), opt);
  nn::DenseAdam loaded(flat.size(), {});
  fill_random(loaded, 45);
  loaded.steps = 3;
  nn::load_dense_adam(ar, "opt", mlp->parameters(), loaded);
  EXPECT_EQ(loaded.steps, 0);
  EXPECT_EQ(loaded.m, std::vector<float>(flat.size(), 0.0f));
  EXPECT_EQ(loaded.v, std::vector<float>(flat.size(), 0.0f));
  // A fresh torch::optim::Adam (no state yet) is the same record.
  auto adam = nn::make_adam(mlp->parameters(), {});
  Archive ar2;
  nn::save_optimizer(ar2, "opt", *adam);
  fill_random(loaded, 46);
  nn::load_dense_adam(ar2, "opt", mlp->parameters(), loaded);
  EXPECT_EQ(loaded.steps, 0);
  EXPECT_EQ(loaded.m, std::vector<float>(flat.size(), 0.0f));
}

void set_grads(std::vector<torch::Tensor>& params, const std::vector<torch::Tensor>& g) {
  for (size_t i = 0; i < params.size(); ++i) params[i].mutable_grad() = g[i].clone();
}

// "Old checkpoints resume": torch::optim::Adam over a plain module, 3 steps, checkpointed; the engine loads the
// module and the optimiser and takes step 4 as torch does.
TEST(DenseAdamCheckpoint, TorchAdamCheckpointResumesOnTheEngine) {
  const nn::AdamSpec spec{1e-3, 0.9, 0.999, 1e-7};
  auto old = make_mlp(5, {16, 16}, 4, nn::Activation::ReLU, 51);
  auto old_params = old->parameters();
  auto adam = nn::make_adam(old_params, spec);
  auto gen = nn::make_generator(52);
  auto draw = [&] {
    std::vector<torch::Tensor> g;
    for (const auto& p : old_params) g.push_back(random_grad(p, gen));
    return g;
  };
  for (int s = 0; s < 3; ++s) {
    set_grads(old_params, draw());
    adam->step();
  }
  Archive ar;
  nn::save_module(ar, "net", *old);
  nn::save_optimizer(ar, "opt", *adam);
  const Archive back = Archive::deserialize(ar.serialize());

  auto mlp = make_mlp(5, {16, 16}, 4, nn::Activation::ReLU, 53);
  const auto dense = make_dense(5, {16, 16}, 4, nn::Activation::ReLU);
  nn::FlatParams flat(*mlp, dense.tensor_sizes());
  nn::load_module(back, "net", *mlp);
  nn::DenseAdam dadam(flat.size(), {spec.lr, spec.beta1, spec.beta2, spec.eps});
  nn::load_dense_adam(back, "opt", mlp->parameters(), dadam);
  EXPECT_EQ(dadam.steps, 3);
  EXPECT_EQ(max_abs_diff(flat.values(), concat(old_params)), 0.0);

  for (int s = 0; s < 2; ++s) {  // steps 4 and 5
    const auto g = draw();
    set_grads(old_params, g);
    adam->step();
    dadam.step(flat.values(), concat(g));
    const double d = max_abs_diff(flat.values(), concat(old_params));
    EXPECT_LT(d, 1e-6) << "step " << 4 + s;
    std::printf("[ worst    ] resumed torch checkpoint, step %d: max |p_dense - p_torch| %.2e\n", 4 + s, d);
  }
}

// And the other way round: an engine checkpoint resumes on torch::optim::Adam.
TEST(DenseAdamCheckpoint, EngineCheckpointResumesOnTorchAdam) {
  const nn::DenseAdamSpec spec{3e-4, 0.9, 0.999, 1e-8};
  auto mlp = make_mlp(6, {32}, 2, nn::Activation::Tanh, 61);
  const auto dense = make_dense(6, {32}, 2, nn::Activation::Tanh);
  nn::FlatParams flat(*mlp, dense.tensor_sizes());
  nn::DenseAdam dadam(flat.size(), spec);
  auto params = mlp->parameters();
  auto gen = nn::make_generator(62);
  auto draw = [&] {
    std::vector<torch::Tensor> g;
    for (const auto& p : params) g.push_back(random_grad(p, gen));
    return g;
  };
  for (int s = 0; s < 3; ++s) dadam.step(flat.values(), concat(draw()));
  Archive ar;
  nn::save_module(ar, "net", *mlp);
  nn::save_dense_adam(ar, "opt", params, dadam);
  const Archive back = Archive::deserialize(ar.serialize());

  auto plain = make_mlp(6, {32}, 2, nn::Activation::Tanh, 63);
  auto plain_params = plain->parameters();
  nn::load_module(back, "net", *plain);
  auto adam = nn::make_adam(plain_params, {spec.lr, spec.beta1, spec.beta2, spec.eps});
  nn::load_optimizer(back, "opt", *adam);
  const auto g = draw();
  set_grads(plain_params, g);
  adam->step();
  dadam.step(flat.values(), concat(g));
  EXPECT_LT(max_abs_diff(flat.values(), concat(plain_params)), 1e-6);
}

TEST(DenseAdamCheckpoint, OtherArchitectureIsACheckpointError) {
  auto trained = [](const std::vector<int>& hidden) {
    auto m = make_mlp(5, hidden, 2, nn::Activation::ReLU, 71);
    auto params = m->parameters();
    auto adam = nn::make_adam(params, {});
    for (auto& p : params) p.mutable_grad() = torch::ones_like(p);
    adam->step();
    Archive ar;
    nn::save_optimizer(ar, "opt", *adam);
    return ar;
  };
  auto mlp = make_mlp(5, {16}, 2, nn::Activation::ReLU, 72);
  nn::FlatParams flat(*mlp, make_dense(5, {16}, 2, nn::Activation::ReLU).tensor_sizes());
  nn::DenseAdam opt(flat.size(), {});
  EXPECT_NO_THROW(nn::load_dense_adam(trained({16}), "opt", mlp->parameters(), opt));
  EXPECT_EQ(opt.steps, 1);
  // Same number of tensors, other sizes; another number of tensors; another optimiser's key.
  EXPECT_THROW(nn::load_dense_adam(trained({12}), "opt", mlp->parameters(), opt), CheckpointError);
  EXPECT_THROW(nn::load_dense_adam(trained({16, 16}), "opt", mlp->parameters(), opt), CheckpointError);
  EXPECT_THROW(nn::load_dense_adam(trained({16}), "other", mlp->parameters(), opt), CheckpointError);
  // A DenseAdam checkpoint over another architecture, too.
  auto big = make_mlp(5, {12}, 2, nn::Activation::ReLU, 73);
  nn::FlatParams flat_big(*big, make_dense(5, {12}, 2, nn::Activation::ReLU).tensor_sizes());
  nn::DenseAdam big_opt(flat_big.size(), {});
  big_opt.step(flat_big.values(), std::vector<float>(flat_big.size(), 1.0f));
  Archive ar;
  nn::save_dense_adam(ar, "opt", big->parameters(), big_opt);
  EXPECT_THROW(nn::load_dense_adam(ar, "opt", mlp->parameters(), opt), CheckpointError);
  EXPECT_EQ(opt.steps, 1) << "a refused checkpoint leaves the optimiser as it was";
}

}  // namespace

// ---- the one tanh of finerl's networks, and gradients accumulated into one flat buffer

TEST(FastTanh, MatchesTorchTanhAndItsGradient) {
  auto gen = nn::make_generator(21);
  const auto x0 = torch::randn({37, 300}, gen) * 4.0;  // saturated units included
  auto x1 = x0.clone().requires_grad_(true), x2 = x0.clone().requires_grad_(true);
  const auto g = torch::randn({37, 300}, gen);
  const auto y1 = nn::fast_tanh(x1), y2 = torch::tanh(x2);
  const double forward = (y1 - y2).abs().max().item<double>();
  EXPECT_LE(forward, 5e-7) << "fast_tanh vs torch::tanh";  // a few ulp of values near 1
  y1.backward(g);
  y2.backward(g);
  const double backward = (x1.grad() - x2.grad()).abs().max().item<double>();
  EXPECT_LE(backward, 1e-6 * g.abs().max().item<double>()) << "d tanh";
  std::printf("[ worst    ] fast_tanh vs torch::tanh: forward %.3g, backward %.3g\n", forward, backward);
  // The engine's tanh_array is the same function, bit for bit.
  std::vector<float> y(static_cast<size_t>(x0.numel()));
  nn::tanh_array(x0.contiguous().data_ptr<float>(), y.data(), y.size());
  EXPECT_EQ(max_abs_diff(y, to_vector(y1)), 0.0);
  // Under no-grad (acting, targets) it needs no graph.
  torch::NoGradGuard no_grad;
  EXPECT_FALSE(nn::fast_tanh(x0).requires_grad());
}

TEST(FlatGrads, BackwardAccumulatesInPlaceIntoTheBuffer) {
  nn::MlpSpec spec;
  spec.in = 5;
  spec.hidden = {7, 3};
  spec.out = 2;
  spec.activation = nn::Activation::Tanh;
  auto gen = nn::make_generator(3);
  nn::Mlp flat(spec, gen), ref(spec, gen);
  nn::hard_update(*ref, *flat);
  const nn::DenseMlp dense({5, {7, 3}, 2, nn::Activation::Tanh});
  nn::FlatParams values(*flat, dense.tensor_sizes());
  auto grads = nn::attach_flat_grads(*flat);
  ASSERT_EQ(grads.numel(), static_cast<int64_t>(dense.size()));
  const auto x = torch::randn({11, 5}, gen);
  for (int pass = 1; pass <= 2; ++pass) {  // the second backward adds onto the first
    flat->forward(x).pow(2).sum().backward();
    ref->forward(x).pow(2).sum().backward();
    std::vector<torch::Tensor> ref_grads;
    for (const auto& p : ref->parameters()) ref_grads.push_back(p.grad());
    const auto want = concat(ref_grads);
    EXPECT_LE(max_abs_diff(to_vector(grads), want), 1e-6) << "pass " << pass;
    // Every .grad() is still a view into the buffer (nothing was re-allocated).
    int64_t off = 0;
    for (const auto& p : flat->parameters()) {
      EXPECT_EQ(p.grad().data_ptr<float>(), grads.data_ptr<float>() + off);
      off += p.numel();
    }
  }
  grads.zero_();
  for (const auto& p : flat->parameters()) EXPECT_EQ(p.grad().abs().sum().item<float>(), 0.0f);
}

TEST(FlatParams, ATensorListWithAFreeTensorIsOneBuffer) {
  // PPO's case: an actor's parameters, then a free log-std tensor, in one buffer.
  nn::MlpSpec spec;
  spec.in = 3;
  spec.hidden = {4};
  spec.out = 2;
  auto gen = nn::make_generator(5);
  nn::Mlp actor(spec, gen);
  auto log_std = torch::full({2}, -0.5).requires_grad_(true);
  auto params = actor->parameters();
  params.push_back(log_std);
  auto layout = nn::DenseMlp({3, {4}, 2, nn::Activation::Tanh}).tensor_sizes();
  layout.push_back({2});
  const auto before = concat(params);
  nn::FlatParams flat(params, layout);
  EXPECT_EQ(max_abs_diff(flat.values(), before), 0.0);
  flat.values().back() = 1.25f;  // the last entry is log_std[1]
  EXPECT_EQ(log_std[1].item<float>(), 1.25f);
  auto grads = nn::attach_flat_grads(params);
  (log_std * 3.0).sum().backward();
  EXPECT_EQ(grads[grads.numel() - 1].item<float>(), 3.0f);
}
