#include "finerl/algo/policy_torchscript.hpp"

#include <torch/script.h>
#include <torch/torch.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "finerl/core/error.hpp"

namespace finerl {

namespace {

std::string literal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // a float literal, not an int
  return s;
}

torch::Tensor floats(const std::vector<float>& v, std::vector<int64_t> shape) {
  return torch::tensor(v, torch::kFloat32).reshape(shape).clone();
}

torch::Tensor doubles(const std::vector<double>& v) {
  return torch::tensor(v, torch::kFloat64).clone();
}

}  // namespace

std::string policy_torchscript_source(const PolicyDescription& p) {
  std::ostringstream o;
  o << "def forward(self, obs: Tensor) -> Tensor:\n";
  o << "    x = obs.float()\n";
  if (!p.obs_scale.empty()) o << "    x = (x.double() * self.obs_scale).float()\n";
  if (p.normalizer) {
    const std::string c = literal(p.normalizer->clip);
    o << "    z = (x.double() - self.obs_mean) / self.obs_std\n";
    o << "    x = torch.clamp(z, -" << c << ", " << c << ").float()\n";
  }
  for (size_t l = 0; l < p.layers.size(); ++l) {
    const auto& L = p.layers[l];
    const std::string s = std::to_string(l);
    o << "    x = torch.matmul(x, self.w" << s << ".t()) + self.b" << s << "\n";
    if (!L.norm_gain.empty())
      o << "    x = torch.layer_norm(x, [" << L.out << "], self.g" << s << ", self.n" << s << ", "
        << literal(L.norm_eps) << ", False)\n";
    if (L.activation == PolicyActivation::Tanh) o << "    x = torch.tanh(x)\n";
    if (L.activation == PolicyActivation::ReLU) o << "    x = torch.relu(x)\n";
  }
  o << "    v = x.double()\n";
  if (p.mean_clamp > 0.0)
    o << "    v = torch.clamp(v, -" << literal(p.mean_clamp) << ", " << literal(p.mean_clamp) << ")\n";
  if (p.output == PolicyOutput::Tanh) o << "    v = torch.tanh(v)\n";
  if (p.output == PolicyOutput::Clip) o << "    v = torch.clamp(v, -1.0, 1.0)\n";
  o << "    a = v.float()\n";
  if (p.rescale) o << "    a = (self.action_low + (a.double() + 1.0) * self.half_range).float()\n";
  o << "    return a\n";
  return o.str();
}

void save_policy_torchscript(const PolicyDescription& p, const std::string& path) {
  validate_policy(p);
  torch::NoGradGuard no_grad;
  torch::jit::Module m("FinerlPolicy");
  if (!p.obs_scale.empty()) m.register_buffer("obs_scale", doubles(p.obs_scale));
  if (p.normalizer) {
    std::vector<double> sd(p.normalizer->var.size());
    for (size_t i = 0; i < sd.size(); ++i) sd[i] = std::sqrt(p.normalizer->var[i] + p.normalizer->eps);
    m.register_buffer("obs_mean", doubles(p.normalizer->mean));
    m.register_buffer("obs_std", doubles(sd));
  }
  for (size_t l = 0; l < p.layers.size(); ++l) {
    const auto& L = p.layers[l];
    const std::string s = std::to_string(l);
    m.register_parameter("w" + s, floats(L.weight, {L.out, L.in}), false);
    m.register_parameter("b" + s, floats(L.bias, {L.out}), false);
    if (!L.norm_gain.empty()) {
      m.register_parameter("g" + s, floats(L.norm_gain, {L.out}), false);
      m.register_parameter("n" + s, floats(L.norm_bias, {L.out}), false);
    }
  }
  if (p.rescale) {
    std::vector<double> low(p.low.begin(), p.low.end()), half(p.low.size());
    for (size_t i = 0; i < half.size(); ++i) half[i] = 0.5 * (static_cast<double>(p.high[i]) - p.low[i]);
    m.register_buffer("action_low", doubles(low));
    m.register_buffer("half_range", doubles(half));
  }
  try {
    m.define(policy_torchscript_source(p));
  } catch (const c10::Error& e) {
    throw Error("building the TorchScript policy failed: " + std::string(e.what_without_backtrace()));
  }
  try {
    m.save(path);
  } catch (const c10::Error& e) {
    throw IoError("cannot write TorchScript policy '" + path +
                  "': " + std::string(e.what_without_backtrace()));
  }
}

}  // namespace finerl
