// Soft Actor-Critic (Haarnoja et al. 2018b), following SB3's SAC step by step:
//   act:     a = tanh(mu(s) + sigma(s) eps)   (uniform random actions before learning starts)
//   update:  1. reparameterised sample a~ ~ pi(.|s), ln pi(a~|s) with the tanh correction (eq. 21)
//            2. temperature: J(alpha) = E[-ln alpha (ln pi(a~|s) + H_target)]                    (eq. 18)
//            3. critics: y = c r + gamma (1 - done) [min_k Q'_k(s', a') - alpha ln pi(a'|s')], a' ~ pi(.|s')
//               J(Q) = 1/2 sum_k E (Q_k(s, a) - y)^2                                            (eq. 5)
//            4. actor: J(pi) = E[alpha ln pi(a~|s) - min_k Q_k(s, a~)]                            (eq. 7)
//            5. Polyak: Q' <- (1 - tau) Q' + tau Q
// The gradients are written out by hand on the flat-buffer engine (nn/dense_mlp.hpp): the update is the one
// LibTorch's autograd computed before (a test replays it in LibTorch and compares every parameter).
#include "finerl/algo/sac.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "finerl/algo/dense_twin_q.hpp"
#include "finerl/algo/sac_agent.hpp"
#include "finerl/algo/step_record.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/time_scaling.hpp"
#include "finerl/nn/distributions.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/optim.hpp"

