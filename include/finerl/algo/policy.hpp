#pragma once
// The deterministic policy a(s) of a trained agent as plain data (torch-free), for deployment outside the
// training stack (docs/deploy.md): `finerl export` writes it as JSON, as a self-contained C++ header or as a
// TorchScript module.
//
// What it computes, in order:
//   0. s = obs * obs_scale                                      (only when the env scaled its observation,
//      env.velocity_scale: the exported policy takes the env's observation without that scaling; computed
//      in double from the float input, so equal to the env's own scaling to float rounding)
//   1. x = clip((s - mean) / sqrt(var + eps), -clip, clip)      (only with an observation normaliser)
//   2. for each layer: x = act(norm(W x + b)), W [out, in] row-major (torch's layout), norm an optional
//      LayerNorm over the layer's outputs, act tanh / ReLU on hidden layers, none on the head
//   3. u = clamp(x, -mean_clamp, mean_clamp)                     (only with mean_clamp > 0: SAC's mean_max)
//   4. a = output(u): identity, tanh (squashed means: SAC, TD3, CDAU) or clip to [-1, 1] (the Gaussian mean
//      of the ACER family and PPO, which the env clips before applying it)
//   5. a_env = low + (a + 1) / 2 * (high - low)                  (only when the run's env rescales actions,
//      env.rescale_actions, the default: the agent acts in [-1, 1])
// Steps 1-4 are the agent's (Agent::describe_policy); steps 0 and 5 and the run's identity are filled in by
// the exporter from the run's env.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace finerl {

enum class PolicyActivation { None, Tanh, ReLU };
enum class PolicyOutput { Identity, Tanh, Clip };

std::string to_string(PolicyActivation a);  // "none" | "tanh" | "relu"
std::string to_string(PolicyOutput o);      // "identity" | "tanh" | "clip"

struct PolicyLayer {
  int in = 0, out = 0;
  std::vector<float> weight;  // [out, in] row-major
  std::vector<float> bias;    // [out]
  // LayerNorm after the affine map (CDAU): empty gain = none; y = (z - mean) / sqrt(var + eps) * gain + beta.
  std::vector<float> norm_gain, norm_bias;
  double norm_eps = 1e-5;
  PolicyActivation activation = PolicyActivation::None;
};

// finerl's RunningMeanStd normaliser (algo/running_mean_std.hpp), computed in double as it is.
struct PolicyNormalizer {
  std::vector<double> mean, var;
  double clip = 10.0;
  double eps = 1e-8;
};

struct PolicyDescription {
  std::string algo;  // registry name of the agent that produced it
  int obs_dim = 0, act_dim = 0;
  std::optional<PolicyNormalizer> normalizer;
  std::vector<PolicyLayer> layers;  // hidden layers, then the head (out = act_dim)
  double mean_clamp = 0.0;          // > 0: clamp the head's output to [-mean_clamp, mean_clamp]
  PolicyOutput output = PolicyOutput::Identity;

  // Filled in by the exporter from the run.
  std::vector<double> obs_scale;  // step 0 (EnvSpec::obs_scale): empty = none, else obs_dim factors > 0
  std::string env;                // task name
  int time_divisor = 1;           // env.time_divisor
  double control_period = 0.0;    // seconds per env step (dt / d)
  std::vector<float> low, high;   // the env's native action box
  bool rescale = false;           // step 5 applies (low/high set)
};

// Layers from one flat parameter buffer in the layout of nn::Mlp / nn::DenseMlp (for each layer W [out, in]
// row-major, then b [out]): `hidden` activations on the hidden layers, a linear head with `out` outputs, of
// which the first `head_rows` are kept (-1: all; SAC's actor outputs [mean, log_std], the policy is the mean).
std::vector<PolicyLayer> dense_policy_layers(int in, const std::vector<int>& hidden, int out,
                                             PolicyActivation hidden_activation, const float* params,
                                             int head_rows = -1);

// Throws UsageError naming the first inconsistent field ("policy layer 1: weight has 10 entries, expected
// 64 x 64 = 4096"): sizes chained from obs_dim to act_dim, finite weights and statistics, var >= 0, clip > 0,
// obs_scale empty or obs_dim finite factors > 0, low <= high with finite bounds when rescaling.
void validate_policy(const PolicyDescription& p);

// The whole computation above on one observation (float arithmetic, double for the normaliser and the
// rescaling, std::tanh): the reference the exported forms are tested against.
void policy_forward(const PolicyDescription& p, const float* obs, float* action);

}  // namespace finerl
