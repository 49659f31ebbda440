// SAC's update on the flat-buffer engine (nn/dense_mlp.hpp) against the LibTorch-autograd update it replaced:
// an agent takes one update (so every Adam state exists) and is checkpointed (A0), takes a second update and is
// checkpointed again (A1). The test rebuilds the agent's state from A0 in plain LibTorch (nn::Mlp, TwinQ,
// torch::optim::Adam loaded from the same keys), repeats update #2 exactly as the LibTorch version of
// src/algo/baselines/sac.cpp did, and compares every parameter, every Adam moment, the random streams and the
// update statistics with A1.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "finerl/algo/baseline_common.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/sac.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"
#include "finerl/nn/distributions.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/mlp.hpp"
#include "finerl/nn/optim.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl {
namespace {

constexpr int64_t kObs = 5, kAct = 2;

EnvSpec synthetic_spec() {
  EnvSpec s;
  s.id = "Synthetic";
  s.observation = Box::uniform(kObs, -10.0f, 10.0f);
  s.action = Box::uniform(kAct, -1.0f, 1.0f);
  s.dt = 0.05;
  return s;
}

// Random trajectories (next obs = the following obs within an episode), with true terminals and truncations.
void fill_replay(Agent& agent, int steps, uint64_t seed, bool negative_rewards) {
  Rng rng(seed);
  auto draw_obs = [&rng](std::vector<float>& o) {
    for (auto& x : o) x = static_cast<float>(rng.normal());
  };
  std::vector<float> obs(kObs), next(kObs), act(kAct);
  draw_obs(obs);
  for (int t = 0; t < steps; ++t) {
    for (auto& a : act) a = static_cast<float>(rng.uniform(-1.0, 1.0));
    draw_obs(next);
    double r = rng.normal();
    if (negative_rewards) r = -std::fabs(r);
    const bool terminated = rng.bernoulli(0.05), truncated = !terminated && rng.bernoulli(0.05);
    agent.observe(Transition{obs, act, r, terminated, truncated, next});
    if (terminated || truncated)
      draw_obs(obs);
    else
      obs = next;
  }
}

double stat(const UpdateStats& s, const std::string& name) {
  for (const auto& [k, v] : s.values)
    if (k == name) return v;
  ADD_FAILURE() << "no statistic '" << name << "'";
  return std::nan("");
}

// The LibTorch agent state of A0 and update #2 as the LibTorch version of SacAgent::update computed it
// (git show b179bdf:src/algo/baselines/sac.cpp), step by step.
struct Reference {
  SacConfig cfg;
  at::Generator gen = nn::make_generator(0);
  nn::Mlp actor{nullptr};
  baseline::TwinQ critic{nullptr}, critic_target{nullptr};
  torch::Tensor log_alpha;
  std::unique_ptr<torch::optim::Adam> actor_opt, critic_opt, alpha_opt;
  ReplayBuffer replay;
  Rng rng{0};
  int64_t updates = 0;
  TransitionBatch batch;
  int64_t clamped = 0;  // log_std entries of the obs batch outside [log_std_min, log_std_max]

  Reference(const SacConfig& c, const Archive& a0)
      : cfg(c), replay(ReplaySpec{c.buffer_size, static_cast<int>(kObs), static_cast<int>(kAct)}) {
    nn::MlpSpec a;
    a.in = kObs;
    a.hidden = cfg.actor_hidden;
    a.out = 2 * kAct;
    a.activation = nn::Activation::ReLU;
    a.init = nn::Init::TorchDefault;
    actor = nn::Mlp(a, gen);
    const baseline::TwinQSpec q{
        kObs, kAct, cfg.critic_hidden, nn::Activation::ReLU, nn::Init::TorchDefault, cfg.negative_critic};
    critic = baseline::TwinQ(q, gen);
    critic_target = baseline::TwinQ(q, gen);
    nn::load_module(a0, "agent/actor", *actor);
    nn::load_module(a0, "agent/critic", *critic);
    nn::load_module(a0, "agent/critic_target", *critic_target);
    baseline::set_requires_grad(*critic_target, false);
    log_alpha = nn::load_tensor(a0, "agent/log_alpha").clone().requires_grad_(cfg.auto_alpha);
    actor_opt = nn::make_adam(actor->parameters(), {cfg.actor_lr, 0.9, 0.999, cfg.adam_eps});
    critic_opt = nn::make_adam(critic->parameters(), {cfg.critic_lr, 0.9, 0.999, cfg.adam_eps});
    alpha_opt = nn::make_adam({log_alpha}, {cfg.alpha_lr, 0.9, 0.999, cfg.adam_eps});
    nn::load_optimizer(a0, "agent/opt/actor", *actor_opt);
    nn::load_optimizer(a0, "agent/opt/critic", *critic_opt);
    nn::load_optimizer(a0, "agent/opt/alpha", *alpha_opt);
    nn::load_generator(a0, "agent/generator", gen);
    replay.load(a0, "agent/replay");
    a0.get_rng("agent/rng/replay", rng);
    updates = a0.get<int64_t>("agent/updates");
  }

