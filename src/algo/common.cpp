#include "finerl/algo/common.hpp"

#include <cmath>

#include "finerl/algo/step_record.hpp"
#include "finerl/core/error.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/optim.hpp"

namespace finerl::acer {

namespace {
constexpr double kLog2Pi = 1.8378770664093453;
torch::Tensor view(const std::vector<float>& v, std::vector<int64_t> shape) {
  // The buffer is only read through these views; from_blob needs a non-const pointer.
  return torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat32);
}
}  // namespace

// ---- math
// ------------------------------------------------------------------------------------------------------

torch::Tensor soft_truncate(const torch::Tensor& x, double b) {
  return b * torch::tanh(x / b);
}

torch::Tensor ratio_from_log(const torch::Tensor& log_ratio) {
  return torch::exp(torch::clamp(log_ratio, -kLogRatioClamp, kLogRatioClamp));
}

torch::Tensor bound_penalty(const torch::Tensor& mean, double beta) {
  return beta * torch::relu(mean.abs() - 1.0).pow(2).sum(-1);
}

torch::Tensor gaussian_log_density(const torch::Tensor& x, const torch::Tensor& mean,
                                   const torch::Tensor& std) {
  const auto z = (x - mean) / std;
  const double d = static_cast<double>(x.size(-1));
  return -0.5 * z.pow(2).sum(-1) - torch::log(std).expand_as(z).sum(-1) - 0.5 * d * kLog2Pi;
}

torch::Tensor ar1_step_log_density(const torch::Tensor& xi, const torch::Tensor& prev,
                                   const torch::Tensor& has_prev, double alpha, const torch::Tensor& std) {
  const int64_t L = xi.size(1);
  const auto hp = has_prev.view({-1, 1, 1});
  // xi_{k-1} for every k (xi_{-1} = prev, zeroed at an episode start).
  auto shifted = torch::cat({(prev.unsqueeze(1) * hp), xi.narrow(1, 0, L - 1)}, 1);
  const double c = std::sqrt(1.0 - alpha * alpha);
  // Step std: sqrt(1 - alpha^2) std, except std itself for the first step of an episode.
  auto first = torch::zeros({xi.size(0), L, 1}, xi.options());
  first.narrow(1, 0, 1).copy_(1.0 - hp);
  const auto sd = std.view({1, 1, -1}) * (c + (1.0 - c) * first);
  return gaussian_log_density(xi, alpha * shifted, sd);
}

torch::Tensor discounted_sum(const torch::Tensor& reward, double gamma) {
  const auto pw = torch::pow(gamma, torch::arange(reward.size(1), reward.options()));
  return (reward * pw).sum(1);
}

torch::Tensor n_step_advantages(const torch::Tensor& reward, const torch::Tensor& values,
                                const torch::Tensor& length, const torch::Tensor& terminal, double gamma) {
  const int64_t B = reward.size(0), n = reward.size(1);
  const auto opts = reward.options();
  // R_m = sum_{k<m} gamma^k r_k for m = 0..n (rewards are zero past L, so R stays at R_L there).
  auto R = torch::zeros({B, n + 1}, opts);
  R.narrow(1, 1, n).copy_(torch::cumsum(reward * torch::pow(gamma, torch::arange(n, opts)), 1));
  const auto m = torch::arange(1, n + 1, length.options()).unsqueeze(0);  // [1, n]
  const auto L = length.unsqueeze(1);                                     // [B, 1]
  const auto m_eff = torch::minimum(m, L);                                // repeat m = L past the window end
  const auto at_end = (m_eff == L).to(opts.dtype());
  const auto boot = 1.0 - terminal.unsqueeze(1) * at_end;  // no bootstrap through a true terminal
  const auto disc = torch::pow(gamma, m_eff.to(opts.dtype()));
  return R.gather(1, m_eff) + disc * boot * values.gather(1, m_eff) - values.narrow(1, 0, 1);
}

// ---- replay glue
// -----------------------------------------------------------------------------------------------

