// TD3 (Fujimoto et al. 2018, Algorithm 1), as in CleanRL's td3_continuous_action.py:
//   act:    a = clip(mu(s) + N(0, s_expl^2), -1, 1)     (uniform random actions before learning starts)
//   update: a' = clip(mu'(s') + clip(N(0, s_pol^2), -c, c), -1, 1)        target policy smoothing
//           y  = r + gamma (1 - done) min_k Q'_k(s', a')                    clipped double Q
//           J(Q) = sum_k E (Q_k(s, a) - y)^2
//           every policy_delay updates: J(mu) = -E Q_1(s, mu(s)); Polyak of mu', Q'
// mu(s) = tanh(MLP(s)). The update runs on the flat-buffer engine (nn/dense_mlp.hpp), gradients by hand.
#include "finerl/algo/td3.hpp"

#include <algorithm>
#include <cmath>

#include "finerl/algo/dense_twin_q.hpp"
#include "finerl/algo/step_record.hpp"
#include "finerl/algo/td3_agent.hpp"
#include "finerl/core/error.hpp"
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

// The update's buffers, sized for the configured batch once.
struct Td3Agent::Workspace {
  Workspace(int64_t batch, int64_t obs, int64_t act_dim, const nn::DenseShape& q)
      : noise(batch * act_dim),
        next_action(batch * act_dim),
        pi_action(batch * act_dim),
        y(batch),
        sa(batch * (obs + act_dim)),
        dq1(batch),
        dq2(batch),
        dx(batch * (obs + act_dim)),
        d_actor_out(batch * act_dim),
        critic(q),
        target(q),
        critic_pi(q),
        noise_tensor(torch::from_blob(noise.data(), {batch * act_dim})) {}
  std::vector<float> noise, next_action, pi_action, y, sa, dq1, dq2, dx, d_actor_out;
  nn::DenseTape actor, actor_target, act;
  baseline::DenseTwinQ critic, target,
      critic_pi;               // at [s, a], the targets at [s', a'], the critic at [s, mu(s)]
  torch::Tensor noise_tensor;  // a view of noise (drawn from the agent's generator)
};

Td3Agent::~Td3Agent() = default;

Td3Agent::Td3Agent(const EnvSpec& spec, const Td3Config& cfg, uint64_t seed)
    : cfg_(cfg),
      obs_dim_(static_cast<int64_t>(spec.observation.dim())),
      act_dim_(static_cast<int64_t>(spec.action.dim())),
      gen_(nn::make_generator(Rng::derive(seed, "td3/torch").next_u64())),
      replay_(ReplaySpec{cfg.buffer_size, static_cast<int>(spec.observation.dim()),
                         static_cast<int>(spec.action.dim())}) {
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

  auto ints = [](const std::vector<int64_t>& v) { return std::vector<int>(v.begin(), v.end()); };
  actor_net_ = nn::DenseMlp({static_cast<int>(obs_dim_), ints(cfg_.actor_hidden), static_cast<int>(act_dim_),
                             nn::Activation::ReLU});
  const nn::DenseShape q_shape{static_cast<int>(obs_dim_ + act_dim_), ints(cfg_.critic_hidden), 1,
                               nn::Activation::ReLU};
  const auto q_layout = nn::repeat_layout(nn::DenseMlp(q_shape).tensor_sizes(), 2);
  actor_params_ = nn::FlatParams(*actor_, actor_net_.tensor_sizes());
  actor_target_params_ = nn::FlatParams(*actor_target_, actor_net_.tensor_sizes());
  critic_params_ = nn::FlatParams(*critic_, q_layout);
  critic_target_params_ = nn::FlatParams(*critic_target_, q_layout);
  actor_grad_.assign(actor_params_.size(), 0.0f);
  critic_grad_.assign(critic_params_.size(), 0.0f);
  actor_opt_ = nn::DenseAdam(actor_params_.size(), {cfg_.actor_lr, 0.9, 0.999, cfg_.adam_eps});
  critic_opt_ = nn::DenseAdam(critic_params_.size(), {cfg_.critic_lr, 0.9, 0.999, cfg_.adam_eps});
  ws_ = std::make_unique<Workspace>(cfg_.batch_size, obs_dim_, act_dim_, q_shape);

  state_.explore = Rng::derive(seed, "td3/explore");
  state_.replay = Rng::derive(seed, "td3/replay");
  fields_.module("agent/actor", *actor_)
      .module("agent/actor_target", *actor_target_)
      .module("agent/critic", *critic_)
      .module("agent/critic_target", *critic_target_)
      .adam("agent/opt/actor", *actor_, actor_opt_)
      .adam("agent/opt/critic", *critic_, critic_opt_)
      .value("agent/last_actor_loss", state_.last_actor_loss);
  baseline::add_off_policy_fields(fields_, state_, replay_, gen_);
}

