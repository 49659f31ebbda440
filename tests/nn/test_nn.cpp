#include <gtest/gtest.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "finerl/nn/allocator.hpp"
#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/mlp.hpp"
#include "finerl/nn/optim.hpp"
#include "finerl/nn/threads.hpp"

using namespace finerl;

TEST(Mlp, ShapesAndActivation) {
  nn::Mlp mlp(nn::MlpSpec{.in = 5, .hidden = {16, 8}, .out = 3});
  auto y = mlp->forward(torch::randn({7, 5}));
  EXPECT_EQ(y.sizes(), (std::vector<int64_t>{7, 3}));
  EXPECT_EQ(mlp->parameters().size(), 6u);
}

TEST(Mlp, NormcGivesUnitRowNormsAndZeroBias) {
  torch::manual_seed(0);
  nn::Mlp mlp(nn::MlpSpec{.in = 10, .hidden = {32}, .out = 4, .head_gain = 0.5});
  const auto params = mlp->named_parameters();
  const auto w0 = params["linear0.weight"];
  EXPECT_TRUE(torch::allclose(w0.pow(2).sum(1).sqrt(), torch::ones({32}), 1e-5, 1e-5));
  const auto w1 = params["linear1.weight"];
  EXPECT_TRUE(torch::allclose(w1.pow(2).sum(1).sqrt(), torch::full({4}, 0.5), 1e-5, 1e-5));
  EXPECT_EQ(params["linear0.bias"].abs().sum().item<float>(), 0.0f);
}

TEST(Mlp, ParseErrorsNameTheValue) {
  try {
    nn::parse_activation("sigmoid");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sigmoid"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("tanh, relu"), std::string::npos);
  }
}

TEST(Optim, PolyakAndHardUpdate) {
  nn::Mlp a(nn::MlpSpec{.in = 3, .hidden = {4}, .out = 1});
  nn::Mlp b(nn::MlpSpec{.in = 3, .hidden = {4}, .out = 1});
  const auto a0 = a->parameters()[0].clone();
  const auto b0 = b->parameters()[0].clone();
  nn::polyak_update(*a, *b, 0.25);
  EXPECT_TRUE(torch::allclose(a->parameters()[0], 0.75 * a0 + 0.25 * b0));
  nn::hard_update(*a, *b);
  EXPECT_TRUE(torch::equal(a->parameters()[0], b->parameters()[0]));
}

TEST(Optim, AdamEpsIsConfigurable) {
  nn::Mlp a(nn::MlpSpec{.in = 3, .hidden = {4}, .out = 1});
  auto opt = nn::make_adam(a->parameters(), {.lr = 1e-3, .eps = 1e-7});
  const auto& o = static_cast<const torch::optim::AdamOptions&>(opt->defaults());
  EXPECT_DOUBLE_EQ(o.eps(), 1e-7);
  EXPECT_DOUBLE_EQ(o.lr(), 1e-3);
}

TEST(Io, ModuleOptimizerGeneratorRoundTrip) {
  nn::Mlp a(nn::MlpSpec{.in = 3, .hidden = {4}, .out = 2});
  auto opt = nn::make_adam(a->parameters(), {});
  auto loss = a->forward(torch::randn({5, 3})).pow(2).sum();
  loss.backward();
  opt->step();
  auto gen = nn::make_generator(42);
  torch::randn({3}, gen);
  Archive ar;
  nn::save_module(ar, "net", *a);
  nn::save_optimizer(ar, "opt", *opt);
  nn::save_generator(ar, "gen", gen);
  const auto expected_next = torch::randn({4}, gen);

  const Archive back = Archive::deserialize(ar.serialize());
  nn::Mlp b(nn::MlpSpec{.in = 3, .hidden = {4}, .out = 2});
  auto opt_b = nn::make_adam(b->parameters(), {});
  nn::load_module(back, "net", *b);
  nn::load_optimizer(back, "opt", *opt_b);
  auto gen_b = nn::make_generator(7);
  nn::load_generator(back, "gen", gen_b);
  for (size_t i = 0; i < a->parameters().size(); ++i)
    EXPECT_TRUE(torch::equal(a->parameters()[i], b->parameters()[i]));
  EXPECT_TRUE(torch::equal(torch::randn({4}, gen_b), expected_next));

  // The same update applied to both continues identically (optimiser moments restored).
  auto x = torch::randn({5, 3});
  for (auto* p : {&a, &b}) {
    auto& net = *p;
    auto& o = (p == &a) ? opt : opt_b;
    o->zero_grad();
    net->forward(x).pow(2).sum().backward();
    o->step();
  }
  for (size_t i = 0; i < a->parameters().size(); ++i)
    EXPECT_TRUE(torch::equal(a->parameters()[i], b->parameters()[i]));
}

TEST(Io, ArchitectureMismatchIsACheckpointError) {
  nn::Mlp a(nn::MlpSpec{.in = 3, .hidden = {4}, .out = 2});
  Archive ar;
  nn::save_module(ar, "net", *a);
  nn::Mlp b(nn::MlpSpec{.in = 3, .hidden = {8}, .out = 2});
  EXPECT_THROW(nn::load_module(ar, "net", *b), CheckpointError);
  EXPECT_THROW(nn::load_module(ar, "missing", *b), CheckpointError);
}

