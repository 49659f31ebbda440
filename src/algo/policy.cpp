#include "finerl/algo/policy.hpp"

#include <algorithm>
#include <cmath>

#include "finerl/core/config.hpp"
#include "finerl/core/error.hpp"

namespace finerl {

std::string to_string(PolicyActivation a) {
  switch (a) {
    case PolicyActivation::Tanh:
      return "tanh";
    case PolicyActivation::ReLU:
      return "relu";
    case PolicyActivation::None:
      break;
  }
  return "none";
}

std::string to_string(PolicyOutput o) {
  switch (o) {
    case PolicyOutput::Tanh:
      return "tanh";
    case PolicyOutput::Clip:
      return "clip";
    case PolicyOutput::Identity:
      break;
  }
  return "identity";
}

std::vector<PolicyLayer> dense_policy_layers(int in, const std::vector<int>& hidden, int out,
                                             PolicyActivation hidden_activation, const float* params,
                                             int head_rows) {
  std::vector<int> widths = hidden;
  widths.push_back(out);
  std::vector<PolicyLayer> layers;
  const float* p = params;
  for (size_t l = 0; l < widths.size(); ++l) {
    const bool head = l + 1 == widths.size();
    const int w = widths[l];
    const int keep = head && head_rows >= 0 ? std::min(head_rows, w) : w;
    PolicyLayer layer;
    layer.in = in;
    layer.out = keep;
    const size_t n_in = static_cast<size_t>(in);
    layer.weight.assign(p, p + static_cast<size_t>(keep) * n_in);
    p += static_cast<size_t>(w) * n_in;
    layer.bias.assign(p, p + keep);
    p += w;
    layer.activation = head ? PolicyActivation::None : hidden_activation;
    layers.push_back(std::move(layer));
    in = w;
  }
  return layers;
}

namespace {

void check_finite(const std::vector<float>& v, const std::string& what) {
  for (size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw UsageError(what + "[" + std::to_string(i) + "] = " + std::to_string(v[i]) + " is not finite");
}

void check_size(size_t got, size_t expected, const std::string& what, const std::string& shape) {
  if (got != expected) throw UsageError(what + " has " + std::to_string(got) + " entries, expected " + shape);
}

}  // namespace

void validate_policy(const PolicyDescription& p) {
  if (p.obs_dim < 1) throw UsageError("policy obs_dim = " + std::to_string(p.obs_dim) + " must be >= 1");
  if (p.act_dim < 1) throw UsageError("policy act_dim = " + std::to_string(p.act_dim) + " must be >= 1");
  if (p.layers.empty()) throw UsageError("policy has no layers");
  if (!p.obs_scale.empty()) {
    check_size(p.obs_scale.size(), static_cast<size_t>(p.obs_dim), "policy obs_scale",
               "obs_dim = " + std::to_string(p.obs_dim) + " (or none)");
    for (size_t i = 0; i < p.obs_scale.size(); ++i)
      if (!std::isfinite(p.obs_scale[i]) || !(p.obs_scale[i] > 0.0))
        throw UsageError("policy obs_scale[" + std::to_string(i) + "] = " + format_double(p.obs_scale[i]) +
                         " must be finite and > 0");
  }
  if (p.normalizer) {
    const auto& n = *p.normalizer;
    const auto d = static_cast<size_t>(p.obs_dim);
    check_size(n.mean.size(), d, "policy normalizer mean", "obs_dim = " + std::to_string(d));
    check_size(n.var.size(), d, "policy normalizer var", "obs_dim = " + std::to_string(d));
    for (size_t i = 0; i < d; ++i)
      if (!std::isfinite(n.mean[i]) || !std::isfinite(n.var[i]) || n.var[i] < 0.0)
        throw UsageError("policy normalizer entry " + std::to_string(i) + " has mean " +
                         std::to_string(n.mean[i]) + ", var " + std::to_string(n.var[i]) +
                         " (must be finite, var >= 0)");
    if (!(n.clip > 0.0) || !std::isfinite(n.clip))
      throw UsageError("policy normalizer clip = " + std::to_string(n.clip) + " must be finite and > 0");
    if (!(n.eps > 0.0)) throw UsageError("policy normalizer eps = " + std::to_string(n.eps) + " must be > 0");
  }
  int in = p.obs_dim;
  for (size_t l = 0; l < p.layers.size(); ++l) {
    const auto& L = p.layers[l];
    const std::string name = "policy layer " + std::to_string(l);
    const bool head = l + 1 == p.layers.size();
    if (L.in != in)
      throw UsageError(name + ": in = " + std::to_string(L.in) + ", expected " + std::to_string(in) +
                       (l == 0 ? " (obs_dim)" : " (the previous layer's out)"));
    if (L.out < 1) throw UsageError(name + ": out = " + std::to_string(L.out) + " must be >= 1");
    if (head && L.out != p.act_dim)
      throw UsageError(name + " (the head): out = " + std::to_string(L.out) +
                       ", expected act_dim = " + std::to_string(p.act_dim));
    if (head && L.activation != PolicyActivation::None)
      throw UsageError(name + " (the head): activation must be none, got " + to_string(L.activation));
    check_size(L.weight.size(), static_cast<size_t>(L.out) * static_cast<size_t>(L.in), name + ": weight",
               std::to_string(L.out) + " x " + std::to_string(L.in) + " = " +
                   std::to_string(static_cast<size_t>(L.out) * static_cast<size_t>(L.in)));
    check_size(L.bias.size(), static_cast<size_t>(L.out), name + ": bias", std::to_string(L.out));
    check_finite(L.weight, name + ": weight");
    check_finite(L.bias, name + ": bias");
    if (!L.norm_gain.empty() || !L.norm_bias.empty()) {
      check_size(L.norm_gain.size(), static_cast<size_t>(L.out), name + ": norm_gain", std::to_string(L.out));
      check_size(L.norm_bias.size(), static_cast<size_t>(L.out), name + ": norm_bias", std::to_string(L.out));
      check_finite(L.norm_gain, name + ": norm_gain");
      check_finite(L.norm_bias, name + ": norm_bias");
      if (!(L.norm_eps > 0.0))
        throw UsageError(name + ": norm_eps = " + std::to_string(L.norm_eps) + " must be > 0");
    }
    in = L.out;
  }
  if (!std::isfinite(p.mean_clamp) || p.mean_clamp < 0.0)
    throw UsageError("policy mean_clamp = " + std::to_string(p.mean_clamp) + " must be finite and >= 0");
  if (p.rescale) {
    const auto d = static_cast<size_t>(p.act_dim);
    check_size(p.low.size(), d, "policy action low", "act_dim = " + std::to_string(d));
    check_size(p.high.size(), d, "policy action high", "act_dim = " + std::to_string(d));
    for (size_t i = 0; i < d; ++i)
      if (!std::isfinite(p.low[i]) || !std::isfinite(p.high[i]) || p.low[i] > p.high[i])
        throw UsageError("policy action bounds [" + std::to_string(i) + "] = [" + std::to_string(p.low[i]) +
                         ", " + std::to_string(p.high[i]) + "] must be finite with low <= high");
  }
}

void policy_forward(const PolicyDescription& p, const float* obs, float* action) {
  std::vector<float> x(obs, obs + p.obs_dim), y;
  // The env's own scaling. MujocoEnv scales its double observation before rounding to float; here the input
  // is already a float, so the result equals the env's to float rounding (1 ulp), not bit for bit.
  if (!p.obs_scale.empty())
    for (size_t i = 0; i < x.size(); ++i)
      x[i] = static_cast<float>(static_cast<double>(obs[i]) * p.obs_scale[i]);
  if (p.normalizer) {
    const auto& n = *p.normalizer;
    for (size_t i = 0; i < x.size(); ++i)
      x[i] = static_cast<float>(
          std::clamp((static_cast<double>(x[i]) - n.mean[i]) / std::sqrt(n.var[i] + n.eps), -n.clip, n.clip));
  }
  for (const auto& L : p.layers) {
    y.assign(static_cast<size_t>(L.out), 0.0f);
    for (int o = 0; o < L.out; ++o) {
      float s = L.bias[static_cast<size_t>(o)];
      const float* w = L.weight.data() + static_cast<size_t>(o) * static_cast<size_t>(L.in);
      for (int i = 0; i < L.in; ++i) s += w[i] * x[static_cast<size_t>(i)];
      y[static_cast<size_t>(o)] = s;
    }
    if (!L.norm_gain.empty()) {
      double mean = 0.0, var = 0.0;
      for (float v : y) mean += v;
      mean /= L.out;
      for (float v : y) var += (v - mean) * (v - mean);
      var /= L.out;
      const double inv = 1.0 / std::sqrt(var + L.norm_eps);
      for (size_t o = 0; o < y.size(); ++o)
        y[o] = static_cast<float>((y[o] - mean) * inv) * L.norm_gain[o] + L.norm_bias[o];
    }
    for (float& v : y)
      if (L.activation == PolicyActivation::Tanh)
        v = std::tanh(v);
      else if (L.activation == PolicyActivation::ReLU)
        v = std::max(v, 0.0f);
    x.swap(y);
  }
  for (int i = 0; i < p.act_dim; ++i) {
    double u = x[static_cast<size_t>(i)];
    if (p.mean_clamp > 0.0) u = std::clamp(u, -p.mean_clamp, p.mean_clamp);
    if (p.output == PolicyOutput::Tanh) u = std::tanh(u);
    if (p.output == PolicyOutput::Clip) u = std::clamp(u, -1.0, 1.0);
    const auto a = static_cast<float>(u);
    if (!p.rescale) {
      action[i] = a;
      continue;
    }
    // RescaleAction's map (env/wrappers.hpp), in its arithmetic.
    const double low = p.low[static_cast<size_t>(i)], high = p.high[static_cast<size_t>(i)];
    action[i] = static_cast<float>(low + (static_cast<double>(a) + 1.0) * (0.5 * (high - low)));
  }
}

}  // namespace finerl
