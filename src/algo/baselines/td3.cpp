// TD3 (Fujimoto et al. 2018, Algorithm 1), as in CleanRL's td3_continuous_action.py:
//   act:    a = clip(mu(s) + N(0, s_expl^2), -1, 1)     (uniform random actions before learning starts)
//   update: a' = clip(mu'(s') + clip(N(0, s_pol^2), -c, c), -1, 1)        target policy smoothing
//           y  = r + gamma (1 - done) min_k Q'_k(s', a')                    clipped double Q
//           J(Q) = sum_k E (Q_k(s, a) - y)^2
//           every policy_delay updates: J(mu) = -E Q_1(s, mu(s)); Polyak of mu', Q'
#include "finerl/algo/td3.hpp"

#include <algorithm>

#include "finerl/algo/step_record.hpp"
#include "finerl/algo/td3_agent.hpp"
#include "finerl/core/time_scaling.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/optim.hpp"

namespace finerl {

Td3Config Td3Config::from(const Config& c, const EnvSpec& spec) {
  Td3Config r;
  const TimeScaling ts{spec.time_divisor};
  r.gamma = ts.gamma(c.get_double("td3.gamma", r.gamma, Range::closed(0.0, 1.0)));
  r.tau = c.get_double("td3.tau", r.tau, Range{0.0, 1.0, true, false});
  const double lr = c.get_double("td3.lr", 3e-4, Range::positive());
  r.actor_lr = c.get_double("td3.actor_lr", lr, Range::positive());
  r.critic_lr = c.get_double("td3.critic_lr", lr, Range::positive());
  r.adam_eps = c.get_double("td3.adam_eps", r.adam_eps, Range::positive());
  r.batch_size = static_cast<int>(c.get_int("td3.batch_size", r.batch_size, Range::closed(1, 1 << 20)));
  r.buffer_size = ts.steps(c.get_int("td3.buffer_size", r.buffer_size, Range::at_least(1)));
  r.learning_starts = ts.steps(c.get_int("td3.learning_starts", r.learning_starts, Range::non_negative()));
  r.update_every = ts.steps(c.get_int("td3.update_every", r.update_every, Range::at_least(1)));
  r.gradient_steps = c.get_int("td3.gradient_steps", r.gradient_steps, Range::at_least(1));
  r.policy_delay = c.get_int("td3.policy_delay", r.policy_delay, Range::at_least(1));
  r.exploration_noise = c.get_double("td3.exploration_noise", r.exploration_noise, Range::non_negative());
  r.policy_noise = c.get_double("td3.policy_noise", r.policy_noise, Range::non_negative());
  r.noise_clip = c.get_double("td3.noise_clip", r.noise_clip, Range::non_negative());
  r.random_warmup = c.get_bool("td3.random_warmup", r.random_warmup);
  r.reward_scale = c.get_double("td3.reward_scale", r.reward_scale, Range::positive());
  const auto hidden = baseline::read_hidden(c, "td3.hidden", {256, 256});
  r.actor_hidden = baseline::read_hidden(c, "td3.actor_hidden", hidden);
  r.critic_hidden = baseline::read_hidden(c, "td3.critic_hidden", hidden);
  return r;
}

Td3Agent::Td3Agent(const EnvSpec& spec, const Td3Config& cfg, uint64_t seed)
    : cfg_(cfg),
      obs_dim_(static_cast<int64_t>(spec.observation.dim())),
      act_dim_(static_cast<int64_t>(spec.action.dim())),
      gen_(nn::make_generator(Rng::derive(seed, "td3/torch").next_u64())),
      replay_(ReplaySpec{cfg.buffer_size, static_cast<int>(spec.observation.dim()),
                         static_cast<int>(spec.action.dim())}),
      obs_row_(obs_dim_) {
  nn::MlpSpec a;
  a.in = obs_dim_;
  a.hidden = cfg_.actor_hidden;
  a.out = act_dim_;
  a.activation = nn::Activation::ReLU;
  a.init = nn::Init::TorchDefault;
  actor_ = nn::Mlp(a, gen_);
  actor_target_ = nn::Mlp(a, gen_);
  nn::hard_update(*actor_target_, *actor_);
  baseline::TwinQSpec q{obs_dim_, act_dim_, cfg_.critic_hidden, nn::Activation::ReLU, nn::Init::TorchDefault,
                        false};
  critic_ = baseline::TwinQ(q, gen_);
  critic_target_ = baseline::TwinQ(q, gen_);
  nn::hard_update(*critic_target_, *critic_);
  baseline::set_requires_grad(*actor_target_, false);
  baseline::set_requires_grad(*critic_target_, false);
  actor_opt_ = nn::make_adam(actor_->parameters(), {cfg_.actor_lr, 0.9, 0.999, cfg_.adam_eps});
  critic_opt_ = nn::make_adam(critic_->parameters(), {cfg_.critic_lr, 0.9, 0.999, cfg_.adam_eps});
  state_.explore = Rng::derive(seed, "td3/explore");
  state_.replay = Rng::derive(seed, "td3/replay");
  fields_.module("agent/actor", *actor_)
      .module("agent/actor_target", *actor_target_)
      .module("agent/critic", *critic_)
      .module("agent/critic_target", *critic_target_)
      .optimizer("agent/opt/actor", *actor_opt_)
      .optimizer("agent/opt/critic", *critic_opt_)
      .value("agent/last_actor_loss", state_.last_actor_loss);
  baseline::add_off_policy_fields(fields_, state_, replay_, gen_);
}

void Td3Agent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  // Uniform until the first update (whoever schedules it: this agent's learning_starts or the trainer's).
  if (explore && cfg_.random_warmup && state_.updates == 0) {
    for (int64_t i = 0; i < act_dim_; ++i) action[i] = static_cast<float>(state_.explore.uniform(-1.0, 1.0));
    return;
  }
  torch::InferenceMode guard;
  const auto out = policy(actor_, obs_row_.set(obs));
  const float* p = out.data_ptr<float>();
  for (int64_t i = 0; i < act_dim_; ++i) {
    double a = p[i];
    if (explore) a = std::clamp(a + cfg_.exploration_noise * state_.explore.normal(), -1.0, 1.0);
    action[i] = static_cast<float>(a);
  }
}