namespace finerl {

SacConfig SacConfig::from(const Config& c, const EnvSpec& spec) {
  SacConfig r;
  const TimeScaling ts{spec.time_divisor};
  r.gamma = ts.gamma(c.get_double("sac.gamma", r.gamma, Range::closed(0.0, 1.0)));
  r.tau = c.get_double("sac.tau", r.tau, Range{0.0, 1.0, true, false});
  const double lr = c.get_double("sac.lr", 3e-4, Range::positive());
  r.actor_lr = c.get_double("sac.actor_lr", lr, Range::positive());
  r.critic_lr = c.get_double("sac.critic_lr", lr, Range::positive());
  r.alpha_lr = c.get_double("sac.alpha_lr", lr, Range::positive());
  r.adam_eps = c.get_double("sac.adam_eps", r.adam_eps, Range::positive());
  r.batch_size = static_cast<int>(c.get_int("sac.batch_size", r.batch_size, Range::closed(1, 1 << 20)));
  r.buffer_size = ts.steps(c.get_int("sac.buffer_size", r.buffer_size, Range::at_least(1)));
  r.learning_starts = ts.steps(c.get_int("sac.learning_starts", r.learning_starts, Range::non_negative()));
  r.update_every = ts.steps(c.get_int("sac.update_every", r.update_every, Range::at_least(1)));
  r.gradient_steps = c.get_int("sac.gradient_steps", r.gradient_steps, Range::at_least(1));
  r.target_update_interval =
      c.get_int("sac.target_update_interval", r.target_update_interval, Range::at_least(1));
  const auto hidden = baseline::read_hidden(c, "sac.hidden", {256, 256});
  r.actor_hidden = baseline::read_hidden(c, "sac.actor_hidden", hidden);
  r.critic_hidden = baseline::read_hidden(c, "sac.critic_hidden", hidden);
  r.auto_alpha = c.get_bool("sac.auto_alpha", r.auto_alpha);
  r.alpha = c.get_double("sac.alpha", r.alpha, Range::positive());
  r.target_entropy =
      c.get_double("sac.target_entropy", -static_cast<double>(spec.action.dim()), Range::any());
  r.negative_critic = c.get_bool("sac.negative_critic", r.negative_critic);
  r.random_action_prob =
      c.get_double("sac.random_action_prob", r.random_action_prob, Range::closed(0.0, 1.0));
  r.random_warmup = c.get_bool("sac.random_warmup", r.random_warmup);
  r.reward_scale = c.get_double("sac.reward_scale", r.reward_scale, Range::positive());
  return r;
}

// The update's buffers, sized for the configured batch once (nothing below allocates after the first update).
struct SacAgent::Workspace {
  Workspace(int64_t batch, int64_t obs, int64_t act_dim, const nn::DenseShape& q)
      : eps(batch * act_dim),
        eps_next(batch * act_dim),
        pi_action(batch * act_dim),
        pi_std(batch * act_dim),
        pi_log_prob(batch),
        next_action(batch * act_dim),
        next_log_prob(batch),
        y(batch),
        sa(batch * (obs + act_dim)),
        next_sa(batch * (obs + act_dim)),
        pi_sa(batch * (obs + act_dim)),
        dq1(batch),
        dq2(batch),
        dx1(batch * (obs + act_dim)),
        dx2(batch * (obs + act_dim)),
        d_actor_out(batch * 2 * act_dim),
        critic(q),
        target(q),
        critic_pi(q),
        eps_tensor(torch::from_blob(eps.data(), {batch * act_dim})),
        eps_next_tensor(torch::from_blob(eps_next.data(), {batch * act_dim})) {}
  std::vector<float> eps, eps_next;                   // N(0, 1) noise of the two reparameterised samples
  std::vector<float> pi_action, pi_std, pi_log_prob;  // a~ = tanh(mu + sigma eps) at s, sigma, ln pi(a~|s)
  std::vector<float> next_action, next_log_prob;      // a' ~ pi(.|s'), ln pi(a'|s')
  std::vector<float> y;                               // critic target
  std::vector<float> sa, next_sa, pi_sa;              // critic inputs [s, a], [s', a'], [s, a~]
  std::vector<float> dq1, dq2, dx1, dx2, d_actor_out;
  nn::DenseTape actor, actor_next, act;
  baseline::DenseTwinQ critic, target,
      critic_pi;                              // the critic at [s, a], the targets at [s', a'], at [s, a~]
  torch::Tensor eps_tensor, eps_next_tensor;  // views of eps, eps_next (drawn from the agent's generator)
};

SacAgent::~SacAgent() = default;

SacAgent::SacAgent(const EnvSpec& spec, const SacConfig& cfg, uint64_t seed)
    : cfg_(cfg),
      obs_dim_(static_cast<int64_t>(spec.observation.dim())),
      act_dim_(static_cast<int64_t>(spec.action.dim())),
      gen_(nn::make_generator(Rng::derive(seed, "sac/torch").next_u64())),
      replay_(ReplaySpec{cfg.buffer_size, static_cast<int>(spec.observation.dim()),
                         static_cast<int>(spec.action.dim()), 0, cfg.final_obs_capacity}) {
  nn::MlpSpec a;
  a.in = obs_dim_;
  a.hidden = cfg_.actor_hidden;
  a.out = 2 * act_dim_;
  a.activation = nn::Activation::ReLU;
  a.init = nn::Init::TorchDefault;
  actor_ = nn::Mlp(a, gen_);
  baseline::TwinQSpec q{obs_dim_,
                        act_dim_,
                        cfg_.critic_hidden,
                        nn::Activation::ReLU,
                        nn::Init::TorchDefault,
                        cfg_.negative_critic};
  critic_ = baseline::TwinQ(q, gen_);
  critic_target_ = baseline::TwinQ(q, gen_);
  nn::hard_update(*critic_target_, *critic_);
  set_requires_grad(*critic_target_, false);
  log_alpha_ = torch::full({1}, std::log(cfg_.alpha));

  auto ints = [](const std::vector<int64_t>& v) { return std::vector<int>(v.begin(), v.end()); };
  actor_net_ = nn::DenseMlp({static_cast<int>(obs_dim_), ints(cfg_.actor_hidden),
                             static_cast<int>(2 * act_dim_), nn::Activation::ReLU});
  q_net_ = nn::DenseMlp(
      {static_cast<int>(obs_dim_ + act_dim_), ints(cfg_.critic_hidden), 1, nn::Activation::ReLU});
  ws_ = std::make_unique<Workspace>(cfg_.batch_size, obs_dim_, act_dim_, q_net_.shape());
  actor_params_ = nn::FlatParams(*actor_, actor_net_.tensor_sizes());
  critic_params_ = nn::FlatParams(*critic_, nn::repeat_layout(q_net_.tensor_sizes(), 2));
  target_params_ = nn::FlatParams(*critic_target_, nn::repeat_layout(q_net_.tensor_sizes(), 2));
  actor_grad_.assign(actor_params_.size(), 0.0f);
  critic_grad_.assign(critic_params_.size(), 0.0f);
  actor_opt_ = nn::DenseAdam(actor_params_.size(), {cfg_.actor_lr, 0.9, 0.999, cfg_.adam_eps});
  critic_opt_ = nn::DenseAdam(critic_params_.size(), {cfg_.critic_lr, 0.9, 0.999, cfg_.adam_eps});
  alpha_opt_ = nn::DenseAdam(1, {cfg_.alpha_lr, 0.9, 0.999, cfg_.adam_eps});

  state_.explore = Rng::derive(seed, "sac/explore");
  state_.replay = Rng::derive(seed, "sac/replay");
  fields_.module("agent/actor", *actor_)
      .module("agent/critic", *critic_)
      .module("agent/critic_target", *critic_target_)
      .tensor("agent/log_alpha", log_alpha_)
      .adam("agent/opt/actor", *actor_, actor_opt_)
      .adam("agent/opt/critic", *critic_, critic_opt_)
      .adam("agent/opt/alpha", log_alpha_, alpha_opt_);
  baseline::add_off_policy_fields(fields_, state_, replay_, gen_);
}

void SacAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  if (explore) {
    // Uniform until the first update, so the warm-up ends when learning starts even when the trainer's
    // train.learning_starts overrides this agent's schedule.
    const bool warmup = cfg_.random_warmup && state_.updates == 0;
    if (warmup || (cfg_.random_action_prob > 0.0 && state_.explore.bernoulli(cfg_.random_action_prob))) {
      for (int64_t i = 0; i < act_dim_; ++i)
        action[i] = static_cast<float>(state_.explore.uniform(-1.0, 1.0));
      return;
    }
  }
  check_observation_size(obs, obs_dim_);
  const float* p = actor_net_.forward(actor_params_.data(), obs.data(), 1, ws_->act);  // [mean, log_std]
  const double mean_max = cfg_.mean_max > 0.0 ? cfg_.mean_max : std::numeric_limits<double>::infinity();
  for (int64_t i = 0; i < act_dim_; ++i) {
    double u = std::clamp(static_cast<double>(p[i]), -mean_max, mean_max);
    if (explore) {
      const double log_std =
          std::clamp(static_cast<double>(p[act_dim_ + i]), cfg_.log_std_min, cfg_.log_std_max);
      u += std::exp(log_std) * state_.explore.normal();
    }
    action[i] = static_cast<float>(std::tanh(u));
  }
}

