// The policy description's writers (algo/policy_export.hpp), torch-free: a generated header compiled with the
// system compiler computes what policy_forward computes, its AR(1) behaviour noise has the process's
// statistics, the JSON holds every number exactly, and bad descriptions / options are refused naming the field.
// (test_agents checks every exportable agent's description against the agent itself.)
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "finerl/algo/policy.hpp"
#include "finerl/algo/policy_export.hpp"
#include "finerl/core/error.hpp"
#include "policy/header_check.hpp"

using namespace finerl;

namespace {

// A random network obs_dim -> hidden... -> act_dim with the given options.
PolicyDescription random_policy(int obs_dim, std::vector<int> hidden, int act_dim, PolicyActivation act,
                                unsigned seed, bool layer_norm = false) {
  std::mt19937 gen(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  PolicyDescription p;
  p.algo = "test";
  p.obs_dim = obs_dim;
  p.act_dim = act_dim;
  int in = obs_dim;
  hidden.push_back(act_dim);
  for (size_t l = 0; l < hidden.size(); ++l) {
    PolicyLayer L;
    L.in = in;
    L.out = hidden[l];
    const float scale = 1.0f / std::sqrt(static_cast<float>(in));
    for (int k = 0; k < L.in * L.out; ++k) L.weight.push_back(scale * n(gen));
    for (int k = 0; k < L.out; ++k) L.bias.push_back(0.1f * n(gen));
    const bool head = l + 1 == hidden.size();
    L.activation = head ? PolicyActivation::None : act;
    if (layer_norm && !head)
      for (int k = 0; k < L.out; ++k) {
        L.norm_gain.push_back(1.0f + 0.1f * n(gen));
        L.norm_bias.push_back(0.1f * n(gen));
      }
    p.layers.push_back(std::move(L));
    in = hidden[l];
  }
  return p;
}

std::vector<float> random_obs(int n, int dim, unsigned seed, float scale) {
  std::mt19937 gen(seed);
  std::normal_distribution<float> d(0.0f, scale);
  std::vector<float> v(static_cast<size_t>(n * dim));
  for (float& x : v) x = d(gen);
  return v;
}

std::vector<float> reference(const PolicyDescription& p, const std::vector<float>& obs) {
  const size_t n = obs.size() / static_cast<size_t>(p.obs_dim);
  std::vector<float> out(n * static_cast<size_t>(p.act_dim));
  for (size_t k = 0; k < n; ++k)
    policy_forward(p, &obs[k * static_cast<size_t>(p.obs_dim)], &out[k * static_cast<size_t>(p.act_dim)]);
  return out;
}

void expect_near_all(const std::vector<float>& got, const std::vector<float>& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) ASSERT_NEAR(got[i], want[i], tol) << "entry " << i;
}

}  // namespace

TEST(PolicyHeader, ForwardEqualsTheReferenceWithNormaliserTanhAndRescaling) {
  auto p = random_policy(5, {16, 8}, 3, PolicyActivation::Tanh, 1);
  p.normalizer = PolicyNormalizer{{0.5, -1.0, 0.0, 2.0, 0.1}, {1.0, 4.0, 0.25, 9.0, 1e-3}, 3.0, 1e-8};
  p.output = PolicyOutput::Tanh;
  p.mean_clamp = 2.0;
  p.rescale = true;
  p.low = {-2.0f, 0.0f, -0.5f};
  p.high = {2.0f, 1.0f, 3.0f};
  p.env = "Test";
  p.control_period = 0.01;
  const auto dir = test::scratch_dir("policy_header_a");
  HeaderOptions opts;
  opts.name_space = "robot::policy";
  test::write_text(dir / "p.hpp", policy_header(p, opts));
  ASSERT_TRUE(test::compile_driver(dir / "p.hpp", "robot::policy", dir / "driver"));
  // Large observations reach the normaliser's clip, large outputs the mean clamp.
  const auto obs = random_obs(200, 5, 2, 3.0f);
  const auto want = reference(p, obs);
  expect_near_all(test::run_driver(dir / "driver", obs, dir), want, 1e-5);
  // The outputs cover the rescaled box, not [-1, 1].
  float hi = -1e9f;
  for (size_t k = 2; k < want.size(); k += 3) hi = std::max(hi, want[k]);
  EXPECT_GT(hi, 1.0f);
}

