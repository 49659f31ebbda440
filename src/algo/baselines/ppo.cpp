// PPO-Clip (Schulman et al. 2017) with GAE (Schulman et al. 2016), as SB3's PPO:
//   act:     a ~ N(mu(s), diag(exp(log_std))^2), state-independent log_std; the env gets clip(a, -1, 1)
//   observe: the rollout stores (normalised) s, the raw a, r, s' (true next obs), terminated, episode end
//   update:  V, V(s'), ln pi_old on the whole rollout in one batched pass; GAE(lambda); then `epochs` passes
//            over random minibatches of the clipped surrogate (eq. 7) + clipped value loss, Adam with
//            gradient-norm clipping; the iteration stops early when the minibatch approx KL exceeds
//            1.5 target_kl (SB3).
#include "finerl/algo/ppo.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "finerl/algo/ppo_agent.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/time_scaling.hpp"
#include "finerl/nn/distributions.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/optim.hpp"

namespace finerl {

PpoConfig PpoConfig::from(const Config& c, const EnvSpec& spec) {
  PpoConfig r;
  const TimeScaling ts{spec.time_divisor};
  r.gamma = ts.gamma(c.get_double("ppo.gamma", r.gamma, Range::closed(0.0, 1.0)));
  r.gae_lambda = c.get_double("ppo.gae_lambda", r.gae_lambda, Range::closed(0.0, 1.0));
  r.horizon = ts.steps(c.get_int("ppo.horizon", r.horizon, Range::at_least(2)));
  r.epochs = c.get_int("ppo.epochs", r.epochs, Range::at_least(1));
  r.minibatch = c.get_int("ppo.minibatch", r.minibatch, Range::at_least(1));
  r.lr = c.get_double("ppo.lr", r.lr, Range::positive());
  r.adam_eps = c.get_double("ppo.adam_eps", r.adam_eps, Range::positive());
  r.clip = c.get_double("ppo.clip", r.clip, Range::positive());
  r.vf_clip = c.get_double("ppo.vf_clip", r.vf_clip, Range::non_negative());
  r.target_kl = c.get_double("ppo.target_kl", r.target_kl, Range::non_negative());
  r.ent_coef = c.get_double("ppo.ent_coef", r.ent_coef, Range::any());
  r.vf_coef = c.get_double("ppo.vf_coef", r.vf_coef, Range::non_negative());
  r.max_grad_norm = c.get_double("ppo.max_grad_norm", r.max_grad_norm, Range::non_negative());
  r.log_std_init = c.get_double("ppo.log_std_init", r.log_std_init, Range::closed(-20.0, 2.0));
  r.normalize_advantage = c.get_bool("ppo.normalize_advantage", r.normalize_advantage);
  r.normalize_obs = c.get_bool("ppo.normalize_obs", r.normalize_obs);
  r.obs_clip = c.get_double("ppo.obs_clip", r.obs_clip, Range::positive());
  r.clip_actions = c.get_bool("ppo.clip_actions", r.clip_actions);
  r.reward_scale = c.get_double("ppo.reward_scale", r.reward_scale, Range::positive());
  const auto hidden = baseline::read_hidden(c, "ppo.hidden", {64, 64});
  r.actor_hidden = baseline::read_hidden(c, "ppo.actor_hidden", hidden);
  r.critic_hidden = baseline::read_hidden(c, "ppo.critic_hidden", hidden);
  r.activation = c.get_string("ppo.activation", r.activation, {"tanh", "relu"});
  if (r.minibatch > r.horizon)
    throw ConfigError("ppo.minibatch = " + std::to_string(r.minibatch) +
                      " is out of range: must be <= ppo.horizon x d = " + std::to_string(r.horizon));
  return r;
}

void compute_gae(std::span<const float> reward, std::span<const float> value,
                 std::span<const float> next_value, std::span<const uint8_t> terminated,
                 std::span<const uint8_t> episode_end, double gamma, double lambda,
                 std::span<float> advantage) {
  double next_adv = 0.0;
  for (size_t k = reward.size(); k-- > 0;) {
    const double bootstrap = terminated[k] ? 0.0 : gamma * next_value[k];
    const double delta = reward[k] + bootstrap - value[k];
    const bool last = k + 1 == reward.size() || episode_end[k];  // no A_{t+1} across an episode end
    next_adv = delta + (last ? 0.0 : gamma * lambda * next_adv);
    advantage[k] = static_cast<float>(next_adv);
  }
}

PpoLoss ppo_loss(const torch::Tensor& log_prob, const torch::Tensor& old_log_prob,
                 const torch::Tensor& advantage, const torch::Tensor& value, const torch::Tensor& old_value,
                 const torch::Tensor& returns, double clip, double vf_clip) {
  PpoLoss l;
  const auto log_ratio = log_prob - old_log_prob;
  const auto ratio = torch::exp(log_ratio);
  l.policy = -torch::min(ratio * advantage, ratio.clamp(1.0 - clip, 1.0 + clip) * advantage).mean();
  const auto unclipped = (value - returns).pow(2);
  if (vf_clip > 0.0) {
    const auto v_clipped = old_value + (value - old_value).clamp(-vf_clip, vf_clip);
    l.value = 0.5 * torch::max(unclipped, (v_clipped - returns).pow(2)).mean();
  } else {
    l.value = 0.5 * unclipped.mean();
  }
  torch::NoGradGuard no_grad;
  l.approx_kl = ((ratio - 1.0) - log_ratio).mean();
  l.clip_frac = ((ratio - 1.0).abs() > clip).to(torch::kFloat32).mean();
  return l;
}

void PpoAgent::Rollout::clear() {
  obs.clear();
  next_obs.clear();
  action.clear();
  reward.clear();
  terminated.clear();
  episode_end.clear();
}

PpoAgent::PpoAgent(const EnvSpec& spec, const PpoConfig& cfg, uint64_t seed)
    : cfg_(cfg),
      obs_dim_(static_cast<int64_t>(spec.observation.dim())),
      act_dim_(static_cast<int64_t>(spec.action.dim())),
      gen_(nn::make_generator(Rng::derive(seed, "ppo/torch").next_u64())),
      obs_rms_(spec.observation.dim()),
      norm_(spec.observation.dim()) {
  nn::MlpSpec a;
  a.in = obs_dim_;
  a.hidden = cfg_.actor_hidden;
  a.out = act_dim_;
  a.activation = nn::parse_activation(cfg_.activation);
  a.init = nn::Init::Normc;
  a.head_gain = 0.01;  // near-zero initial mean (as SB3's orthogonal 0.01 policy head)
  actor_ = nn::Mlp(a, gen_);
  actor_net_ = nn::DenseMlp({static_cast<int>(obs_dim_), std::vector<int>(a.hidden.begin(), a.hidden.end()),
                             static_cast<int>(act_dim_), a.activation});
  nn::MlpSpec v = a;
  v.hidden = cfg_.critic_hidden;
  v.out = 1;
  v.head_gain = 1.0;
  critic_ = nn::Mlp(v, gen_);
  log_std_ = torch::full({act_dim_}, cfg_.log_std_init).requires_grad_(true);
  params_ = actor_->parameters();
  for (auto& p : critic_->parameters()) params_.push_back(p);
  params_.push_back(log_std_);
  auto layout = actor_net_.tensor_sizes();
  const auto critic_layout =
      nn::DenseMlp(
          {static_cast<int>(obs_dim_), std::vector<int>(v.hidden.begin(), v.hidden.end()), 1, v.activation})
          .tensor_sizes();
  layout.insert(layout.end(), critic_layout.begin(), critic_layout.end());
  layout.push_back({act_dim_});
  flat_ = nn::FlatParams(params_, layout);
  grad_ = nn::attach_flat_grads(params_);
  opt_ = nn::DenseAdam(flat_.size(), {cfg_.lr, 0.9, 0.999, cfg_.adam_eps});
  state_.explore = Rng::derive(seed, "ppo/explore");
  state_.pending_action.assign(static_cast<size_t>(act_dim_), 0.0f);
  const auto h = static_cast<size_t>(cfg_.horizon);
  roll_.obs.reserve(h * static_cast<size_t>(obs_dim_));
  roll_.next_obs.reserve(h * static_cast<size_t>(obs_dim_));
  roll_.action.reserve(h * static_cast<size_t>(act_dim_));
  roll_.reward.reserve(h);
  roll_.terminated.reserve(h);
  roll_.episode_end.reserve(h);
  using Size = nn::StateFields::Size;
  fields_.module("agent/actor", *actor_)
      .module("agent/critic", *critic_)
      .tensor("agent/log_std", log_std_)
      .adam("agent/opt/all", params_, opt_)  // one Adam over actor, critic and log-std
      .renamed_from("agent/opt")
      .generator("agent/generator", gen_)
      .object("agent/obs_rms", obs_rms_)
      .vector("agent/rollout/obs", roll_.obs, Size::Any)
      .vector("agent/rollout/next_obs", roll_.next_obs, Size::Any)
      .vector("agent/rollout/action", roll_.action, Size::Any)
      .vector("agent/rollout/reward", roll_.reward, Size::Any)
      .vector("agent/rollout/terminated", roll_.terminated, Size::Any)
      .vector("agent/rollout/episode_end", roll_.episode_end, Size::Any)
      .rng("agent/rng/explore", state_.explore)
      .value("agent/steps", state_.steps)
      .value("agent/iterations", state_.iterations)
      .vector("agent/pending_action", state_.pending_action)
      .flag("agent/has_pending", state_.has_pending);
  policy_fields_.module("policy/actor", *actor_)
      .tensor("policy/log_std", log_std_)
      .object("policy/obs_rms", obs_rms_);
}

void PpoAgent::normalized(std::span<const float> obs, std::span<float> out) const {
  if (cfg_.normalize_obs)
    obs_rms_.normalize(obs, cfg_.obs_clip, out);
  else
    std::copy(obs.begin(), obs.end(), out.begin());
}

void PpoAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  if (explore && cfg_.normalize_obs) obs_rms_.update(obs);  // VecNormalize order: update, then normalise
  check_observation_size(obs, obs_dim_);
  normalized(obs, norm_);
  const float* m =
      actor_net_.forward(flat_.data(), norm_.data(), 1, act_tape_);  // the actor is first in flat_
  const float* ls = log_std_.data_ptr<float>();
  for (int64_t i = 0; i < act_dim_; ++i) {
    double a = m[i];
    if (explore) {
      a += std::exp(static_cast<double>(ls[i])) * state_.explore.normal();
      state_.pending_action[i] = static_cast<float>(a);
    }
    action[i] = static_cast<float>(cfg_.clip_actions ? std::clamp(a, -1.0, 1.0) : a);
  }
  if (explore) state_.has_pending = true;
}