void SacAgent::observe(const Transition& t) {
  replay_.push(to_step_record(t));
  ++state_.steps;
}

namespace {

constexpr double kLog2 = 0.69314718055994530942;

// a = tanh(mu + sigma eps), ln pi(a|s) = sum_i [N(eps_i) - ln sigma_i - ln(1 - a_i^2)] (SAC eq. 21), from the
// actor's output [mean, log_std] rows; log_std clamped to [lo, hi], the mean to [-mean_max, mean_max]. sigma is
// stored when `std_out` is given.
void tanh_gaussian_rows(const float* out, const float* eps, int64_t batch, int64_t act, float lo, float hi,
                        float mean_max, float* action, float* log_prob, float* std_out) {
  const float c = static_cast<float>(0.5 * nn::kLog2Pi), ln2 = static_cast<float>(kLog2);
  for (int64_t b = 0; b < batch; ++b) {
    const float* row = out + b * 2 * act;
    float lp = 0.0f;
    for (int64_t i = 0; i < act; ++i) {
      const float log_std = std::clamp(row[act + i], lo, hi);
      const float sigma = std::exp(log_std);
      const float e = eps[b * act + i];
      const float u = std::clamp(row[i], -mean_max, mean_max) + sigma * e;
      // One exp for both tanh(u) and ln(1 - tanh(u)^2) = 2 (ln 2 - |u| - ln(1 + exp(-2|u|))).
      const float t = std::exp(-2.0f * std::fabs(u));
      action[b * act + i] = std::copysign((1.0f - t) / (1.0f + t), u);
      if (std_out != nullptr) std_out[b * act + i] = sigma;
      lp += -0.5f * e * e - log_std - c -
            2.0f * (ln2 - std::fabs(u) - std::log(1.0f + t));  // logf: glibc's log1pf is 5x slower
    }
    log_prob[b] = lp;
  }
}

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}
// ln sigmoid(h), stable.
double log_sigmoid(double h) {
  return h < 0.0 ? h - std::log1p(std::exp(h)) : -std::log1p(std::exp(-h));
}

}  // namespace