TEST(Threads, ConfigureSetsTorchToOneThread) {
  const auto info = nn::configure_threads(2);
  EXPECT_EQ(info.torch_intra_op, 1);
  if (info.blas >= 0) {
    EXPECT_EQ(info.blas, 2);
  }
  EXPECT_FALSE(info.describe().empty());
}

TEST(CpuKernels, AutoModeSwitchesOnlyOnAmdAvx512AndGemmIsCorrect) {
  // FINERL_CPU_KERNELS unset = auto: LibTorch's AVX-512 kernels on an AMD CPU with AVX-512, OpenBLAS's too unless
  // OPENBLAS_CORETYPE is set; elsewhere nothing changes.
  if (std::getenv("FINERL_CPU_KERNELS") != nullptr) GTEST_SKIP() << "FINERL_CPU_KERNELS is set";
  const char* aten_before = std::getenv("ATEN_CPU_CAPABILITY");
  const bool pinned = std::getenv("OPENBLAS_CORETYPE") != nullptr;
  const auto info = nn::configure_cpu_kernels();
  EXPECT_EQ(info.mode, "auto");
  const bool amd_avx512 = info.avx512 && __builtin_cpu_is("amd");
  if (!amd_avx512 || pinned) {
    EXPECT_EQ(info.blas_core, info.blas_core_before);
  }
  if (aten_before != nullptr) {
    EXPECT_EQ(info.aten, aten_before);
  } else {
    EXPECT_EQ(info.aten, amd_avx512 ? "avx512" : "");
  }
  EXPECT_EQ(nn::configure_cpu_kernels().describe(), info.describe());  // a second call changes nothing
  EXPECT_EQ(nn::current_cpu_kernels().blas_core, info.blas_core);
  EXPECT_NE(info.describe().find("CPU kernels auto"), std::string::npos) << info.describe();
  // sgemm against a double-precision loop, with sizes that are not multiples of any kernel's blocking.
  const int64_t m = 301, k = 259, n = 131;
  auto gen = nn::make_generator(11);
  const auto a = torch::randn({m, k}, gen, torch::kFloat32);
  const auto b = torch::randn({k, n}, gen, torch::kFloat32);
  const auto c = torch::mm(a, b).contiguous();
  const auto* pa = a.data_ptr<float>();
  const auto* pb = b.data_ptr<float>();
  const auto* pc = c.data_ptr<float>();
  double worst = 0.0;
  for (int64_t i = 0; i < m; ++i)
    for (int64_t j = 0; j < n; ++j) {
      double ref = 0.0;
      for (int64_t l = 0; l < k; ++l) ref += static_cast<double>(pa[i * k + l]) * pb[l * n + j];
      worst = std::max(worst, std::abs(ref - pc[i * n + j]) / std::sqrt(static_cast<double>(k)));
    }
  EXPECT_LT(worst, 1e-4);  // fp32 rounding of k products of N(0, 1) factors: ~1e-6 * sqrt(k)
  const auto aten = nn::current_threads().aten_capability;
  EXPECT_TRUE(aten == "AVX2" || aten == "AVX512" || aten == "DEFAULT") << aten;
}

TEST(Mlp, GeneratorMakesInitReproducibleAndLeavesGlobalStreamAlone) {
  for (auto init : {nn::Init::Normc, nn::Init::TorchDefault}) {
    torch::manual_seed(3);
    const auto global_next = torch::randn({3});
    torch::manual_seed(3);
    nn::Mlp a(nn::MlpSpec{.in = 4, .hidden = {8}, .out = 2, .init = init}, nn::make_generator(5));
    EXPECT_TRUE(torch::equal(torch::randn({3}), global_next));  // global generator untouched
    nn::Mlp b(nn::MlpSpec{.in = 4, .hidden = {8}, .out = 2, .init = init}, nn::make_generator(5));
    nn::Mlp c(nn::MlpSpec{.in = 4, .hidden = {8}, .out = 2, .init = init}, nn::make_generator(6));
    EXPECT_TRUE(torch::equal(a->parameters()[0], b->parameters()[0]));
    EXPECT_FALSE(torch::equal(a->parameters()[0], c->parameters()[0]));
    if (init == nn::Init::TorchDefault) {
      EXPECT_LE(a->parameters()[0].abs().max().item<float>(), 0.5f);  // 1/sqrt(fan_in = 4)
    }
  }
}

#if defined(__GLIBC__)
TEST(Allocator, BlocksOfSeveralMegabytesComeFromTheHeapAndStayThere) {
  const auto info = nn::configure_allocator();
  ASSERT_TRUE(info.applied);
  EXPECT_EQ(info.mmap_threshold, 32L << 20);
  const size_t bytes = 8u << 20;  // an activation of 8k states x 256 units: glibc's default would mmap it
  const auto before = mallinfo2();
  auto* p = static_cast<char*>(std::malloc(bytes));
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, bytes);
  EXPECT_EQ(mallinfo2().hblks, before.hblks) << "the block was mmapped";
  std::free(p);
  // Not trimmed: the freed block is still part of the heap for the next update.
  EXPECT_GE(mallinfo2().arena, bytes);
  EXPECT_GE(mallinfo2().fordblks, bytes);
}
#endif