void PpoAgent::observe(const Transition& t) {
  normalized(t.obs, norm_);
  roll_.obs.insert(roll_.obs.end(), norm_.begin(), norm_.end());
  normalized(t.next_obs, norm_);
  roll_.next_obs.insert(roll_.next_obs.end(), norm_.begin(), norm_.end());
  const auto& a = state_.has_pending ? std::span<const float>(state_.pending_action) : t.action;
  roll_.action.insert(roll_.action.end(), a.begin(), a.end());
  roll_.reward.push_back(static_cast<float>(cfg_.reward_scale * t.reward));
  roll_.terminated.push_back(t.terminated ? 1 : 0);
  roll_.episode_end.push_back(t.terminated || t.truncated ? 1 : 0);
  state_.has_pending = false;
  ++state_.steps;
}

UpdateStats PpoAgent::update() {
  UpdateStats stats;
  const int64_t n = rollout_size();
  if (n < 2) return stats;
  const auto f = torch::TensorOptions().dtype(torch::kFloat32);
  const auto obs = torch::from_blob(roll_.obs.data(), {n, obs_dim_}, f);
  const auto next_obs = torch::from_blob(roll_.next_obs.data(), {n, obs_dim_}, f);
  const auto act = torch::from_blob(roll_.action.data(), {n, act_dim_}, f);

  // The behaviour policy is the current one (no update since collection): old densities and values in one
  // pass.
  torch::Tensor old_log_prob, old_value, next_value;
  {
    torch::NoGradGuard no_grad;
    old_value = critic_->forward(obs).squeeze(-1).contiguous();
    next_value = critic_->forward(next_obs).squeeze(-1).contiguous();
    old_log_prob = nn::gaussian_log_prob(act, actor_->forward(obs), log_std_);
  }
  auto advantage = torch::empty({n}, f);
  compute_gae(roll_.reward, {old_value.data_ptr<float>(), static_cast<size_t>(n)},
              {next_value.data_ptr<float>(), static_cast<size_t>(n)}, roll_.terminated, roll_.episode_end,
              cfg_.gamma, cfg_.gae_lambda, {advantage.data_ptr<float>(), static_cast<size_t>(n)});
  const auto returns = advantage + old_value;

  double pg_sum = 0, v_sum = 0, kl_sum = 0, cf_sum = 0, last_kl = 0;
  int64_t steps = 0;
  bool stop = false;
  for (int64_t epoch = 0; epoch < cfg_.epochs && !stop; ++epoch) {
    const auto perm = torch::randperm(n, gen_, torch::TensorOptions().dtype(torch::kLong));
    for (int64_t start = 0; start < n; start += cfg_.minibatch) {
      const auto idx = perm.narrow(0, start, std::min(cfg_.minibatch, n - start));
      const auto o = obs.index_select(0, idx);
      const auto log_prob = nn::gaussian_log_prob(act.index_select(0, idx), actor_->forward(o), log_std_);
      auto adv = advantage.index_select(0, idx);
      if (cfg_.normalize_advantage && adv.size(0) > 1) adv = (adv - adv.mean()) / (adv.std() + 1e-8);
      const auto value = critic_->forward(o).squeeze(-1);
      const auto l =
          ppo_loss(log_prob, old_log_prob.index_select(0, idx), adv, value, old_value.index_select(0, idx),
                   returns.index_select(0, idx), cfg_.clip, cfg_.vf_clip);
      last_kl = l.approx_kl.item<double>();
      if (cfg_.target_kl > 0.0 && last_kl > 1.5 * cfg_.target_kl) {
        stop = true;  // SB3: checked before the step, the minibatch is not applied
        break;
      }
      const auto loss = l.policy - cfg_.ent_coef * nn::gaussian_entropy(log_std_) + cfg_.vf_coef * l.value;
      grad_.zero_();
      loss.backward();
      if (params_.front().grad().data_ptr() != grad_.data_ptr())
        throw std::logic_error("PpoAgent: a gradient left its flat buffer");
      if (cfg_.max_grad_norm > 0.0) {  // torch::nn::utils::clip_grad_norm_ over the one buffer
        const double norm = grad_.norm().item<double>();
        const double coef = cfg_.max_grad_norm / (norm + 1e-6);
        if (coef < 1.0) grad_.mul_(coef);
      }
      opt_.step(flat_.values(), {grad_.data_ptr<float>(), flat_.size()});
      pg_sum += l.policy.item<double>();
      v_sum += l.value.item<double>();
      kl_sum += last_kl;
      cf_sum += l.clip_frac.item<double>();
      ++steps;
    }
  }
  const double explained_var =
      1.0 - (returns - old_value).var().item<double>() / std::max(returns.var().item<double>(), 1e-12);
  roll_.clear();
  ++state_.iterations;
  const double k = std::max<int64_t>(steps, 1);
  stats.add("actor_loss", pg_sum / k);
  stats.add("critic_loss", v_sum / k);
  stats.add("entropy", nn::gaussian_entropy(log_std_).item<double>());
  stats.add("kl", kl_sum / k);
  stats.add("kl_last", last_kl);
  stats.add("clip_frac", cf_sum / k);
  stats.add("minibatch_steps", static_cast<double>(steps));
  stats.add("std", log_std_.detach().exp().mean().item<double>());
  stats.add("explained_variance", explained_var);
  stats.add("v_mean", old_value.mean().item<double>());
  return stats;
}