  std::pair<torch::Tensor, torch::Tensor> mean_log_std(const torch::Tensor& obs, bool count_clamped) {
    auto out = actor->forward(obs);
    auto mean = out.narrow(1, 0, kAct);
    auto raw = out.narrow(1, kAct, kAct);
    if (count_clamped) clamped = ((raw < cfg.log_std_min) | (raw > cfg.log_std_max)).sum().item<int64_t>();
    return {mean, raw.clamp(cfg.log_std_min, cfg.log_std_max)};
  }

  UpdateStats update() {
    UpdateStats stats;
    replay.sample_transitions(cfg.batch_size, rng, batch);
    const auto b = baseline::as_tensors(batch, kObs, kAct);

    // 1. Reparameterised action at s.
    auto [mean, log_std] = mean_log_std(b.obs, true);
    const auto pi = nn::tanh_gaussian_sample(mean, log_std, gen);

    // 2. Temperature, before the critic.
    if (cfg.auto_alpha) {
      const auto alpha_loss = -(log_alpha * (pi.log_prob.detach() + cfg.target_entropy)).mean();
      alpha_opt->zero_grad();
      alpha_loss.backward();
      alpha_opt->step();
      stats.add("alpha_loss", alpha_loss.item<double>());
    }
    const auto alpha = log_alpha.detach().exp();

    // 3. Critics against the soft target of the target critics.
    torch::Tensor y;
    {
      torch::NoGradGuard no_grad;
      auto [next_mean, next_log_std] = mean_log_std(b.next_obs, false);
      const auto next = nn::tanh_gaussian_sample(next_mean, next_log_std, gen);
      const auto soft_q = critic_target->min_q(b.next_obs, next.action) - alpha * next.log_prob;
      y = cfg.reward_scale * b.reward + (1.0 - b.terminal) * cfg.gamma * soft_q;
    }
    auto [q1, q2] = critic->forward(b.obs, b.action);
    const auto critic_loss = 0.5 * (torch::mse_loss(q1, y) + torch::mse_loss(q2, y));
    critic_opt->zero_grad();
    critic_loss.backward();
    critic_opt->step();

    // 4. Actor through the updated critics.
    baseline::set_requires_grad(*critic, false);
    const auto q_pi = critic->min_q(b.obs, pi.action);
    const auto actor_loss = (alpha * pi.log_prob - q_pi).mean();
    actor_opt->zero_grad();
    actor_loss.backward();
    actor_opt->step();
    baseline::set_requires_grad(*critic, true);

    // 5. Targets.
    if (++updates % cfg.target_update_interval == 0) nn::polyak_update(*critic_target, *critic, cfg.tau);

    stats.add("critic_loss", critic_loss.item<double>());
    stats.add("actor_loss", actor_loss.item<double>());
    stats.add("alpha", alpha.item<double>());
    stats.add("entropy", -pi.log_prob.mean().item<double>());
    stats.add("q_mean", q1.mean().item<double>());
    return stats;
  }
};

// Worst differences of one comparison: relative to the reference's largest magnitude (`rel`) and to the largest
// change update #2 made (`rel_update`, the stricter one: a parameter moves by ~lr per step).
struct Worst {
  double rel = 0.0, rel_update = 0.0;
  std::string rel_at, rel_update_at;
  void add(double r, double ru, const std::string& at) {
    if (r > rel) rel = r, rel_at = at;
    if (ru > rel_update) rel_update = ru, rel_update_at = at;
  }
};

constexpr double kTolParams = 1e-4;  // |p - p_ref| / max |p_ref|
constexpr double kTolUpdate = 2e-3;  // |p - p_ref| / max |p_ref - p_A0|
// Adam moments, relative to the tensor's largest moment. exp_avg is 0.1 g + 0.9 m_A0: a direct check of the
// gradients. exp_avg_sq: also carries DenseAdam's (1 - beta2) rounded in float (1.3e-5 relative, see
// DenseAdam.MatchesTorchAdamOverTenSteps in tests/nn/test_dense_mlp.cpp), hence the looser bound.
constexpr double kTolExpAvg = 1e-5, kTolExpAvgSq = 1e-4;

// Compares `got` with `ref`, one tensor at a time, relative to `ref` and to `ref - before`.
void compare_tensors(const std::string& what, const torch::Tensor& got, const torch::Tensor& ref,
                     const torch::Tensor& before, Worst& w, bool check_update = true) {
  ASSERT_EQ(got.sizes(), ref.sizes()) << what;
  const double diff = (got - ref).abs().max().item<double>();
  const double scale = ref.abs().max().item<double>();
  const double moved = (ref - before).abs().max().item<double>();
  const double rel = scale > 0.0 ? diff / scale : diff;
  const double rel_update = moved > 0.0 ? diff / moved : diff;
  EXPECT_LE(rel, kTolParams) << what << ": max |diff| " << diff << ", max |ref| " << scale;
  if (moved == 0.0) {
    EXPECT_EQ(diff, 0.0) << what << ": the reference left it unchanged";
  } else if (check_update) {
    EXPECT_LE(rel_update, kTolUpdate) << what << ": max |diff| " << diff << ", max update " << moved;
    w.add(rel, rel_update, what);
  } else {
    w.add(rel, 0.0, what);
  }
}

void compare_modules(const std::string& key, torch::nn::Module& got, torch::nn::Module& ref,
                     torch::nn::Module& before, Worst& w, bool check_update = true) {
  auto g = got.named_parameters(), r = ref.named_parameters(), b = before.named_parameters();
  ASSERT_EQ(g.size(), r.size());
  for (const auto& p : r)
    compare_tensors(key + "." + p.key(), g[p.key()], p.value(), b[p.key()], w, check_update);
}

// The Adam state of `got` (over `got_params`) against `ref`'s (over `ref_params`): step counts and moments.
struct WorstMoments {
  double m = 0.0, v = 0.0;
  std::string m_at, v_at;
};

void compare_adam(const std::string& key, torch::optim::Adam& got,
                  const std::vector<torch::Tensor>& got_params, torch::optim::Adam& ref,
                  const std::vector<torch::Tensor>& ref_params, WorstMoments& w) {
  ASSERT_EQ(got_params.size(), ref_params.size());
  for (size_t i = 0; i < ref_params.size(); ++i) {
    const auto gi = got.state().find(c10::guts::to_string(got_params[i].unsafeGetTensorImpl()));
    const auto ri = ref.state().find(c10::guts::to_string(ref_params[i].unsafeGetTensorImpl()));
    ASSERT_EQ(gi == got.state().end(), ri == ref.state().end()) << key << " tensor " << i;
    if (ri == ref.state().end()) continue;
    const auto& gs = static_cast<const torch::optim::AdamParamState&>(*gi->second);
    const auto& rs = static_cast<const torch::optim::AdamParamState&>(*ri->second);
    EXPECT_EQ(gs.step(), rs.step()) << key << " tensor " << i;
    for (int k = 0; k < 2; ++k) {
      const auto& a = k == 0 ? gs.exp_avg() : gs.exp_avg_sq();
      const auto& b = k == 0 ? rs.exp_avg() : rs.exp_avg_sq();
      const double diff = (a - b).abs().max().item<double>(), scale = b.abs().max().item<double>();
      const double rel = scale > 0.0 ? diff / scale : diff;
      const std::string at = key + " tensor " + std::to_string(i) + (k == 0 ? " exp_avg" : " exp_avg_sq");
      EXPECT_LE(rel, k == 0 ? kTolExpAvg : kTolExpAvgSq)
          << at << ": max |diff| " << diff << ", max |ref| " << scale;
      double& worst = k == 0 ? w.m : w.v;
      if (rel > worst) worst = rel, (k == 0 ? w.m_at : w.v_at) = at;
    }
  }
}

struct Case {
  std::string name;
  std::map<std::string, std::string> set;  // config keys besides the common ones
  std::vector<std::string> actor_hidden, critic_hidden;
  bool negative_rewards = false;
  // Raises the log_std head bias of action dimension 0 to log_std_max before update #2, so about half of its
  // entries are clamped there (the clamp's zero gradient is exercised). Not at log_std_min = -20: there the
  // LibTorch update's ln pi is off by float cancellation (z = (u - mean) exp(-log_std) with sigma eps ~ 1e-9,
  // below an ulp of the mean: |z - eps| up to ~3), which the engine, using eps itself, does not share.
  bool clamp_log_std = false;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

Config make_config(const Case& c) {
  Config cfg;
  cfg.set("sac.buffer_size", "1000");
  cfg.set("sac.learning_starts", "10");
  cfg.set("sac.batch_size", "32");
  cfg.set_list("sac.hidden", {"16", "16"});
  if (!c.actor_hidden.empty()) cfg.set_list("sac.actor_hidden", c.actor_hidden);
  if (!c.critic_hidden.empty()) cfg.set_list("sac.critic_hidden", c.critic_hidden);
  for (const auto& [k, v] : c.set) cfg.set(k, v);
  return cfg;
}

class SacEngine : public ::testing::TestWithParam<Case> {};

TEST_P(SacEngine, SecondUpdateMatchesTheLibTorchUpdate) {
  const Case& c = GetParam();
  const EnvSpec spec = synthetic_spec();
  const Config config = make_config(c);
  const SacConfig cfg = SacConfig::from(config, spec);
  auto agent = make_agent("sac", AgentContext{spec, config, 17});
  fill_replay(*agent, 400, 23, c.negative_rewards);
  agent->update();
  Archive a0;
  agent->save(a0);
  if (c.clamp_log_std) {
    nn::MlpSpec s;
    s.in = kObs;
    s.hidden = cfg.actor_hidden;
    s.out = 2 * kAct;
    s.activation = nn::Activation::ReLU;
    s.init = nn::Init::TorchDefault;
    nn::Mlp actor(s, nn::make_generator(0));
    nn::load_module(a0, "agent/actor", *actor);
    {
      torch::NoGradGuard no_grad;
      auto params = actor->parameters();
      params.back()[kAct] = static_cast<float>(cfg.log_std_max);  // head bias of log_std, dimension 0
    }
    nn::save_module(a0, "agent/actor", *actor);
    agent->load(a0);
  }
  const UpdateStats stats = agent->update();
  Archive a1;
  agent->save(a1);
  const Archive back = Archive::deserialize(a1.serialize());

  Reference ref(cfg, a0);
  Reference before(cfg, a0);
  const UpdateStats ref_stats = ref.update();
  if (c.clamp_log_std) {
    EXPECT_GT(ref.clamped, 0) << "the clamp must be active";
    EXPECT_LT(ref.clamped, cfg.batch_size * kAct) << "and not everywhere";
    std::printf("[ clamp    ] %lld of %lld log_std entries clamped\n", static_cast<long long>(ref.clamped),
                static_cast<long long>(cfg.batch_size * kAct));
  }

  // A1 in LibTorch modules (another seed's initial values, overwritten by the load).
  Reference got(cfg, back);
  Worst w;
  compare_modules("actor", *got.actor, *ref.actor, *before.actor, w);
  compare_modules("critic", *got.critic, *ref.critic, *before.critic, w);
  // The target moves by tau (critic - target) ~ 1e-6 per update, about a float ulp of its values: compared
  // relative to its values only (the critic it follows is compared relative to its update).
  compare_modules("critic_target", *got.critic_target, *ref.critic_target, *before.critic_target, w, false);
  compare_tensors("log_alpha", got.log_alpha.detach(), ref.log_alpha.detach(), before.log_alpha.detach(), w);
  if (!cfg.auto_alpha) {
    EXPECT_EQ(got.log_alpha.item<float>(), before.log_alpha.item<float>());
  }

  WorstMoments wm;
  compare_adam("opt/actor", *got.actor_opt, got.actor->parameters(), *ref.actor_opt, ref.actor->parameters(),
               wm);
  compare_adam("opt/critic", *got.critic_opt, got.critic->parameters(), *ref.critic_opt,
               ref.critic->parameters(), wm);
  compare_adam("opt/alpha", *got.alpha_opt, {got.log_alpha}, *ref.alpha_opt, {ref.log_alpha}, wm);

  // The same draws from both random streams, and the same update count.
  EXPECT_EQ(got.updates, ref.updates);
  const auto rng_got = back.get<RngState>("agent/rng/replay");
  EXPECT_EQ(rng_got.s, ref.rng.state().s);
  EXPECT_EQ(rng_got.has_spare, ref.rng.state().has_spare);
  EXPECT_EQ(rng_got.spare_normal, ref.rng.state().spare_normal);
  EXPECT_TRUE(torch::equal(torch::randn({16}, got.gen), torch::randn({16}, ref.gen)))
      << "the generator must be where the LibTorch update left it (two draws of [B, A])";

  // The update's statistics.
  double worst_s = 0.0;
  std::string worst_s_at;
  for (const auto& [name, v] : ref_stats.values) {
    const double e = std::fabs(stat(stats, name) - v) / std::max(std::fabs(v), 1e-3);
    EXPECT_LE(e, 1e-4) << name << ": engine " << stat(stats, name) << ", LibTorch " << v;
    if (e > worst_s) worst_s = e, worst_s_at = name;
  }
  EXPECT_EQ(stats.values.size(), ref_stats.values.size());

  std::printf(
      "[ worst    ] %s: params %.2e (%s); relative to the update %.2e (%s); Adam m %.2e (%s), v %.2e (%s); "
      "stats %.2e (%s)\n",
      c.name.c_str(), w.rel, w.rel_at.c_str(), w.rel_update, w.rel_update_at.c_str(), wm.m, wm.m_at.c_str(),
      wm.v, wm.v_at.c_str(), worst_s, worst_s_at.c_str());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SacEngine,
    ::testing::Values(Case{"plain_auto_alpha", {}, {}, {}, false, false},
                      Case{"negative_critic", {{"sac.negative_critic", "true"}}, {}, {}, true, false},
                      Case{"fixed_alpha_other_shapes",
                           {{"sac.auto_alpha", "false"},
                            {"sac.alpha", "0.2"},
                            {"sac.reward_scale", "2"},
                            {"sac.gamma", "0.9"},
                            {"sac.tau", "0.05"}},
                           {"24", "8"},
                           {"12"},
                           false,
                           false},
                      Case{"negative_critic_fixed_alpha_no_target_update",
                           {{"sac.negative_critic", "true"},
                            {"sac.auto_alpha", "false"},
                            {"sac.target_update_interval", "3"}},
                           {},
                           {},
                           true,
                           false},
                      Case{"log_std_clamp", {}, {}, {}, false, true}),
    [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

// The engine draws its noise with normal_ on a [B * A] view; the LibTorch update drew at::normal(0, 1, {B, A}).
// Same generator state, same numbers, draw after draw.
TEST(SacEngineNoise, NormalOnAFlatViewMatchesAtNormal) {
  for (int64_t b : {1, 7, 8, 32, 37, 256}) {
    auto g1 = nn::make_generator(99), g2 = nn::make_generator(99);
    std::vector<float> buf(static_cast<size_t>(b * kAct));
    auto view = torch::from_blob(buf.data(), {b * kAct});
    for (int draw = 0; draw < 3; ++draw) {
      const auto ref = at::normal(0.0, 1.0, {b, kAct}, g1, torch::TensorOptions().dtype(torch::kFloat32));
      view.normal_(0.0, 1.0, g2);
      EXPECT_TRUE(torch::equal(ref.reshape(-1), view)) << "batch " << b << " draw " << draw;
    }
  }
}

}  // namespace
}  // namespace finerl
