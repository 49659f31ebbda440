// Continuous Deep Advantage Updating (Tallec et al. 2019, Alg. 2; as the authors' ctallec/continuous-rl does
// it; docs/baselines.md, "CDAU").
// Time is physical: dt is the control period, the discount per step is gamma^(1/d) (= gamma_phys^dt), the
// step sizes are lr * dt, and exploration is an OU process in seconds, so the algorithm is invariant to the
// divisor d.
//   act:    a = clip(pi(s) + xi, -1, 1), xi ~ OU(theta, sigma) advanced by dt; pi(s) = tanh(MLP(s))
//   critic: A(s, a) = A~(s, a) - A~(s, pi(s))                      (advantage normalisation, pi detached)
//           Q(s, a) = V(s) + dt A(s, a),  y = r + gamma_step (1 - done) V'(s')
//           J = E (Q(s, a) - y)^2 over V and A~ together
//   actor:  J(pi) = -E A~(s, pi(s))
// The per-step reward r of finerl envs (base reward / d) plays the role of r_phys dt in the paper.
#include "finerl/algo/cdau.hpp"

#include <algorithm>

#include "finerl/algo/cdau_agent.hpp"
#include "finerl/algo/step_record.hpp"
#include "finerl/core/time_scaling.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/optim.hpp"