// The env's observation scaling (env.velocity_scale) comes first: the policy of raw observation s equals the
// unscaled policy of s * obs_scale, and the header computes the same, normaliser included.
TEST(PolicyHeader, ObservationScaleIsAppliedFirst) {
  auto p = random_policy(4, {8}, 2, PolicyActivation::Tanh, 11);
  p.normalizer = PolicyNormalizer{{0.5, -1.0, 0.0, 2.0}, {1.0, 4.0, 0.25, 9.0}, 3.0, 1e-8};
  auto scaled = p;
  scaled.obs_scale = {1.0, 1.0, 0.1, 0.1};
  const auto obs = random_obs(100, 4, 12, 5.0f);
  std::vector<float> pre = obs;
  for (size_t k = 0; k < pre.size(); ++k)
    pre[k] = static_cast<float>(static_cast<double>(obs[k]) * scaled.obs_scale[k % 4]);
  const auto want = reference(p, pre);
  EXPECT_EQ(reference(scaled, obs), want);
  EXPECT_NE(reference(p, obs), want);  // the scale matters on these inputs
  const auto dir = test::scratch_dir("policy_header_scale");
  test::write_text(dir / "p.hpp", policy_header(scaled, {}));
  ASSERT_TRUE(test::compile_driver(dir / "p.hpp", "finerl_policy", dir / "driver"));
  expect_near_all(test::run_driver(dir / "driver", obs, dir), want, 1e-5);
  // And without a normaliser: the scaled input goes straight into the first layer.
  auto plain = scaled;
  plain.normalizer.reset();
  p.normalizer.reset();
  const auto want_plain = reference(p, pre);
  EXPECT_EQ(reference(plain, obs), want_plain);
  test::write_text(dir / "q.hpp", policy_header(plain, {}));
  ASSERT_TRUE(test::compile_driver(dir / "q.hpp", "finerl_policy", dir / "driver_q"));
  expect_near_all(test::run_driver(dir / "driver_q", obs, dir), want_plain, 1e-5);
}

TEST(PolicyHeader, ForwardEqualsTheReferenceWithLayerNormReluAndClip) {
  auto p = random_policy(7, {12, 10}, 4, PolicyActivation::ReLU, 3, /*layer_norm=*/true);
  p.output = PolicyOutput::Clip;
  const auto dir = test::scratch_dir("policy_header_b");
  test::write_text(dir / "p.hpp", policy_header(p, {}));
  ASSERT_TRUE(test::compile_driver(dir / "p.hpp", "finerl_policy", dir / "driver"));
  const auto obs = random_obs(200, 7, 4, 2.0f);
  const auto want = reference(p, obs);
  expect_near_all(test::run_driver(dir / "driver", obs, dir), want, 1e-5);
  int clipped = 0;
  for (float a : want) clipped += std::abs(a) == 1.0f;
  EXPECT_GT(clipped, 0);  // the clip was exercised
}

TEST(PolicyHeader, Ar1BehaviourHasTheProcessStatisticsAndIsSeeded) {
  // A zero network: the behaviour action is the noise itself.
  auto p = random_policy(2, {4}, 2, PolicyActivation::Tanh, 5);
  for (auto& L : p.layers) {
    std::fill(L.weight.begin(), L.weight.end(), 0.0f);
    std::fill(L.bias.begin(), L.bias.end(), 0.0f);
  }
  const double alpha = 0.9, sd = 0.3;
  HeaderOptions opts;
  opts.ar1 = Ar1HeaderNoise{alpha, sd};
  const auto dir = test::scratch_dir("policy_header_ar1");
  test::write_text(dir / "p.hpp", policy_header(p, opts));
  ASSERT_TRUE(test::compile_driver(dir / "p.hpp", "finerl_policy", dir / "driver", /*ar1=*/true));
  const int n = 40000;
  const std::vector<float> obs(static_cast<size_t>(2 * n), 0.0f);
  const auto a = test::run_driver(dir / "driver", obs, dir, "behaviour", 7);
  ASSERT_EQ(a.size(), obs.size());
  // forward() stays deterministic: zero.
  const auto det = test::run_driver(dir / "driver", std::vector<float>(4, 0.0f), dir);
  for (float v : det) EXPECT_EQ(v, 0.0f);
  for (int d = 0; d < 2; ++d) {
    double s2 = 0.0, lag = 0.0, diff2 = 0.0;
    for (int t = 0; t < n; ++t) {
      const double x = a[static_cast<size_t>(2 * t + d)];
      s2 += x * x;
      if (t > 0) {
        const double prev = a[static_cast<size_t>(2 * (t - 1) + d)];
        lag += x * prev;
        diff2 += (x - prev) * (x - prev);
      }
    }
    const double var = s2 / n;
    EXPECT_NEAR(std::sqrt(var), sd, 0.05 * sd) << "dim " << d;
    EXPECT_NEAR(lag / (n - 1) / var, alpha, 0.02) << "dim " << d;
    // E (xi_t - xi_{t-1})^2 = 2 (1 - alpha) std^2.
    EXPECT_NEAR(diff2 / (n - 1), 2.0 * (1.0 - alpha) * sd * sd, 0.1 * 2.0 * (1.0 - alpha) * sd * sd);
  }
  // The same seed gives the same sequence, another seed another one.
  EXPECT_EQ(test::run_driver(dir / "driver", obs, dir, "behaviour", 7), a);
  EXPECT_NE(test::run_driver(dir / "driver", obs, dir, "behaviour", 8), a);
}