WindowTensors window_tensors(const WindowBatch& w, int obs_dim, int act_dim, int beh_dim) {
  const int64_t B = w.batch, n = w.max_len;
  WindowTensors t;
  t.obs = view(w.obs, {B, n + 1, obs_dim});
  t.action = view(w.action, {B, n, act_dim});
  t.mask = view(w.mask, {B, n});
  t.reward = view(w.reward, {B, n}) * t.mask;  // the buffer zero-fills past L; n-step sums rely on it
  t.behaviour = view(w.behaviour, {B, n, beh_dim});
  t.length = torch::from_blob(const_cast<int32_t*>(w.length.data()), {B}, torch::kInt32).to(torch::kInt64);
  t.terminal = view(w.terminal, {B});
  t.has_prev = view(w.has_prev, {B});
  t.prev_obs = view(w.prev_obs, {B, obs_dim});
  t.prev_action = view(w.prev_action, {B, act_dim});
  t.prev_behaviour = view(w.prev_behaviour, {B, beh_dim});
  return t;
}

// ---- config
// ----------------------------------------------------------------------------------------------------

CommonConfig CommonConfig::read(const Config& c, const std::string& s, const CommonConfig& d) {
  CommonConfig r;
  const auto k = [&](const char* name) { return s + "." + name; };
  r.gamma = c.get_double(k("gamma"), d.gamma, Range::open(0.0, 1.0));
  r.std = c.get_double(k("std"), d.std, Range::positive());
  r.actor_lr = c.get_double(k("actor_lr"), d.actor_lr, Range::positive());
  r.critic_lr = c.get_double(k("critic_lr"), d.critic_lr, Range::positive());
  r.b = c.get_double(k("b"), d.b, Range::positive());
  r.beta = c.get_double(k("beta"), d.beta, Range::non_negative());
  r.adam_eps = c.get_double(k("adam_eps"), d.adam_eps, Range::positive());
  r.memory_size = c.get_int(k("memory_size"), d.memory_size, Range::at_least(1));
  r.learning_starts = c.get_int(k("learning_starts"), d.learning_starts, Range::non_negative());
  r.batch_size = c.get_int(k("batch_size"), d.batch_size, Range::at_least(1));
  r.update_every = c.get_int(k("update_every"), d.update_every, Range::at_least(1));
  r.actor_hidden = c.get_int_list(k("actor_hidden"), d.actor_hidden, Range::at_least(1));
  r.critic_hidden = c.get_int_list(k("critic_hidden"), d.critic_hidden, Range::at_least(1));
  r.activation = c.get_string(k("activation"), d.activation, {"tanh", "relu"});
  r.init = c.get_string(k("init"), d.init, {"normc", "torch"});
  return r;
}

// ---- init
// ------------------------------------------------------------------------------------------------------

void init_mlp(nn::MlpImpl& mlp, nn::Init init, double head_gain, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  std::vector<torch::nn::LinearImpl*> lins;
  for (const auto& child : mlp.children())
    if (auto* lin = dynamic_cast<torch::nn::LinearImpl*>(child.get())) lins.push_back(lin);
  for (size_t i = 0; i < lins.size(); ++i) {
    auto& w = lins[i]->weight;
    const double in = static_cast<double>(w.size(1));
    if (init == nn::Init::Normc) {
      // OpenAI baselines' normc: every output unit's incoming weights have unit L2 norm (times the gain).
      auto r = torch::randn(w.sizes(), gen, w.options());
      const double gain = i + 1 == lins.size() ? head_gain : 1.0;
      w.copy_(r * (gain / r.pow(2).sum(1, true).sqrt()));
      lins[i]->bias.zero_();
    } else {
      // torch's Linear default: kaiming_uniform(a = sqrt(5)) = U(-1/sqrt(in), 1/sqrt(in)), same bound for
      // bias.
      const double bound = 1.0 / std::sqrt(in);
      w.uniform_(-bound, bound, gen);
      lins[i]->bias.uniform_(-bound, bound, gen);
    }
  }
}