UpdateStats SacAgent::update() {
  UpdateStats stats;
  if (!replay_.can_sample()) return stats;
  Workspace& w = *ws_;
  const int64_t B = cfg_.batch_size, O = obs_dim_, A = act_dim_, S = O + A;
  replay_.sample_transitions(static_cast<int>(B), state_.replay, batch_);
  const float* obs = batch_.obs.data();
  const float* next_obs = batch_.next_obs.data();
  const int batch = static_cast<int>(B);
  const bool negative = cfg_.negative_critic;
  auto head = [negative](float h) { return negative ? static_cast<float>(log_sigmoid(h)) : h; };
  // dq/dh of the head: 1, or sigmoid(-h) for Q = ln sigmoid(h).
  auto head_grad = [negative](float h) { return negative ? static_cast<float>(sigmoid(-h)) : 1.0f; };
  const float log_std_lo = static_cast<float>(cfg_.log_std_min),
              log_std_hi = static_cast<float>(cfg_.log_std_max);
  const float mean_max =
      cfg_.mean_max > 0.0 ? static_cast<float>(cfg_.mean_max) : std::numeric_limits<float>::infinity();

  // 1. Reparameterised action a~ at s (noise drawn first, as before the engine moved: same stream order).
  w.eps_tensor.normal_(0.0, 1.0, gen_);
  const float* out = actor_net_.forward(actor_params_.data(), obs, batch, w.actor);
  tanh_gaussian_rows(out, w.eps.data(), B, A, log_std_lo, log_std_hi, mean_max, w.pi_action.data(),
                     w.pi_log_prob.data(), w.pi_std.data());

  // 2. Temperature (eq. 18), before the critic as in SB3: dJ/d ln alpha = -E[ln pi(a~|s) + H_target].
  float* log_alpha = log_alpha_.data_ptr<float>();
  if (cfg_.auto_alpha) {
    double mean = 0.0;
    for (int64_t b = 0; b < B; ++b) mean += w.pi_log_prob[b] + cfg_.target_entropy;
    mean /= static_cast<double>(B);
    stats.add("alpha_loss", baseline::as_float32(-static_cast<double>(*log_alpha) * mean));
    const float grad = static_cast<float>(-mean);
    alpha_opt_.step({log_alpha, 1}, {&grad, 1});
  }
  const float alpha = std::exp(*log_alpha);

  // 3. Critics (eq. 5) against the soft target of the target critics.
  w.eps_next_tensor.normal_(0.0, 1.0, gen_);
  const float* next_out = actor_net_.forward(actor_params_.data(), next_obs, batch, w.actor_next);
  tanh_gaussian_rows(next_out, w.eps_next.data(), B, A, log_std_lo, log_std_hi, mean_max,
                     w.next_action.data(), w.next_log_prob.data(), nullptr);
  baseline::join_rows(next_obs, w.next_action.data(), B, O, A, w.next_sa.data());
  const auto [tq1, tq2] = w.target.forward(target_params_.data(), w.next_sa.data(), batch);
  const float gamma = static_cast<float>(cfg_.gamma), reward_scale = static_cast<float>(cfg_.reward_scale);
  for (int64_t b = 0; b < B; ++b) {
    const float soft_q = std::min(head(tq1[b]), head(tq2[b])) - alpha * w.next_log_prob[b];
    w.y[b] = reward_scale * batch_.reward[b] + (1.0f - batch_.terminal[b]) * gamma * soft_q;
  }
  baseline::join_rows(obs, batch_.action.data(), B, O, A, w.sa.data());
  const auto [h1, h2] = w.critic.forward(critic_params_.data(), w.sa.data(), batch);
  // J(Q) = 1/2 [mean (Q1 - y)^2 + mean (Q2 - y)^2]: dJ/dQk = (Qk - y) / B.
  double se1 = 0.0, se2 = 0.0, q_sum = 0.0;
  for (int64_t b = 0; b < B; ++b) {
    const float q1 = head(h1[b]), q2 = head(h2[b]);
    const float e1 = q1 - w.y[b], e2 = q2 - w.y[b];
    se1 += static_cast<double>(e1) * e1;
    se2 += static_cast<double>(e2) * e2;
    q_sum += q1;
    w.dq1[b] = e1 / static_cast<float>(B) * head_grad(h1[b]);
    w.dq2[b] = e2 / static_cast<float>(B) * head_grad(h2[b]);
  }
  const double critic_loss = 0.5 * (se1 + se2) / static_cast<double>(B);
  std::fill(critic_grad_.begin(), critic_grad_.end(), 0.0f);
  w.critic.backward(critic_params_.data(), w.dq1.data(), w.dq2.data(), critic_grad_.data(), nullptr, nullptr);
  critic_opt_.step(critic_params_.values(), critic_grad_);

  // 4. Actor (eq. 7) through the updated critics: J(pi) = mean[alpha ln pi(a~|s) - min_k Q_k(s, a~)].
  baseline::join_rows(obs, w.pi_action.data(), B, O, A, w.pi_sa.data());
  const auto [p1, p2] = w.critic_pi.forward(critic_params_.data(), w.pi_sa.data(), batch);
  double actor_loss = 0.0, log_prob_sum = 0.0;
  const float inv_b = 1.0f / static_cast<float>(B);
  for (int64_t b = 0; b < B; ++b) {
    const float q1 = head(p1[b]), q2 = head(p2[b]);
    actor_loss += alpha * w.pi_log_prob[b] - std::min(q1, q2);
    log_prob_sum += w.pi_log_prob[b];
    // d min(q1, q2): to the smaller one, half to each on a tie (torch's minimum backward).
    const float g1 = q1 < q2 ? 1.0f : (q1 == q2 ? 0.5f : 0.0f);
    w.dq1[b] = -inv_b * g1 * head_grad(p1[b]);
    w.dq2[b] = -inv_b * (1.0f - g1) * head_grad(p2[b]);
  }
  actor_loss /= static_cast<double>(B);
  w.critic_pi.backward(critic_params_.data(), w.dq1.data(), w.dq2.data(), nullptr, w.dx1.data(),
                       w.dx2.data());
  // Through a~ = tanh(u), u = mu + sigma eps, ln pi = sum [N(eps) - ln sigma - ln(1 - tanh(u)^2)]:
  //   dJ/du = dJ/da~ (1 - a~^2) + (alpha / B) 2 a~,   dJ/dmu = dJ/du,   dJ/d ln sigma = dJ/du sigma eps - alpha / B
  // (the Gaussian term's derivatives through u and through mu, sigma cancel); zero where log_std was clamped.
  const float a_b = alpha * inv_b;
  for (int64_t b = 0; b < B; ++b) {
    const float* row = out + b * 2 * A;
    float* d = w.d_actor_out.data() + b * 2 * A;
    for (int64_t i = 0; i < A; ++i) {
      const int64_t k = b * A + i;
      const float a = w.pi_action[k];
      const float da = w.dx1[b * S + O + i] + w.dx2[b * S + O + i];
      const float du = da * (1.0f - a * a) + 2.0f * a_b * a;
      d[i] = std::fabs(row[i]) <= mean_max ? du : 0.0f;  // zero where the mean was clamped
      const float raw = row[A + i];
      const bool inside = raw >= log_std_lo && raw <= log_std_hi;
      d[A + i] = inside ? du * w.pi_std[k] * w.eps[k] - a_b : 0.0f;
    }
  }
  std::fill(actor_grad_.begin(), actor_grad_.end(), 0.0f);
  actor_net_.backward(actor_params_.data(), w.actor, w.d_actor_out.data(), actor_grad_.data(), nullptr);
  actor_opt_.step(actor_params_.values(), actor_grad_);

  // 5. Targets.
  if (++state_.updates % cfg_.target_update_interval == 0)
    nn::polyak_average(target_params_.values(), critic_params_.values(), cfg_.tau);

  stats.add("critic_loss", baseline::as_float32(critic_loss));
  stats.add("actor_loss", baseline::as_float32(actor_loss));
  stats.add("alpha", alpha);
  stats.add("entropy", -log_prob_sum / static_cast<double>(B));
  stats.add("q_mean", q_sum / static_cast<double>(B));
  return stats;
}