TEST(PolicyHeader, RefusesBadOptionsNamingThem) {
  const auto p = random_policy(3, {4}, 1, PolicyActivation::Tanh, 6);
  HeaderOptions o;
  o.name_space = "1abc";
  EXPECT_THROW(
      {
        try {
          policy_header(p, o);
        } catch (const UsageError& e) {
          EXPECT_STREQ(e.what(), "--namespace '1abc' is not a C++ namespace name");
          throw;
        }
      },
      UsageError);
  o.name_space = "a::";
  EXPECT_THROW(policy_header(p, o), UsageError);
  o.name_space = "ok";
  o.ar1 = Ar1HeaderNoise{1.0, 0.2};
  try {
    policy_header(p, o);
    ADD_FAILURE() << "alpha = 1 accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--ar1-alpha = 1"), std::string::npos) << e.what();
  }
  o.ar1 = Ar1HeaderNoise{0.5, 0.0};
  try {
    policy_header(p, o);
    ADD_FAILURE() << "std = 0 accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--ar1-std"), std::string::npos) << e.what();
  }
}

TEST(PolicyDescription, ValidationNamesTheField) {
  auto p = random_policy(3, {4, 5}, 2, PolicyActivation::Tanh, 7);
  const auto message = [](const PolicyDescription& d) {
    try {
      validate_policy(d);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message(p), "(accepted)");
  auto q = p;
  q.layers[1].weight.pop_back();
  EXPECT_EQ(message(q), "policy layer 1: weight has 19 entries, expected 5 x 4 = 20");
  q = p;
  q.layers[1].in = 3;
  EXPECT_EQ(message(q), "policy layer 1: in = 3, expected 4 (the previous layer's out)");
  q = p;
  q.act_dim = 3;
  EXPECT_EQ(message(q), "policy layer 2 (the head): out = 2, expected act_dim = 3");
  q = p;
  q.layers[0].bias[2] = std::nanf("");
  EXPECT_EQ(message(q), "policy layer 0: bias[2] = nan is not finite");
  q = p;
  q.normalizer = PolicyNormalizer{{0.0, 0.0, 0.0}, {1.0, -1.0, 1.0}, 5.0, 1e-8};
  EXPECT_NE(message(q).find("policy normalizer entry 1"), std::string::npos) << message(q);
  q = p;
  q.obs_scale = {1.0, 0.1};
  EXPECT_EQ(message(q), "policy obs_scale has 2 entries, expected obs_dim = 3 (or none)");
  q.obs_scale = {1.0, 0.0, 1.0};
  EXPECT_EQ(message(q), "policy obs_scale[1] = 0 must be finite and > 0");
  q.obs_scale = {1.0, -1e-9, 1.0};
  EXPECT_EQ(message(q), "policy obs_scale[1] = -1e-09 must be finite and > 0");
  q = p;
  q.rescale = true;
  q.low = {-1.0f};
  q.high = {1.0f, 1.0f};
  EXPECT_EQ(message(q), "policy action low has 1 entries, expected act_dim = 2");
  // Writers validate first.
  EXPECT_THROW(policy_json(q), UsageError);
  EXPECT_THROW(policy_header(q, {}), UsageError);
}

TEST(PolicyJson, HoldsEveryNumberExactly) {
  auto p = random_policy(4, {6}, 2, PolicyActivation::ReLU, 8, /*layer_norm=*/true);
  p.normalizer = PolicyNormalizer{{0.1, 0.2, 0.3, 0.4}, {1.5, 2.5, 3.5, 4.5}, 5.0, 1e-8};
  p.output = PolicyOutput::Tanh;
  p.rescale = true;
  p.low = {-3.0f, 0.0f};
  p.high = {3.0f, 0.5f};
  p.env = "Hopper";
  p.time_divisor = 3;
  p.control_period = 0.008 / 3;
  const auto j = nlohmann::json::parse(policy_json(p, "run r (best checkpoint)"));
  EXPECT_EQ(j["format"], "finerl-policy");
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["algo"], "test");
  EXPECT_EQ(j["env"], "Hopper");
  EXPECT_EQ(j["time_divisor"], 3);
  EXPECT_EQ(j["control_period"].get<double>(), 0.008 / 3);
  EXPECT_EQ(j["output"], "tanh");
  EXPECT_EQ(j["normalizer"]["var"].get<std::vector<double>>(), p.normalizer->var);
  EXPECT_TRUE(j["obs_scale"].is_null());
  auto scaled = p;
  scaled.obs_scale = {1.0, 0.1, 0.1, 1.0};
  EXPECT_EQ(nlohmann::json::parse(policy_json(scaled))["obs_scale"].get<std::vector<double>>(),
            scaled.obs_scale);
  EXPECT_EQ(j["action"]["low"].get<std::vector<float>>(), p.low);
  ASSERT_EQ(j["layers"].size(), 2u);
  const auto& L0 = j["layers"][0];
  EXPECT_EQ(L0["activation"], "relu");
  EXPECT_EQ(L0["in"], 4);
  EXPECT_EQ(L0["out"], 6);
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 4; ++c)
      ASSERT_EQ(L0["weight"][static_cast<size_t>(r)][static_cast<size_t>(c)].get<float>(),
                p.layers[0].weight[static_cast<size_t>(r * 4 + c)]);
  EXPECT_EQ(L0["layer_norm"]["gain"].get<std::vector<float>>(), p.layers[0].norm_gain);
  EXPECT_TRUE(j["layers"][1]["layer_norm"].is_null());
  EXPECT_EQ(j["layers"][1]["activation"], "none");
}