void Td3Agent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  // Uniform until the first update (whoever schedules it: this agent's learning_starts or the trainer's).
  if (explore && cfg_.random_warmup && state_.updates == 0) {
    for (int64_t i = 0; i < act_dim_; ++i) action[i] = static_cast<float>(state_.explore.uniform(-1.0, 1.0));
    return;
  }
  check_observation_size(obs, obs_dim_);
  const float* p = actor_net_.forward(actor_params_.data(), obs.data(), 1, ws_->act);
  for (int64_t i = 0; i < act_dim_; ++i) {
    double a = std::tanh(static_cast<double>(p[i]));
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
  Workspace& w = *ws_;
  const int64_t B = cfg_.batch_size, O = obs_dim_, A = act_dim_, S = O + A;
  const int batch = static_cast<int>(B);
  replay_.sample_transitions(batch, state_.replay, batch_);
  const float* obs = batch_.obs.data();
  const float* next_obs = batch_.next_obs.data();

  // Target policy smoothing: a' = clip(tanh(mu'(s')) + clip(sigma_pol eps, -c, c), -1, 1).
  w.noise_tensor.normal_(0.0, 1.0, gen_);
  const float sigma = static_cast<float>(cfg_.policy_noise), c = static_cast<float>(cfg_.noise_clip);
  const float* mu_next = actor_net_.forward(actor_target_params_.data(), next_obs, batch, w.actor_target);
  for (int64_t k = 0; k < B * A; ++k) {
    const float n = std::clamp(w.noise[k] * sigma, -c, c);
    w.next_action[k] = std::clamp(std::tanh(mu_next[k]) + n, -1.0f, 1.0f);
  }
  baseline::join_rows(next_obs, w.next_action.data(), B, O, A, w.sa.data());
  const auto [tq1, tq2] = w.target.forward(critic_target_params_.data(), w.sa.data(), batch);
  const float gamma = static_cast<float>(cfg_.gamma), reward_scale = static_cast<float>(cfg_.reward_scale);
  for (int64_t b = 0; b < B; ++b)
    w.y[b] = reward_scale * batch_.reward[b] + (1.0f - batch_.terminal[b]) * gamma * std::min(tq1[b], tq2[b]);

  // Critics: J(Q) = mean (Q1 - y)^2 + mean (Q2 - y)^2, dJ/dQk = 2 (Qk - y) / B.
  baseline::join_rows(obs, batch_.action.data(), B, O, A, w.sa.data());
  const auto [q1, q2] = w.critic.forward(critic_params_.data(), w.sa.data(), batch);
  double se1 = 0.0, se2 = 0.0, q_sum = 0.0;
  const float two_over_b = 2.0f / static_cast<float>(B);
  for (int64_t b = 0; b < B; ++b) {
    const float e1 = q1[b] - w.y[b], e2 = q2[b] - w.y[b];
    se1 += static_cast<double>(e1) * e1;
    se2 += static_cast<double>(e2) * e2;
    q_sum += q1[b];
    w.dq1[b] = two_over_b * e1;
    w.dq2[b] = two_over_b * e2;
  }
  const double critic_loss = (se1 + se2) / static_cast<double>(B);
  std::fill(critic_grad_.begin(), critic_grad_.end(), 0.0f);
  w.critic.backward(critic_params_.data(), w.dq1.data(), w.dq2.data(), critic_grad_.data(), nullptr, nullptr);
  critic_opt_.step(critic_params_.values(), critic_grad_);

  if (++state_.updates % cfg_.policy_delay == 0) {
    // Actor: J(mu) = -mean Q1(s, tanh(MLP(s))), through the updated critic's input; then both targets.
    const float* mu = actor_net_.forward(actor_params_.data(), obs, batch, w.actor);
    for (int64_t k = 0; k < B * A; ++k) w.pi_action[k] = std::tanh(mu[k]);
    baseline::join_rows(obs, w.pi_action.data(), B, O, A, w.sa.data());
    const float* p1 = w.critic_pi.forward_q1(critic_params_.data(), w.sa.data(), batch);
    double actor_loss = 0.0;
    for (int64_t b = 0; b < B; ++b) {
      actor_loss -= p1[b];
      w.dq1[b] = -1.0f / static_cast<float>(B);
    }
    w.critic_pi.backward(critic_params_.data(), w.dq1.data(), nullptr, nullptr, w.dx.data(), nullptr);
    for (int64_t b = 0; b < B; ++b)
      for (int64_t i = 0; i < A; ++i) {
        const float a = w.pi_action[b * A + i];
        w.d_actor_out[b * A + i] = w.dx[b * S + O + i] * (1.0f - a * a);
      }
    std::fill(actor_grad_.begin(), actor_grad_.end(), 0.0f);
    actor_net_.backward(actor_params_.data(), w.actor, w.d_actor_out.data(), actor_grad_.data(), nullptr);
    actor_opt_.step(actor_params_.values(), actor_grad_);
    nn::polyak_average(actor_target_params_.values(), actor_params_.values(), cfg_.tau);
    nn::polyak_average(critic_target_params_.values(), critic_params_.values(), cfg_.tau);
    state_.last_actor_loss = actor_loss / static_cast<double>(B);
  }
  stats.add("critic_loss", baseline::as_float32(critic_loss));
  stats.add("actor_loss", baseline::as_float32(state_.last_actor_loss));
  stats.add("q_mean", q_sum / static_cast<double>(B));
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

std::optional<PolicyDescription> Td3Agent::describe_policy() const {
  // act(explore=false): tanh(mu(s)).
  PolicyDescription p;
  p.algo = name();
  p.obs_dim = static_cast<int>(obs_dim_);
  p.act_dim = static_cast<int>(act_dim_);
  const auto& shape = actor_net_.shape();
  p.layers = dense_policy_layers(
      shape.in, shape.hidden, shape.out,
      shape.activation == nn::Activation::Tanh ? PolicyActivation::Tanh : PolicyActivation::ReLU,
      actor_params_.data());
  p.output = PolicyOutput::Tanh;
  return p;
}

std::unique_ptr<Agent> make_td3_agent(const AgentContext& ctx) {
  return std::make_unique<Td3Agent>(ctx.spec, Td3Config::from(ctx.config, ctx.spec), ctx.seed);
}

}  // namespace finerl