// ---- base agent
// ------------------------------------------------------------------------------------------------

AcerAgentBase::AcerAgentBase(const AgentContext& ctx, std::string section, const CommonConfig& cfg,
                             int critic_extra_inputs, int behaviour_dim)
    : spec_(ctx.spec),
      section_(std::move(section)),
      cfg_(cfg),
      ts_{ctx.spec.time_divisor},
      obs_dim_(static_cast<int>(ctx.spec.observation.dim())),
      act_dim_(static_cast<int>(ctx.spec.action.dim())),
      gamma_(ts_.gamma(cfg.gamma)) {
  const auto act = nn::parse_activation(cfg_.activation);
  const auto init = nn::parse_init(cfg_.init);
  auto gen = nn::make_generator(Rng::derive(ctx.seed, section_ + "/init").next_u64());
  actor_ = nn::Mlp(nn::MlpSpec{obs_dim_, cfg_.actor_hidden, act_dim_, act, init});
  critic_ = nn::Mlp(nn::MlpSpec{obs_dim_ + critic_extra_inputs, cfg_.critic_hidden, 1, act, init});
  init_mlp(*actor_, init, 1.0, gen);
  init_mlp(*critic_, init, 1.0, gen);
  actor_opt_ = nn::make_adam(actor_->parameters(), {cfg_.actor_lr, 0.9, 0.999, cfg_.adam_eps});
  critic_opt_ = nn::make_adam(critic_->parameters(), {cfg_.critic_lr, 0.9, 0.999, cfg_.adam_eps});
  replay_ = std::make_unique<ReplayBuffer>(
      ReplaySpec{ts_.steps(cfg_.memory_size), obs_dim_, act_dim_, behaviour_dim});
  explore_rng_ = Rng::derive(ctx.seed, section_ + "/explore");
  replay_rng_ = Rng::derive(ctx.seed, section_ + "/replay");
  std_t_ = torch::full({act_dim_}, cfg_.std, torch::kFloat32);
  behaviour_.assign(static_cast<size_t>(behaviour_dim), 0.0f);
  mean_buf_.assign(static_cast<size_t>(act_dim_), 0.0f);
}

UpdateSchedule AcerAgentBase::schedule() const {
  // Learning start x d, one update every d env steps (updates per physical second unchanged; sources in
  // docs/presets.md, "Time divisor d: which rule comes from where").
  return {ts_.steps(cfg_.learning_starts), ts_.steps(cfg_.update_every), 1};
}

void AcerAgentBase::actor_mean(std::span<const float> obs, std::span<float> out) {
  torch::InferenceMode guard;
  const auto x = torch::from_blob(const_cast<float*>(obs.data()), {1, obs_dim_}, torch::kFloat32);
  const auto y = actor_->forward(x).contiguous();
  std::copy_n(y.data_ptr<float>(), act_dim_, out.data());
}

double AcerAgentBase::sample_gaussian(double std, std::span<float> action) {
  double logp = 0.0;
  for (size_t i = 0; i < mean_buf_.size(); ++i) {
    const double z = explore_rng_.normal();
    action[i] = static_cast<float>(mean_buf_[i] + std * z);
    logp += -0.5 * z * z - std::log(std) - 0.5 * kLog2Pi;
  }
  return logp;
}

void AcerAgentBase::act_white(std::span<const float> obs, bool explore, std::span<float> action) {
  actor_mean(obs, mean_buf_);
  if (!explore) {
    std::copy(mean_buf_.begin(), mean_buf_.end(), action.begin());
    return;
  }
  behaviour_[0] = static_cast<float>(sample_gaussian(cfg_.std, action));
}

void AcerAgentBase::act_ar1(std::span<const float> obs, bool explore, std::span<float> action,
                            Ar1Process& noise, std::span<float> xi) {
  actor_mean(obs, mean_buf_);
  if (!explore) {
    std::copy(mean_buf_.begin(), mean_buf_.end(), action.begin());
    return;
  }
  noise.sample(explore_rng_, xi);
  for (size_t k = 0; k < mean_buf_.size(); ++k) {
    action[k] = mean_buf_[k] + xi[k];
    behaviour_[k] = mean_buf_[k];
  }
}

