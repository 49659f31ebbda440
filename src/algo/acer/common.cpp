#include "finerl/algo/common.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "finerl/algo/step_record.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/time_scaling.hpp"
#include "finerl/nn/io.hpp"
#include "finerl/nn/optim.hpp"

namespace finerl::acer {

namespace {
using nn::kLog2Pi;
torch::Tensor view(const std::vector<float>& v, std::vector<int64_t> shape) {
  // The buffer is only read through these views; from_blob needs a non-const pointer.
  return torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat32);
}
}  // namespace

// ---- math

torch::Tensor soft_truncate(const torch::Tensor& x, double b) {
  return b * torch::tanh(x / b);
}

torch::Tensor ratio_from_log(const torch::Tensor& log_ratio) {
  return torch::exp(torch::clamp(log_ratio, -kLogRatioClamp, kLogRatioClamp));
}

torch::Tensor bound_penalty(const torch::Tensor& mean, double beta) {
  return beta * torch::relu(mean.abs() - 1.0).pow(2).sum(-1);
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

// ---- updates on the flat-buffer engine

void LossStats::sums_to_means(int batch) {
  const double g = 1.0 / batch;
  actor_loss *= g;
  critic_loss *= g;
  rho_mean *= g;
  d_mean *= g;
  d_abs *= g;
  if (bound_penalty >= 0.0) bound_penalty *= g;
}

void white_window_forward(const WindowBatch& w, const DenseNets& net, double std, WhiteWindowScratch& s) {
  const int B = w.batch, n = w.max_len;
  const auto Bz = static_cast<size_t>(B), nz = static_cast<size_t>(n);
  const auto O = static_cast<size_t>(net.actor.in()), D = static_cast<size_t>(net.actor.out());
  grow_scratch(s.states, Bz * nz * O);
  grow_scratch(s.logpa, Bz * nz);
  grow_scratch(s.log_ratio, Bz * nz);
  for (size_t b = 0; b < Bz; ++b)  // s_0..s_{n-1} (the actor needs no s_n)
    std::copy_n(&w.obs[b * (nz + 1) * O], nz * O, &s.states[b * nz * O]);
  s.mean = net.actor.forward(net.actor_params, s.states.data(), B * n, s.actor_all);
  s.value = net.critic.forward(net.critic_params, w.obs.data(), B * (n + 1), s.critic_all);
  const double norm = -static_cast<double>(D) * (std::log(std) + 0.5 * kLog2Pi);
  for (size_t r = 0; r < Bz * nz; ++r) {
    double q = 0.0;
    for (size_t i = 0; i < D; ++i) {
      const double z = (w.action[r * D + i] - s.mean[r * D + i]) / std;
      q += z * z;
    }
    s.logpa[r] = -0.5 * q + norm;
  }
}

LossStats white_window_gradients(const WindowBatch& w, const DenseNets& net, const WhiteWindowParams& p,
                                 WhiteWindowScratch& s, std::span<float> actor_grad,
                                 std::span<float> critic_grad) {
  const int B = w.batch, n = w.max_len;
  const auto Bz = static_cast<size_t>(B), nz = static_cast<size_t>(n);
  grow_scratch(s.d, Bz);
  grow_scratch(s.rho, Bz);
  LossStats out;
  out.rho_max = -1.0;
  // d = (1/n) sum_m A^m rho^m (no gradient).
  for (size_t b = 0; b < Bz; ++b) {
    const int L = w.length[b];
    const float* r = &w.reward[b * nz];
    const float* m = &w.mask[b * nz];
    const float* V = s.value + b * (nz + 1);
    const double boot_end = 1.0 - w.terminal[b];  // no bootstrap through a true terminal at m = L
    double log_is = p.log_weight, R = 0.0, gk = 1.0, sum = 0.0, rho = 0.0;
    double R_at_L = 0.0, rho_at_L = 0.0;
    for (int k = 0; k < n; ++k) {  // step k moves m = k + 1
      log_is += m[k] * s.log_ratio[b * nz + static_cast<size_t>(k)];
      R += gk * r[k] * m[k];
      gk *= p.gamma;
      const int mm = k + 1;
      if (mm <= L) {
        rho = p.b * std::tanh(std::exp(std::clamp(log_is, -kLogRatioClamp, kLogRatioClamp)) / p.b);
        const double adv = R + gk * (mm == L ? boot_end : 1.0) * V[mm] - V[0];
        sum += adv * rho;
        if (mm == L) R_at_L = adv, rho_at_L = rho;
      } else {
        sum += R_at_L * rho_at_L;  // beyond a cut window A^m and rho^m repeat their m = L values
      }
    }
    s.d[b] = sum / n;
    s.rho[b] = n > L ? rho_at_L : rho;
    out.rho_mean += s.rho[b];
    out.rho_max = std::max(out.rho_max, s.rho[b]);
  }
  out.rho_mean /= B;
  first_state_gradients(w, net, p.std, p.beta, s, out, actor_grad, critic_grad);
  return out;
}

void first_state_gradients(const WindowBatch& w, const DenseNets& net, double std, double beta,
                           WhiteWindowScratch& s, LossStats& out, std::span<float> actor_grad,
                           std::span<float> critic_grad) {
  const int B = w.batch, n = w.max_len;
  const auto Bz = static_cast<size_t>(B), nz = static_cast<size_t>(n);
  const auto O = static_cast<size_t>(net.actor.in()), D = static_cast<size_t>(net.actor.out());
  grow_scratch(s.s0, Bz * O);
  grow_scratch(s.d_mean0, Bz * D);
  grow_scratch(s.d_v0, Bz);
  for (size_t b = 0; b < Bz; ++b) std::copy_n(&w.obs[b * (nz + 1) * O], O, &s.s0[b * O]);
  const float* A0 = net.actor.forward(net.actor_params, s.s0.data(), B, s.actor0);
  const float* V0 = net.critic.forward(net.critic_params, s.s0.data(), B, s.critic0);
  const double g = 1.0 / B, var = std * std;
  const double norm = -static_cast<double>(D) * (std::log(std) + 0.5 * kLog2Pi);
  double actor_loss = 0.0, critic_loss = 0.0, penalty_sum = 0.0, d_sum = 0.0, d_abs = 0.0;
  for (size_t b = 0; b < Bz; ++b) {
    const float* a0 = &w.action[b * nz * D];
    double q = 0.0, penalty = 0.0;
    for (size_t i = 0; i < D; ++i) {
      const double x = A0[b * D + i], e = a0[i] - x, over = std::abs(x) - 1.0;
      q += e * e / var;
      double dm = -s.d[b] * e / var;  // d(-ln N d)/dA = -d (a - A) / std^2
      if (over > 0.0) {
        penalty += beta * over * over;
        dm += 2.0 * beta * over * (x > 0 ? 1.0 : -1.0);
      }
      s.d_mean0[b * D + i] = static_cast<float>(g * dm);
    }
    const double logp0 = -0.5 * q + norm;
    actor_loss += -logp0 * s.d[b] + penalty;
    critic_loss += -V0[b] * s.d[b];
    penalty_sum += penalty;
    d_sum += s.d[b];
    d_abs += std::abs(s.d[b]);
    s.d_v0[b] = static_cast<float>(-g * s.d[b]);
  }
  out.actor_loss = actor_loss * g;
  out.critic_loss = critic_loss * g;
  out.bound_penalty = penalty_sum * g;
  out.d_mean = d_sum * g;
  out.d_abs = d_abs * g;
  std::fill(actor_grad.begin(), actor_grad.end(), 0.0f);
  std::fill(critic_grad.begin(), critic_grad.end(), 0.0f);
  net.actor.backward(net.actor_params, s.actor0, s.d_mean0.data(), actor_grad.data(), nullptr);
  net.critic.backward(net.critic_params, s.critic0, s.d_v0.data(), critic_grad.data(), nullptr);
}

// ---- config

CommonConfig CommonConfig::from(const Config& c, const std::string& s, const CommonConfig& d,
                                const EnvSpec& spec) {
  const TimeScaling ts{spec.time_divisor};
  const auto k = [&](const char* name) { return s + "." + name; };
  return {
      .gamma = ts.gamma(c.get_double(k("gamma"), d.gamma, Range::open(0.0, 1.0))),
      .std = c.get_double(k("std"), d.std, Range::positive()),
      .actor_lr = c.get_double(k("actor_lr"), d.actor_lr, Range::positive()),
      .critic_lr = c.get_double(k("critic_lr"), d.critic_lr, Range::positive()),
      .b = c.get_double(k("b"), d.b, Range::positive()),
      .beta = c.get_double(k("beta"), d.beta, Range::non_negative()),
      .adam_eps = c.get_double(k("adam_eps"), d.adam_eps, Range::positive()),
      .memory_size = ts.steps(c.get_int(k("memory_size"), d.memory_size, Range::at_least(1))),
      .learning_starts = ts.steps(c.get_int(k("learning_starts"), d.learning_starts, Range::non_negative())),
      .batch_size = c.get_int(k("batch_size"), d.batch_size, Range::at_least(1)),
      .update_every = ts.steps(c.get_int(k("update_every"), d.update_every, Range::at_least(1))),
      .actor_hidden = c.get_int_list(k("actor_hidden"), d.actor_hidden, Range::at_least(1)),
      .critic_hidden = c.get_int_list(k("critic_hidden"), d.critic_hidden, Range::at_least(1)),
      .activation = c.get_string(k("activation"), d.activation, {"tanh", "relu"}),
      .init = c.get_string(k("init"), d.init, {"normc", "torch"}),
      .reward_scale = c.get_double(k("reward_scale"), d.reward_scale, Range::positive()),
      .normalize_obs = c.get_bool(k("normalize_obs"), d.normalize_obs),
      .obs_clip = c.get_double(k("obs_clip"), d.obs_clip, Range::positive()),
  };
}

// ---- shared agent parts

AcerCore::AcerCore(const AgentContext& ctx, std::string name_, const CommonConfig& cfg_,
                   int critic_extra_inputs_, int behaviour_dim_)
    : name(std::move(name_)),
      cfg(cfg_),
      obs_dim(static_cast<int>(ctx.spec.observation.dim())),
      act_dim(static_cast<int>(ctx.spec.action.dim())),
      behaviour_dim(behaviour_dim_),
      critic_extra_inputs(critic_extra_inputs_),
      tanh_hidden(cfg.activation == "tanh") {
  const auto act = nn::parse_activation(cfg.activation);
  const auto init = nn::parse_init(cfg.init);
  auto gen = nn::make_generator(Rng::derive(ctx.seed, name + "/init").next_u64());
  // Both networks drawn from the agent's own generator, actor first (nn/mlp.hpp).
  actor = nn::Mlp(nn::MlpSpec{obs_dim, cfg.actor_hidden, act_dim, act, init}, gen);
  critic = nn::Mlp(nn::MlpSpec{obs_dim + critic_extra_inputs, cfg.critic_hidden, 1, act, init}, gen);
  auto ints = [](const std::vector<int64_t>& v) { return std::vector<int>(v.begin(), v.end()); };
  actor_net = nn::DenseMlp({obs_dim, ints(cfg.actor_hidden), act_dim, act});
  critic_net = nn::DenseMlp({obs_dim + critic_extra_inputs, ints(cfg.critic_hidden), 1, act});
  actor_params = nn::FlatParams(*actor, actor_net.tensor_sizes());
  critic_params = nn::FlatParams(*critic, critic_net.tensor_sizes());
  actor_grad = nn::attach_flat_grads(*actor);
  critic_grad = nn::attach_flat_grads(*critic);
  actor_opt = nn::DenseAdam(actor_params.size(), {cfg.actor_lr, 0.9, 0.999, cfg.adam_eps});
  critic_opt = nn::DenseAdam(critic_params.size(), {cfg.critic_lr, 0.9, 0.999, cfg.adam_eps});
  replay = std::make_unique<ReplayBuffer>(ReplaySpec{cfg.memory_size, obs_dim, act_dim, behaviour_dim});
  explore_rng = Rng::derive(ctx.seed, name + "/explore");
  replay_rng = Rng::derive(ctx.seed, name + "/replay");
  std_t = torch::full({act_dim}, cfg.std, torch::kFloat32);
  behaviour.assign(static_cast<size_t>(behaviour_dim), 0.0f);
  mean_buf.assign(static_cast<size_t>(act_dim), 0.0f);
  obs_rms = RunningMeanStd(static_cast<size_t>(obs_dim));
  obs_buf.assign(static_cast<size_t>(obs_dim), 0.0f);
  acting.saturated.assign(cfg.actor_hidden.size(), 0);
  // Checkpoints written before the agents shared one key scheme (docs/algorithms.md, "Checkpoints") used
  // agent/actor_opt, agent/critic_opt and agent/env_steps: they are read under those names.
  fields.module("agent/actor", *actor)
      .module("agent/critic", *critic)
      .adam("agent/opt/actor", *actor, actor_opt)
      .renamed_from("agent/actor_opt")
      .adam("agent/opt/critic", *critic, critic_opt)
      .renamed_from("agent/critic_opt")
      .object("agent/replay", *replay)
      .rng("agent/rng/explore", explore_rng)
      .rng("agent/rng/replay", replay_rng)
      .vector("agent/behaviour", behaviour)
      .value("agent/steps", env_steps)
      .renamed_from("agent/env_steps")
      .value("agent/updates", updates);
  // Only runs that normalise hold the normaliser (older checkpoints, which never did, still load).
  if (cfg.normalize_obs) fields.object("agent/obs_rms", obs_rms);
}

UpdateSchedule AcerCore::schedule() const {
  // Learning start x d, one update every d env steps (updates per physical second unchanged; sources in
  // docs/presets.md, "Time divisor d: which rule comes from where"); both scaled by CommonConfig::from.
  return {cfg.learning_starts, cfg.update_every, 1};
}

void AcerCore::actor_mean(std::span<const float> obs, std::span<float> out) {
  check_observation_size(obs, obs_dim);
  const float* x = obs.data();
  if (cfg.normalize_obs) {
    obs_rms.normalize(obs, cfg.obs_clip, obs_buf);
    x = obs_buf.data();
  }
  const float* y = actor_net.forward(actor_params.data(), x, 1, act_tape);
  std::copy_n(y, act_dim, out.data());
}

double AcerCore::sample_gaussian(double std, std::span<float> action) {
  double logp = 0.0;
  for (size_t i = 0; i < mean_buf.size(); ++i) {
    const double z = explore_rng.normal();
    action[i] = static_cast<float>(mean_buf[i] + std * z);
    logp += -0.5 * z * z - std::log(std) - 0.5 * kLog2Pi;
  }
  return logp;
}

void AcerCore::act_white(std::span<const float> obs, bool explore, std::span<float> action) {
  actor_mean(obs, mean_buf);
  if (!explore) {
    std::copy(mean_buf.begin(), mean_buf.end(), action.begin());
    return;
  }
  behaviour[0] = static_cast<float>(sample_gaussian(cfg.std, action));
  note_acting(action);
}

void AcerCore::act_ar1(std::span<const float> obs, bool explore, std::span<float> action, Ar1Process& noise,
                       std::span<float> xi) {
  actor_mean(obs, mean_buf);
  if (!explore) {
    std::copy(mean_buf.begin(), mean_buf.end(), action.begin());
    return;
  }
  noise.sample(explore_rng, xi);
  for (size_t k = 0; k < mean_buf.size(); ++k) {
    action[k] = mean_buf[k] + xi[k];
    behaviour[k] = mean_buf[k];
  }
  note_acting(action);
}

void AcerCore::note_acting(std::span<const float> action) {
  // |tanh| >= tanh(2) = 0.964: the unit passes less than 7 % of its gradient (1 - tanh^2 < 0.071).
  constexpr float kSaturated = 0.96402758f;
  ++acting.steps;
  if (tanh_hidden)
    for (size_t l = 0; l < acting.saturated.size(); ++l)
      for (int64_t u = 0; u < cfg.actor_hidden[l]; ++u)  // batch 1: row 0 of layer l's output
        acting.saturated[l] += std::abs(act_tape.output[l][static_cast<size_t>(u)]) >= kSaturated;
  for (size_t i = 0; i < mean_buf.size(); ++i) {
    acting.mean_oob += std::abs(mean_buf[i]) > 1.0f;
    acting.action_oob += std::abs(action[i]) > 1.0f;
  }
}

WindowTensors AcerCore::sample_windows(int n, bool flagged_starts) {
  return window_tensors(sample_window_batch(n, flagged_starts), obs_dim, act_dim, behaviour_dim);
}

const WindowBatch& AcerCore::sample_window_batch(int n, bool flagged_starts) {
  WindowRequest req;
  req.batch = static_cast<int>(cfg.batch_size);
  req.max_len = n;
  req.flagged_starts = flagged_starts;
  replay->sample_windows(req, replay_rng, window);
  transform_window();
  return window;
}

void AcerCore::transform_window() {
  if (cfg.reward_scale != 1.0)
    for (float& r : window.reward) r *= static_cast<float>(cfg.reward_scale);
  if (!cfg.normalize_obs) return;
  // Stored observations are raw; they are normalised with the current statistics when sampled (as
  // Stable-Baselines3 does for off-policy agents), positions 0..L of each window (the rest stay zero).
  const auto od = static_cast<size_t>(obs_dim);
  for (int b = 0; b < window.batch; ++b) {
    const auto L = static_cast<size_t>(window.length[static_cast<size_t>(b)]);
    float* row = window.obs.data() + static_cast<size_t>(b) * static_cast<size_t>(window.max_len + 1) * od;
    for (size_t k = 0; k <= L; ++k) {
      const std::span<float> x(row + k * od, od);
      obs_rms.normalize(x, cfg.obs_clip, x);
    }
    if (window.has_prev[static_cast<size_t>(b)] > 0.0f) {
      const std::span<float> x(window.prev_obs.data() + static_cast<size_t>(b) * od, od);
      obs_rms.normalize(x, cfg.obs_clip, x);
    }
  }
}

void AcerCore::push(const Transition& t, bool flagged) {
  replay->push(to_step_record(t, behaviour, flagged));
  if (cfg.normalize_obs) obs_rms.update(t.obs);
  ++env_steps;
}

void AcerCore::step(const torch::Tensor& actor_loss, const torch::Tensor& critic_loss) {
  actor_grad.zero_();
  critic_grad.zero_();
  actor_loss.backward({}, /*retain_graph=*/true, false, actor->parameters());
  critic_loss.backward({}, false, false, critic->parameters());
  // Backward must have accumulated into the flat buffers (in place), not replaced a gradient tensor.
  if (actor->parameters().front().grad().data_ptr() != actor_grad.data_ptr() ||
      critic->parameters().front().grad().data_ptr() != critic_grad.data_ptr())
    throw std::logic_error("AcerCore::step: a gradient left its flat buffer");
  step_flat();
}

void AcerCore::step_flat() {
  actor_opt.step(actor_params.values(), actor_grad_span());
  critic_opt.step(critic_params.values(), critic_grad_span());
}

std::span<float> AcerCore::actor_grad_span() {
  return {actor_grad.data_ptr<float>(), actor_params.size()};
}
std::span<float> AcerCore::critic_grad_span() {
  return {critic_grad.data_ptr<float>(), critic_params.size()};
}

void AcerCore::finish_stats(UpdateStats& s, const Losses& l) {
  finish_stats(s, LossStats{.actor_loss = l.actor.item<double>(),
                            .critic_loss = l.critic.item<double>(),
                            .rho_mean = l.rho.mean().item<double>(),
                            .rho_max = l.rho.max().item<double>(),
                            .d_mean = l.d.mean().item<double>(),
                            .d_abs = l.d.abs().mean().item<double>()});
}

void AcerCore::finish_stats(UpdateStats& s, const LossStats& l) {
  ++updates;
  s.add("actor_loss", l.actor_loss);
  s.add("critic_loss", l.critic_loss);
  s.add("rho_mean", l.rho_mean);
  s.add("rho_max", l.rho_max);
  s.add("d_mean", l.d_mean);
  s.add("d_abs", l.d_abs);
  if (l.bound_penalty >= 0.0) s.add("bound_penalty", l.bound_penalty);
  add_diagnostics(s);
}

void AcerCore::add_diagnostics(UpdateStats& s) {
  // docs/algorithms.md, "Diagnostics". Acting counts since the last update (0 when there was none).
  const double steps = static_cast<double>(std::max<int64_t>(1, acting.steps));
  const double dims = steps * act_dim;
  if (tanh_hidden) {
    double units = 0.0, saturated = 0.0;
    for (size_t l = 0; l < acting.saturated.size(); ++l) {
      units += steps * static_cast<double>(cfg.actor_hidden[l]);
      saturated += static_cast<double>(acting.saturated[l]);
    }
    s.add("actor_sat", saturated / units);
    s.add("actor_sat_l1",
          static_cast<double>(acting.saturated[0]) / (steps * static_cast<double>(cfg.actor_hidden[0])));
    // The critic's first layer on the window's first rows: W1 x + b1 with |.| >= 2 is a saturated unit.
    torch::NoGradGuard no_grad;
    const auto od = static_cast<int64_t>(obs_dim);
    const int64_t B = window.batch;
    auto x = torch::from_blob(window.obs.data(), {B, window.max_len + 1, od}).select(1, 0);
    if (critic_extra_inputs == act_dim) {
      const auto a =
          torch::from_blob(window.action.data(), {B, window.max_len, static_cast<int64_t>(act_dim)})
              .select(1, 0);
      x = torch::cat({x, a}, 1);
    }
    const auto params = critic->parameters();  // W_0 [h, in], b_0 [h], ...
    if (B > 0 && x.size(1) == params[0].size(1)) {
      const auto z = torch::addmm(params[1], x, params[0].t());
      s.add("critic_sat_l1", (z.abs() >= 2.0f).to(torch::kFloat32).mean().item<double>());
    }
  }
  s.add("mean_oob", static_cast<double>(acting.mean_oob) / dims);
  s.add("action_oob", static_cast<double>(acting.action_oob) / dims);
  acting.steps = acting.mean_oob = acting.action_oob = 0;
  std::fill(acting.saturated.begin(), acting.saturated.end(), 0);
}

void AcerCore::save(Archive& ar) const {
  ar.put_string("agent/algo", name);
  fields.save(ar);
}

void AcerCore::load(const Archive& ar) {
  if (ar.has("agent/algo") && ar.get_string("agent/algo") != name)
    throw CheckpointError("checkpoint holds a '" + ar.get_string("agent/algo") + "' agent, not '" + name +
                          "'");
  fields.load(ar);
}

void AcerCore::save_policy(Archive& ar) const {
  nn::save_module(ar, "policy/actor", *actor);
  if (cfg.normalize_obs) obs_rms.save(ar, "policy/obs_rms");
  ar.put_string("policy/algo", name);
}

void AcerCore::load_policy(const Archive& ar) {
  if (ar.has("policy/algo") && ar.get_string("policy/algo") != name)
    throw CheckpointError("policy file holds a '" + ar.get_string("policy/algo") + "' policy, not '" + name +
                          "'");
  nn::load_module(ar, "policy/actor", *actor);
  const bool stored = ar.has("policy/obs_rms/mean");
  if (stored != cfg.normalize_obs)
    throw CheckpointError(std::string("policy file ") + (stored ? "holds" : "lacks") +
                          " an observation normaliser, but this agent has " + name +
                          ".normalize_obs = " + (cfg.normalize_obs ? "true" : "false"));
  if (stored) obs_rms.load(ar, "policy/obs_rms");
}

bool AcerCore::export_policy(const std::string& path) const {
  if (!cfg.normalize_obs) {
    nn::export_module(*actor, path);
    return true;
  }
  // The deterministic policy is A(clip((s - mean) / sqrt(var + 1e-8), +-obs_clip)): the actor with the
  // normaliser as buffers (the layout PPO's export uses).
  torch::nn::Module m;
  m.register_module("actor", actor);
  m.register_buffer("obs_mean", torch::tensor(obs_rms.mean, torch::kFloat64).to(torch::kFloat32));
  m.register_buffer("obs_var", torch::tensor(obs_rms.var, torch::kFloat64).to(torch::kFloat32));
  m.register_buffer("obs_clip", torch::tensor(static_cast<float>(cfg.obs_clip)));
  nn::export_module(m, path);
  return true;
}

PolicyDescription AcerCore::describe_policy() const {
  PolicyDescription p;
  p.algo = name;
  p.obs_dim = obs_dim;
  p.act_dim = act_dim;
  if (cfg.normalize_obs) p.normalizer = PolicyNormalizer{obs_rms.mean, obs_rms.var, cfg.obs_clip, 1e-8};
  const auto& shape = actor_net.shape();
  p.layers = dense_policy_layers(
      obs_dim, shape.hidden, act_dim,
      shape.activation == nn::Activation::Tanh ? PolicyActivation::Tanh : PolicyActivation::ReLU,
      actor_params.data());
  // The deterministic action is the Gaussian mean itself, unbounded; the env clips it to its box.
  p.output = PolicyOutput::Clip;
  return p;
}

}  // namespace finerl::acer