void Td3Agent::observe(const Transition& t) {
  replay_.push(to_step_record(t));
  ++state_.steps;
}

UpdateStats Td3Agent::update() {
  UpdateStats stats;
  if (!replay_.can_sample()) return stats;
  replay_.sample_transitions(cfg_.batch_size, state_.replay, batch_);
  const auto b = baseline::as_tensors(batch_, obs_dim_, act_dim_);

  torch::Tensor y;
  {
    torch::NoGradGuard no_grad;
    const auto noise = (at::normal(0.0, 1.0, {b.obs.size(0), act_dim_}, gen_) * cfg_.policy_noise)
                           .clamp(-cfg_.noise_clip, cfg_.noise_clip);
    const auto next_action = (policy(actor_target_, b.next_obs) + noise).clamp(-1.0, 1.0);
    y = cfg_.reward_scale * b.reward +
        (1.0 - b.terminal) * cfg_.gamma * critic_target_->min_q(b.next_obs, next_action);
  }
  auto [q1, q2] = critic_->forward(b.obs, b.action);
  const auto critic_loss = torch::mse_loss(q1, y) + torch::mse_loss(q2, y);
  critic_opt_->zero_grad();
  critic_loss.backward();
  critic_opt_->step();

  if (++state_.updates % cfg_.policy_delay == 0) {
    baseline::set_requires_grad(*critic_, false);
    const auto actor_loss = -critic_->q1(b.obs, policy(actor_, b.obs)).mean();
    actor_opt_->zero_grad();
    actor_loss.backward();
    actor_opt_->step();
    baseline::set_requires_grad(*critic_, true);
    nn::polyak_update(*actor_target_, *actor_, cfg_.tau);
    nn::polyak_update(*critic_target_, *critic_, cfg_.tau);
    state_.last_actor_loss = actor_loss.item<double>();
  }
  stats.add("critic_loss", critic_loss.item<double>());
  stats.add("actor_loss", state_.last_actor_loss);
  stats.add("q_mean", q1.mean().item<double>());
  return stats;
}

void Td3Agent::save(Archive& ar) const {
  fields_.save(ar);
}

void Td3Agent::load(const Archive& ar) {
  fields_.load(ar);
}

void Td3Agent::save_policy(Archive& ar) const {
  nn::save_module(ar, "policy/actor", *actor_);
}
void Td3Agent::load_policy(const Archive& ar) {
  nn::load_module(ar, "policy/actor", *actor_);
}
bool Td3Agent::export_policy(const std::string& path) const {
  nn::export_module(*actor_, path);
  return true;
}

std::unique_ptr<Agent> make_td3_agent(const AgentContext& ctx) {
  return std::make_unique<Td3Agent>(ctx.spec, Td3Config::from(ctx.config, ctx.spec), ctx.seed);
}

}  // namespace finerl