WindowTensors AcerAgentBase::sample_windows(int n, int behaviour_dim, bool flagged_starts) {
  WindowRequest req;
  req.batch = static_cast<int>(cfg_.batch_size);
  req.max_len = n;
  req.flagged_starts = flagged_starts;
  replay_->sample_windows(req, replay_rng_, window_);
  return window_tensors(window_, obs_dim_, act_dim_, behaviour_dim);
}

void AcerAgentBase::push(const Transition& t, bool flagged) {
  replay_->push(to_step_record(t, behaviour_, flagged));
  ++env_steps_;
}

void AcerAgentBase::step(const torch::Tensor& actor_loss, const torch::Tensor& critic_loss) {
  actor_opt_->zero_grad();
  critic_opt_->zero_grad();
  actor_loss.backward({}, /*retain_graph=*/true, false, actor_->parameters());
  critic_loss.backward({}, false, false, critic_->parameters());
  actor_opt_->step();
  critic_opt_->step();
}

void AcerAgentBase::finish_stats(UpdateStats& s, const Losses& l) {
  ++updates_;
  s.add("actor_loss", l.actor.item<double>());
  s.add("critic_loss", l.critic.item<double>());
  s.add("rho_mean", l.rho.mean().item<double>());
  s.add("rho_max", l.rho.max().item<double>());
  s.add("d_mean", l.d.mean().item<double>());
  s.add("d_abs", l.d.abs().mean().item<double>());
}

void AcerAgentBase::save(Archive& ar) const {
  nn::save_module(ar, "agent/actor", *actor_);
  nn::save_module(ar, "agent/critic", *critic_);
  nn::save_optimizer(ar, "agent/actor_opt", *actor_opt_);
  nn::save_optimizer(ar, "agent/critic_opt", *critic_opt_);
  replay_->save(ar, "agent/replay");
  ar.put_rng("agent/rng/explore", explore_rng_);
  ar.put_rng("agent/rng/replay", replay_rng_);
  ar.put_vector("agent/behaviour", behaviour_);
  ar.put("agent/env_steps", env_steps_);
  ar.put("agent/updates", updates_);
  ar.put_string("agent/algo", section_);
  save_extra(ar);
}

void AcerAgentBase::load(const Archive& ar) {
  if (ar.has("agent/algo") && ar.get_string("agent/algo") != section_)
    throw CheckpointError("checkpoint holds a '" + ar.get_string("agent/algo") + "' agent, not '" + section_ +
                          "'");
  nn::load_module(ar, "agent/actor", *actor_);
  nn::load_module(ar, "agent/critic", *critic_);
  nn::load_optimizer(ar, "agent/actor_opt", *actor_opt_);
  nn::load_optimizer(ar, "agent/critic_opt", *critic_opt_);
  replay_->load(ar, "agent/replay");
  ar.get_rng("agent/rng/explore", explore_rng_);
  ar.get_rng("agent/rng/replay", replay_rng_);
  ar.get_into("agent/behaviour", std::span<float>(behaviour_));
  env_steps_ = ar.get<int64_t>("agent/env_steps");
  updates_ = ar.get<int64_t>("agent/updates");
  load_extra(ar);
}

void AcerAgentBase::save_policy(Archive& ar) const {
  nn::save_module(ar, "policy/actor", *actor_);
  ar.put_string("policy/algo", section_);
}

void AcerAgentBase::load_policy(const Archive& ar) {
  if (ar.has("policy/algo") && ar.get_string("policy/algo") != section_)
    throw CheckpointError("policy file holds a '" + ar.get_string("policy/algo") + "' policy, not '" +
                          section_ + "'");
  nn::load_module(ar, "policy/actor", *actor_);
}

bool AcerAgentBase::export_policy(const std::string& path) const {
  nn::export_module(*actor_, path);
  return true;
}

}  // namespace finerl::acer