void SacAgent::save(Archive& ar) const {
  fields_.save(ar);
}

void SacAgent::load(const Archive& ar) {
  fields_.load(ar);
}

void SacAgent::save_policy(Archive& ar) const {
  nn::save_module(ar, "policy/actor", *actor_);
}
void SacAgent::load_policy(const Archive& ar) {
  nn::load_module(ar, "policy/actor", *actor_);
}

bool SacAgent::export_policy(const std::string& path) const {
  nn::export_module(*actor_, path);
  return true;
}

std::optional<PolicyDescription> SacAgent::describe_policy() const {
  // act(explore=false): tanh(clamp(mu(s), +-mean_max)), mu the first half of the actor's [mean, log_std].
  PolicyDescription p;
  p.algo = name();
  p.obs_dim = static_cast<int>(obs_dim_);
  p.act_dim = static_cast<int>(act_dim_);
  const auto& shape = actor_net_.shape();
  p.layers = dense_policy_layers(shape.in, shape.hidden, shape.out, PolicyActivation::ReLU,
                                 actor_params_.data(), static_cast<int>(act_dim_));
  p.mean_clamp = cfg_.mean_max > 0.0 ? cfg_.mean_max : 0.0;
  p.output = PolicyOutput::Tanh;
  return p;
}

std::unique_ptr<Agent> make_sac_agent(const AgentContext& ctx) {
  return std::make_unique<SacAgent>(ctx.spec, SacConfig::from(ctx.config, ctx.spec), ctx.seed);
}

}  // namespace finerl
