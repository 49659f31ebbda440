#pragma once
// Pieces the ACER-family agents share (docs/algorithms.md): soft truncation, density ratios with a clamped
// log-ratio, the bound penalty, Gaussian and O(L) AR(1) log-densities in LibTorch, n-step advantages, the
// window-batch-to-tensor glue, the common config block and AcerCore, the parts every agent holds as a member
// (actor, critic, Adam optimisers, replay buffer, random streams, with their checkpointing), so that each
// algorithm file only says how it acts and what its losses are.
#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "finerl/algo/agent.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/algo/running_mean_std.hpp"
#include "finerl/core/config.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/core/time_scaling.hpp"
#include "finerl/explore/ar1.hpp"
#include "finerl/nn/dense_mlp.hpp"
#include "finerl/nn/distributions.hpp"
#include "finerl/nn/flat_params.hpp"
#include "finerl/nn/mlp.hpp"
#include "finerl/nn/state_fields.hpp"
#include "finerl/replay/replay_buffer.hpp"

namespace finerl::acer {

// Log-ratios are clamped to [-kLogRatioClamp, kLogRatioClamp] before exp: exp(20) = 4.9e8 is far above any
// truncation level b, so the clamp changes no truncated ratio but keeps exp finite (and 0 * inf = NaN away).
inline constexpr double kLogRatioClamp = 20.0;

// ---- math ------------------------------------------------------------------------------------------------

// psi_b(x) = b tanh(x / b)  (TNNLS eq. 19): soft truncation of density ratios.
torch::Tensor soft_truncate(const torch::Tensor& x, double b);
// exp(clamp(log_ratio)).
torch::Tensor ratio_from_log(const torch::Tensor& log_ratio);
// L(s, theta) = beta sum_i max(0, |A_i(s)| - 1)^2 over the last dim (the L of TNNLS Algorithm 1, in the
// form of the authors' code, lychanl/acerac): [..., dim] -> [...].
torch::Tensor bound_penalty(const torch::Tensor& mean, double beta);
// ln N(x; mean, diag(std^2)) summed over the last dim (nn/distributions.hpp, shared with the baselines).
using nn::gaussian_log_density;
// Per-step terms of the factorised AR(1) sequence log-density (docs/algorithms.md, "Formulas", AR(1) noise):
// xi [B, L, dim], prev [B, dim] (xi_{j-1}), has_prev [B] in {0, 1}, std [dim]. Returns [B, L] with
//   term_k = ln N(xi_k; alpha xi_{k-1}, (1 - alpha^2) C)  (xi_{-1} = prev),  term_0 = ln N(xi_0; 0, C) if
//   !has_prev.
// The L-step marginal of a cut window is the sum of its first L terms (the factorisation is causal), so
// (terms * mask).sum(1) is the window density and terms.cumsum(1) gives every prefix (ACERAC 2020's n-step
// ones).
torch::Tensor ar1_step_log_density(const torch::Tensor& xi, const torch::Tensor& prev,
                                   const torch::Tensor& has_prev, double alpha, const torch::Tensor& std);
// m-step advantages A^m = sum_{k<m} gamma^k r_k + gamma^m (1 - terminal [m == L]) V(s_m) - V(s_0), m = 1..n
// (reward [B, n] zero beyond L, values [B, n + 1] = V(s_0..s_n), length [B] int64, terminal [B]). For m > L
// the value of m = L is repeated (FastACER's rule in lychanl/acer-release; docs/algorithms.md). Returns
// [B, n].
torch::Tensor n_step_advantages(const torch::Tensor& reward, const torch::Tensor& values,
                                const torch::Tensor& length, const torch::Tensor& terminal, double gamma);
// sum_{k<L} gamma^k r_k per row (reward zero beyond L): [B, n] -> [B].
torch::Tensor discounted_sum(const torch::Tensor& reward, double gamma);

// The update statistics every ACER-family agent reports (finish_stats), as plain numbers.
struct LossStats {
  double actor_loss = 0, critic_loss = 0;
  double rho_mean = 0, rho_max = 0;  // over the ratios the update used
  double d_mean = 0, d_abs = 0;      // mean of d and of |d|
  // The actor loss's bound-penalty term (its mean over the batch), for agents that report it; < 0: not reported.
  double bound_penalty = -1.0;
  // Turns per-row sums (accumulated in every field but rho_max) into batch means.
  void sums_to_means(int batch);
};

// What each agent's loss function returns.
struct Losses {
  torch::Tensor actor, critic;  // scalars to minimise
  torch::Tensor rho;            // the ratios used (for stats), flattened
  torch::Tensor d;              // [B] the (detached) TD estimate multiplying the gradients
};

// ---- replay glue -----------------------------------------------------------------------------------------

// Views (no copy) of a WindowBatch as tensors; valid while the batch is alive and unchanged.
struct WindowTensors {
  torch::Tensor obs;                                    // [B, n + 1, obs]
  torch::Tensor action;                                 // [B, n, act]
  torch::Tensor reward;                                 // [B, n]
  torch::Tensor behaviour;                              // [B, n, beh]
  torch::Tensor mask;                                   // [B, n]
  torch::Tensor length;                                 // [B] int64 (a copy: the buffer holds int32)
  torch::Tensor terminal;                               // [B]
  torch::Tensor has_prev;                               // [B]
  torch::Tensor prev_obs, prev_action, prev_behaviour;  // [B, obs] [B, act] [B, beh]
};
WindowTensors window_tensors(const WindowBatch& w, int obs_dim, int act_dim, int beh_dim);

// ---- updates on the flat-buffer engine (nn/dense_mlp.hpp) ----------------------------------------------------

// Grows a scratch buffer to at least n elements (sized on first use, then reused without allocating).
template <class T>
void grow_scratch(std::vector<T>& v, size_t n) {
  if (v.size() < n) v.resize(n);
}

// An agent's two networks on the engine: shapes and parameter memory.
struct DenseNets {
  const nn::DenseMlp& actor;
  const float* actor_params;
  const nn::DenseMlp& critic;  // input [s] (a V critic) or [s, u] (ACERAC's W)
  const float* critic_params;
};

// The agents with white Gaussian behaviour and a V(s) critic whose gradient is taken at the window's first state
// only (ACER-n, SusACER): d = (1/n) sum_m A^m psi_b(IS^m) from the whole window without gradient, then
//   actor: -ln N(a_0; A(s_0), std^2) d + L(s_0),  critic: -V(s_0) d   (mean over the batch).
// Their update on the engine in three calls: white_window_forward (A and V over the window; ln pi_a of every
// step), the agent's per-step log-ratio into log_ratio, white_window_gradients. Buffers sized on first use.
struct WhiteWindowScratch {
  nn::DenseTape actor_all, critic_all, actor0, critic0;
  std::vector<float> states;         // [B, n, obs]  s_0..s_{n-1} of each window, contiguous
  std::vector<float> value_states;   // ACER: s_0..s_L of every window, contiguous (the real states only)
  std::vector<float> s0;             // [B, obs]
  std::vector<double> logpa;         // [B, n]  ln N(a_k; A(s_k), std^2)
  std::vector<double> log_ratio;     // [B, n]  the agent's per-step log-ratio (masked by the gradients call)
  std::vector<double> d, rho;        // [B]  d, rho^n
  std::vector<float> d_mean0, d_v0;  // [B, act], [B]
  const float* mean = nullptr;       // [B, n, act]  A(s_k) (valid until the next forward)
  const float* value = nullptr;      // [B, n + 1]   V(s_k)
};

struct WhiteWindowParams {
  double std;  // the Gaussian's std (every action dim)
  double gamma, b, beta;
  double log_weight = 0.0;  // log of an extra factor of every IS^m (SusACER's compat K/N)
};

// A(s_k) for k < n and V(s_k) for k <= n of every window; ln pi_a into s.logpa.
void white_window_forward(const WindowBatch& w, const DenseNets& nets, double std, WhiteWindowScratch& s);
// IS^m = exp(sum_{k<m} mask_k log_ratio_k + log_weight), rho^m = psi_b(IS^m), the n-step advantages A^m
// (n_step_advantages' rule), d, and the gradients of the two losses above into actor_grad and critic_grad
// (overwritten). Returns the losses' values, rho^n and d statistics and the bound penalty.
LossStats white_window_gradients(const WindowBatch& w, const DenseNets& nets, const WhiteWindowParams& p,
                                 WhiteWindowScratch& s, std::span<float> actor_grad,
                                 std::span<float> critic_grad);
// The second half of white_window_gradients, for any d already in s.d [B]: the two losses at s_0 and their
// gradients (overwritten); sets out's losses, bound penalty and d statistics (not the ratios').
void first_state_gradients(const WindowBatch& w, const DenseNets& nets, double std, double beta,
                           WhiteWindowScratch& s, LossStats& out, std::span<float> actor_grad,
                           std::span<float> critic_grad);

// ---- config ------------------------------------------------------------------------------------------------

// Keys "<section>.<name>" every ACER-family agent reads. from() returns the values for the env's time divisor d
// (docs/algorithms.md, "Time divisor d"): gamma^(1/d), memory, learning start and update interval x d.
struct CommonConfig {
  double gamma = 0.99;  // per env step (gamma^(1/d) of the base value)
  double std = 0.4;     // fixed exploration std (all action dims)
  double actor_lr = 1e-5, critic_lr = 1e-4;
  double b = 2.0;     // truncation level
  double beta = 0.1;  // bound penalty
  double adam_eps = 1e-7;
  int64_t memory_size = 1'000'000;   // x d
  int64_t learning_starts = 10'000;  // x d
  int64_t batch_size = 256;
  int64_t update_every = 1;  // x d
  std::vector<int64_t> actor_hidden = {256, 256}, critic_hidden = {256, 256};
  std::string activation = "tanh", init = "normc";
  // MuJoCo options (docs/algorithms.md, "Observation normalisation and reward scale"); the defaults are the
  // papers' (none): rewards r -> reward_scale * r in every loss (the metrics stay in the task's units);
  // observations normalised by a running mean / std of the stored ones and clipped to +-obs_clip, in acting and
  // in every loss (saved in checkpoints and policy files).
  double reward_scale = 1.0;
  bool normalize_obs = false;
  double obs_clip = 10.0;
  // Reads every key (base defaults = the values in `def`), validating ranges, and scales them for spec's d.
  static CommonConfig from(const Config& c, const std::string& section, const CommonConfig& def,
                           const EnvSpec& spec);
};

// ---- shared agent parts ----------------------------------------------------------------------------------

// What every ACER-family agent owns besides its exploration process: actor A(s; theta) (linear head = Gaussian
// mean), critic V(s) or W(u, s) (input [s, u]), an Adam each, the replay buffer, random streams, counters,
// and the steps the agents share. Each agent holds one as a member (composition, as the baselines do) and says
// only how it acts and what its losses are.
struct AcerCore {
  AcerCore(const AgentContext& ctx, std::string name, const CommonConfig& cfg, int critic_extra_inputs,
           int behaviour_dim);