void PpoAgent::save(Archive& ar) const {
  fields_.save(ar);
}

void PpoAgent::load(const Archive& ar) {
  fields_.load(ar);
}

void PpoAgent::save_policy(Archive& ar) const {
  policy_fields_.save(ar);
}

void PpoAgent::load_policy(const Archive& ar) {
  policy_fields_.load(ar);
}

bool PpoAgent::export_policy(const std::string& path) const {
  // The deterministic policy is mean(normalise(s)): export the actor with the normaliser as two buffers.
  torch::nn::Module m;
  m.register_module("actor", actor_);
  m.register_buffer("obs_mean", torch::tensor(obs_rms_.mean, torch::kFloat64).to(torch::kFloat32));
  m.register_buffer("obs_var", torch::tensor(obs_rms_.var, torch::kFloat64).to(torch::kFloat32));
  m.register_buffer("obs_normalize", torch::tensor(cfg_.normalize_obs ? 1.0f : 0.0f));
  nn::export_module(m, path);
  return true;
}

std::optional<PolicyDescription> PpoAgent::describe_policy() const {
  // act(explore=false): the Gaussian mean of the (optionally normalised) observation, clipped to [-1, 1]
  // (ppo.clip_actions does it in the agent; without it the env clips).
  PolicyDescription p;
  p.algo = name();
  p.obs_dim = static_cast<int>(obs_dim_);
  p.act_dim = static_cast<int>(act_dim_);
  if (cfg_.normalize_obs) p.normalizer = PolicyNormalizer{obs_rms_.mean, obs_rms_.var, cfg_.obs_clip, 1e-8};
  const auto& shape = actor_net_.shape();
  p.layers = dense_policy_layers(
      shape.in, shape.hidden, shape.out,
      shape.activation == nn::Activation::Tanh ? PolicyActivation::Tanh : PolicyActivation::ReLU,
      flat_.data());  // the actor is first in flat_
  p.output = PolicyOutput::Clip;
  return p;
}

std::unique_ptr<Agent> make_ppo_agent(const AgentContext& ctx) {
  return std::make_unique<PpoAgent>(ctx.spec, PpoConfig::from(ctx.config, ctx.spec), ctx.seed);
}

}  // namespace finerl