namespace finerl {

CdauConfig CdauConfig::from(const Config& c, const EnvSpec& spec) {
  CdauConfig r;
  const TimeScaling ts{spec.time_divisor};
  r.gamma = ts.gamma(c.get_double("cdau.gamma", r.gamma, Range::closed(0.0, 1.0)));
  const double base_dt = c.get_double("cdau.dt", 0.0, Range::half_open(0.0, 1.0));
  r.dt = base_dt > 0.0 ? base_dt / spec.time_divisor : spec.dt;
  if (!(r.dt > 0.0 && r.dt < 1.0))
    throw ConfigError("cdau.dt: the env's control period " + std::to_string(r.dt) +
                      " s is out of range for CDAU (RMSprop alpha = 1 - dt): must be in (0, 1); set cdau.dt");
  r.lr = c.get_double("cdau.lr", r.lr, Range::positive());
  r.actor_lr = c.get_double("cdau.actor_lr", r.lr, Range::positive());
  r.critic_lr = c.get_double("cdau.critic_lr", r.lr, Range::positive());
  r.theta = c.get_double("cdau.theta", r.theta, Range::positive());
  r.sigma = c.get_double("cdau.sigma", r.sigma, Range::non_negative());
  r.ou_euler = c.get_bool("cdau.ou_euler", r.ou_euler);
  r.batch_size = static_cast<int>(c.get_int("cdau.batch_size", r.batch_size, Range::closed(1, 1 << 20)));
  r.buffer_size = ts.steps(c.get_int("cdau.buffer_size", r.buffer_size, Range::at_least(1)));
  r.learning_starts = ts.steps(c.get_int("cdau.learning_starts", r.learning_starts, Range::non_negative()));
  r.update_every = c.get_int("cdau.update_every", r.update_every, Range::at_least(1));
  r.gradient_steps = c.get_int("cdau.gradient_steps", r.gradient_steps, Range::at_least(1));
  r.tau = c.get_double("cdau.tau", r.tau, Range{0.0, 1.0, true, false});
  r.hidden = baseline::read_hidden(c, "cdau.hidden", r.hidden);
  r.layer_norm = c.get_bool("cdau.layer_norm", r.layer_norm);
  r.reward_scale = c.get_double("cdau.reward_scale", r.reward_scale, Range::positive());
  return r;
}

namespace {
std::unique_ptr<torch::optim::RMSprop> make_rmsprop(std::vector<torch::Tensor> params, double lr, double dt) {
  torch::optim::RMSpropOptions o(lr * dt);
  o.alpha(1.0 - dt);
  return std::make_unique<torch::optim::RMSprop>(std::move(params), o);
}
}  // namespace

CdauAgent::CdauAgent(const EnvSpec& spec, const CdauConfig& cfg, uint64_t seed)
    : cfg_(cfg),
      obs_dim_(static_cast<int64_t>(spec.observation.dim())),
      act_dim_(static_cast<int64_t>(spec.action.dim())),
      gen_(nn::make_generator(Rng::derive(seed, "cdau/torch").next_u64())),
      ou_(OuSpec{spec.action.dim(), cfg.theta, cfg.sigma, cfg.dt, cfg.ou_euler}),
      replay_(ReplaySpec{cfg.buffer_size, static_cast<int>(spec.observation.dim()),
                         static_cast<int>(spec.action.dim())}),
      obs_row_(obs_dim_) {
  nn::MlpSpec m;
  m.hidden = cfg_.hidden;
  m.activation = nn::Activation::ReLU;
  m.init = nn::Init::TorchDefault;
  m.layer_norm = cfg_.layer_norm;
  m.in = obs_dim_;
  m.out = act_dim_;
  actor_ = nn::Mlp(m, gen_);
  m.out = 1;
  value_ = nn::Mlp(m, gen_);
  value_target_ = nn::Mlp(m, gen_);
  nn::hard_update(*value_target_, *value_);
  baseline::set_requires_grad(*value_target_, false);
  m.in = obs_dim_ + act_dim_;
  adv_ = nn::Mlp(m, gen_);
  auto critic_params = value_->parameters();
  for (auto& p : adv_->parameters()) critic_params.push_back(p);
  critic_opt_ = make_rmsprop(critic_params, cfg_.critic_lr, cfg_.dt);
  actor_opt_ = make_rmsprop(actor_->parameters(), cfg_.actor_lr, cfg_.dt);
  state_.explore = Rng::derive(seed, "cdau/explore");
  state_.replay = Rng::derive(seed, "cdau/replay");
  ou_.reset(state_.explore);
  fields_.module("agent/actor", *actor_)
      .module("agent/value", *value_)
      .module("agent/value_target", *value_target_)
      .module("agent/advantage", *adv_)
      .optimizer("agent/opt/actor", *actor_opt_)
      .optimizer("agent/opt/critic", *critic_opt_)
      .object("agent/ou", ou_);
  baseline::add_off_policy_fields(fields_, state_, replay_, gen_);
}

void CdauAgent::act(std::span<const float> obs, bool explore, std::span<float> action) {
  torch::InferenceMode guard;
  const auto out = policy(obs_row_.set(obs));
  const float* p = out.data_ptr<float>();
  const auto xi = explore ? ou_.step(state_.explore) : std::span<const double>{};
  for (int64_t i = 0; i < act_dim_; ++i)
    action[i] = static_cast<float>(explore ? std::clamp(p[i] + xi[i], -1.0, 1.0) : p[i]);
}

void CdauAgent::observe(const Transition& t) {
  replay_.push(to_step_record(t));
  ++state_.steps;
}

UpdateStats CdauAgent::update() {
  UpdateStats stats;
  if (!replay_.can_sample()) return stats;
  replay_.sample_transitions(cfg_.batch_size, state_.replay, batch_);
  const auto b = baseline::as_tensors(batch_, obs_dim_, act_dim_);

  torch::Tensor y, pi_s;
  {
    torch::NoGradGuard no_grad;
    auto& v_next_net = cfg_.tau < 1.0 ? value_target_ : value_;
    y = cfg_.reward_scale * b.reward +
        (1.0 - b.terminal) * cfg_.gamma * v_next_net->forward(b.next_obs).squeeze(-1);
    pi_s = policy(b.obs);
  }
  const auto v = value_->forward(b.obs).squeeze(-1);
  const auto a = advantage(b.obs, b.action) - advantage(b.obs, pi_s);
  const auto q = v + cfg_.dt * a;
  const auto critic_loss = torch::mse_loss(q, y);
  critic_opt_->zero_grad();
  critic_loss.backward();
  critic_opt_->step();

  baseline::set_requires_grad(*adv_, false);
  const auto actor_loss = -advantage(b.obs, policy(b.obs)).mean();
  actor_opt_->zero_grad();
  actor_loss.backward();
  actor_opt_->step();
  baseline::set_requires_grad(*adv_, true);

  ++state_.updates;
  if (cfg_.tau < 1.0) nn::polyak_update(*value_target_, *value_, cfg_.tau);
  stats.add("critic_loss", critic_loss.item<double>());
  stats.add("actor_loss", actor_loss.item<double>());
  stats.add("v_mean", v.mean().item<double>());
  stats.add("adv_abs_mean", a.abs().mean().item<double>());
  return stats;
}

void CdauAgent::save(Archive& ar) const {
  fields_.save(ar);
}

void CdauAgent::load(const Archive& ar) {
  fields_.load(ar);
}

void CdauAgent::save_policy(Archive& ar) const {
  nn::save_module(ar, "policy/actor", *actor_);
}
void CdauAgent::load_policy(const Archive& ar) {
  nn::load_module(ar, "policy/actor", *actor_);
}
bool CdauAgent::export_policy(const std::string& path) const {
  nn::export_module(*actor_, path);
  return true;
}

std::optional<PolicyDescription> CdauAgent::describe_policy() const {
  // act(explore=false): tanh(actor(s)), the actor ReLU with LayerNorm before each activation (cdau.layer_norm).
  torch::NoGradGuard no_grad;
  const auto params = actor_->named_parameters();
  const auto floats = [&](const std::string& key) {
    const auto t = params[key].contiguous();
    const float* d = t.data_ptr<float>();
    return std::vector<float>(d, d + t.numel());
  };
  PolicyDescription p;
  p.algo = name();
  p.obs_dim = static_cast<int>(obs_dim_);
  p.act_dim = static_cast<int>(act_dim_);
  const auto& spec = actor_->spec();
  const size_t n_layers = spec.hidden.size() + 1;
  for (size_t l = 0; l < n_layers; ++l) {
    const bool head = l + 1 == n_layers;
    const std::string lin = "linear" + std::to_string(l);
    PolicyLayer layer;
    layer.weight = floats(lin + ".weight");
    layer.bias = floats(lin + ".bias");
    layer.out = static_cast<int>(layer.bias.size());
    layer.in = static_cast<int>(layer.weight.size() / layer.bias.size());
    if (!head && spec.layer_norm) {
      const std::string norm = "norm" + std::to_string(l);
      layer.norm_gain = floats(norm + ".weight");
      layer.norm_bias = floats(norm + ".bias");
      layer.norm_eps = 1e-5;  // torch::nn::LayerNorm's default
    }
    layer.activation =
        head ? PolicyActivation::None
             : (spec.activation == nn::Activation::Tanh ? PolicyActivation::Tanh : PolicyActivation::ReLU);
    p.layers.push_back(std::move(layer));
  }
  p.output = PolicyOutput::Tanh;
  return p;
}

std::unique_ptr<Agent> make_cdau_agent(const AgentContext& ctx) {
  return std::make_unique<CdauAgent>(ctx.spec, CdauConfig::from(ctx.config, ctx.spec), ctx.seed);
}

}  // namespace finerl