  // Learning start, one update every update_every env steps (both already x d).
  UpdateSchedule schedule() const;
  // A(s) for one observation into `out` (act_dim floats), on the flat-buffer engine over the actor's weights
  // (no LibTorch op).
  void actor_mean(std::span<const float> obs, std::span<float> out);
  // a = mean_buf + std * eps (eps ~ N(0, I) from the exploration stream) into `action`; returns ln N(a;
  // mean, std^2).
  double sample_gaussian(double std, std::span<float> action);
  // act() of the agents with white Gaussian behaviour (ACER, ACER-n): a ~ N(A(s), sigma^2 I) with behaviour
  // data ln pi_old(a|s); the mean A(s) when !explore.
  void act_white(std::span<const float> obs, bool explore, std::span<float> action);
  // act() of the AR(1) agents (ACERAC, ACERAC-2020): a_t = A(s_t) + xi_t with xi from `noise` (reset at every
  // episode start by the agent); behaviour data A(s_t; theta_t), so the behaviour noise is a_t - A_t.
  void act_ar1(std::span<const float> obs, bool explore, std::span<float> action, Ar1Process& noise,
               std::span<float> xi);
  // `batch_size` windows of up to n steps (cut at episode ends and the write pointer) as tensors viewing
  // window; `flagged_starts`: starts only at flagged steps (SusACER's decision steps).
  WindowTensors sample_windows(int n, bool flagged_starts = false);
  // The same windows as plain arrays (`window`, transformed), for the updates written on the engine.
  const WindowBatch& sample_window_batch(int n, bool flagged_starts = false);
  // Applies the observation normaliser and the reward scale to `window` in place (sample_windows does; an
  // agent that samples the replay itself calls it after sampling).
  void transform_window();
  // Counts the diagnostics of one exploring act() (tanh saturation of the actor's hidden units from the
  // acting pass, means and actions outside [-1, 1]); finish_stats reports them per update.
  void note_acting(std::span<const float> action);
  // Pushes the transition with the behaviour data in `behaviour` and the given flag; counts env steps.
  void push(const Transition& t, bool flagged = true);
  // One optimiser step for each network from one forward pass: the actor loss gets gradients for theta only,
  // the critic loss for nu only (a critic path inside the actor loss, e.g. ACERAC's grad_theta W term, leaves
  // nu alone). Backward accumulates into one flat gradient buffer per network; Adam is one pass over it.
  void step(const torch::Tensor& actor_loss, const torch::Tensor& critic_loss);
  // One optimiser step for each network from the gradients already in the flat buffers (an update written on
  // the engine fills them by hand).
  void step_flat();
  // The networks as the engine sees them (the same memory).
  DenseNets dense_nets() const { return {actor_net, actor_params.data(), critic_net, critic_params.data()}; }
  // Flat views of the gradient buffers, for the updates written on the engine.
  std::span<float> actor_grad_span();
  std::span<float> critic_grad_span();
  // Records the common stats (actor_loss, critic_loss, rho_mean, rho_max, d_mean, d_abs; the diagnostics
  // actor_sat, actor_sat_l1, critic_sat_l1, mean_oob, action_oob: docs/algorithms.md, "Diagnostics") and
  // counts the update. critic_sat_l1 is measured on the window's first rows: [s_j] for a V(s) critic,
  // [s_j, a_j] for W(u, s) (a_j standing in for u_{j-1}, which only the loss computes).
  void finish_stats(UpdateStats& s, const Losses& l);
  void finish_stats(UpdateStats& s, const LossStats& l);
  // The diagnostics part of finish_stats; resets the acting counts.
  void add_diagnostics(UpdateStats& s);

