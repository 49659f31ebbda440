// Soft Actor-Critic (Haarnoja et al. 2018b), following SB3's SAC step by step:
//   act:     a = tanh(mu(s) + sigma(s) eps)   (uniform random actions before learning starts)
//   update:  1. reparameterised sample a~ ~ pi(.|s), ln pi(a~|s) with the tanh correction (eq. 21)
//            2. temperature: J(alpha) = E[-ln alpha (ln pi(a~|s) + H_target)]                    (eq. 18)
//            3. critics: y = c r + gamma (1 - done) [min_k Q'_k(s', a') - alpha ln pi(a'|s')], a' ~ pi(.|s')
//               J(Q) = 1/2 sum_k E (Q_k(s, a) - y)^2                                            (eq. 5)
//            4. actor: J(pi) = E[alpha ln pi(a~|s) - min_k Q_k(s, a~)]                            (eq. 7)
//            5. Polyak: Q' <- (1 - tau) Q' + tau Q
#include "finerl/algo/sac.hpp"

#include <cmath>

#include "finerl/algo/sac_agent.hpp"
#include "finerl/algo/step_record.hpp"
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

SacAgent::SacAgent(const EnvSpec& spec, const SacConfig& cfg, uint64_t seed)
    : cfg_(cfg),
      obs_dim_(static_cast<int64_t>(spec.observation.dim())),
      act_dim_(static_cast<int64_t>(spec.action.dim())),
      gen_(nn::make_generator(Rng::derive(seed, "sac/torch").next_u64())),
      replay_(ReplaySpec{cfg.buffer_size, static_cast<int>(spec.observation.dim()),
                         static_cast<int>(spec.action.dim())}),
      obs_row_(obs_dim_) {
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
  log_alpha_ = torch::full({1}, std::log(cfg_.alpha)).requires_grad_(cfg_.auto_alpha);
  actor_opt_ = nn::make_adam(actor_->parameters(), {cfg_.actor_lr, 0.9, 0.999, cfg_.adam_eps});
  critic_opt_ = nn::make_adam(critic_->parameters(), {cfg_.critic_lr, 0.9, 0.999, cfg_.adam_eps});
  alpha_opt_ = nn::make_adam({log_alpha_}, {cfg_.alpha_lr, 0.9, 0.999, cfg_.adam_eps});
  state_.explore = Rng::derive(seed, "sac/explore");
  state_.replay = Rng::derive(seed, "sac/replay");
  fields_.module("agent/actor", *actor_)
      .module("agent/critic", *critic_)
      .module("agent/critic_target", *critic_target_)
      .tensor("agent/log_alpha", log_alpha_)
      .optimizer("agent/opt/actor", *actor_opt_)
      .optimizer("agent/opt/critic", *critic_opt_)
      .optimizer("agent/opt/alpha", *alpha_opt_);
  baseline::add_off_policy_fields(fields_, state_, replay_, gen_);
}

std::pair<torch::Tensor, torch::Tensor> SacAgent::mean_log_std(const torch::Tensor& obs) {
  auto out = actor_->forward(obs);
  auto mean = out.narrow(1, 0, act_dim_);
  auto log_std = out.narrow(1, act_dim_, act_dim_).clamp(cfg_.log_std_min, cfg_.log_std_max);
  return {mean, log_std};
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
  torch::InferenceMode guard;
  const auto out = actor_->forward(obs_row_.set(obs));  // [1, 2A] = [mean, log_std]
  const float* p = out.data_ptr<float>();
  for (int64_t i = 0; i < act_dim_; ++i) {
    double u = p[i];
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

UpdateStats SacAgent::update() {
  UpdateStats stats;
  if (!replay_.can_sample()) return stats;
  replay_.sample_transitions(cfg_.batch_size, state_.replay, batch_);
  const auto b = baseline::as_tensors(batch_, obs_dim_, act_dim_);

  // 1. Reparameterised action at s.
  auto [mean, log_std] = mean_log_std(b.obs);
  const auto pi = nn::tanh_gaussian_sample(mean, log_std, gen_);

  // 2. Temperature (eq. 18), before the critic as in SB3.
  if (cfg_.auto_alpha) {
    const auto alpha_loss = -(log_alpha_ * (pi.log_prob.detach() + cfg_.target_entropy)).mean();
    alpha_opt_->zero_grad();
    alpha_loss.backward();
    alpha_opt_->step();
    stats.add("alpha_loss", alpha_loss.item<double>());
  }
  const auto alpha = log_alpha_.detach().exp();

  // 3. Critics (eq. 5) against the soft target of the target critics.
  torch::Tensor y;
  {
    torch::NoGradGuard no_grad;
    auto [next_mean, next_log_std] = mean_log_std(b.next_obs);
    const auto next = nn::tanh_gaussian_sample(next_mean, next_log_std, gen_);
    const auto soft_q = critic_target_->min_q(b.next_obs, next.action) - alpha * next.log_prob;
    y = cfg_.reward_scale * b.reward + (1.0 - b.terminal) * cfg_.gamma * soft_q;
  }
  auto [q1, q2] = critic_->forward(b.obs, b.action);
  const auto critic_loss = 0.5 * (torch::mse_loss(q1, y) + torch::mse_loss(q2, y));
  critic_opt_->zero_grad();
  critic_loss.backward();
  critic_opt_->step();

  // 4. Actor (eq. 7) through the updated critics; their weights need no gradient here.
  baseline::set_requires_grad(*critic_, false);
  const auto q_pi = critic_->min_q(b.obs, pi.action);
  const auto actor_loss = (alpha * pi.log_prob - q_pi).mean();
  actor_opt_->zero_grad();
  actor_loss.backward();
  actor_opt_->step();
  baseline::set_requires_grad(*critic_, true);

  // 5. Targets.
  if (++state_.updates % cfg_.target_update_interval == 0)
    nn::polyak_update(*critic_target_, *critic_, cfg_.tau);

  stats.add("critic_loss", critic_loss.item<double>());
  stats.add("actor_loss", actor_loss.item<double>());
  stats.add("alpha", alpha.item<double>());
  stats.add("entropy", -pi.log_prob.mean().item<double>());
  stats.add("q_mean", q1.mean().item<double>());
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

std::unique_ptr<Agent> make_sac_agent(const AgentContext& ctx) {
  return std::make_unique<SacAgent>(ctx.spec, SacConfig::from(ctx.config, ctx.spec), ctx.seed);
}

}  // namespace finerl