  // Checkpoint of `fields` (docs/algorithms.md, "Checkpoints") and of the registry name, checked on load.
  // Policy files hold the actor only.
  void save(Archive& ar) const;
  void load(const Archive& ar);
  void save_policy(Archive& ar) const;
  void load_policy(const Archive& ar);
  bool export_policy(const std::string& path) const;
  // A(s) on the (optionally normalised) observation, clipped to [-1, 1] as the env clips it (algo/policy.hpp).
  PolicyDescription describe_policy() const;

  const std::string name;  // registry name, also the config section
  const CommonConfig cfg;
  const int obs_dim, act_dim, behaviour_dim, critic_extra_inputs;
  const bool tanh_hidden;  // cfg.activation == "tanh": the saturation diagnostics apply
  nn::Mlp actor{nullptr}, critic{nullptr};
  // Their parameters and gradients, each in one flat buffer (nn/flat_params.hpp): LibTorch's autograd writes
  // the gradients, DenseAdam steps the whole network at once, and acting runs the actor on the engine.
  nn::FlatParams actor_params, critic_params;
  torch::Tensor actor_grad, critic_grad;
  nn::DenseAdam actor_opt, critic_opt;
  nn::DenseMlp actor_net, critic_net;  // the engine's view of the two networks (same memory)
  nn::DenseTape act_tape;
  std::unique_ptr<ReplayBuffer> replay;
  WindowBatch window;
  Rng explore_rng, replay_rng;
  torch::Tensor std_t;           // [act] exploration std as a tensor
  std::vector<float> behaviour;  // behaviour data of the last act(explore=true), pushed by observe()
  std::vector<float> mean_buf;   // scratch for actor_mean
  RunningMeanStd obs_rms;        // observation normaliser (cfg.normalize_obs; updated by push)
  std::vector<float> obs_buf;    // scratch: the normalised observation of actor_mean
  // Acting diagnostics since the last update (not checkpointed: they only feed the update stats).
  struct ActingCounts {
    int64_t steps = 0, mean_oob = 0, action_oob = 0;
    std::vector<int64_t> saturated;  // per hidden layer of the actor
  } acting;
  int64_t env_steps = 0, updates = 0;
  // Everything above that save/load hold, under agent/; each agent adds its exploration state to it.
  nn::StateFields fields;
};

}  // namespace finerl::acer
