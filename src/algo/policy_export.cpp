#include "finerl/algo/policy_export.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "finerl/core/error.hpp"

namespace finerl {

namespace {

// Literals that read back to the same value: 9 significant digits for a float, 17 for a double, always with
// a mantissa point and an exponent (so "0" never becomes the invalid literal "0f").
std::string float_literal(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.8ef", static_cast<double>(v));
  return buf;
}

std::string double_literal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.16e", v);
  return buf;
}

template <class T, class F>
void write_array(std::ostringstream& o, const char* type, const std::string& name, const std::vector<T>& v,
                 F literal) {
  o << "alignas(64) constexpr " << type << " " << name << "[" << v.size() << "] = {";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i % 6 == 0) o << "\n    ";
    o << literal(v[i]) << (i + 1 < v.size() ? ", " : "");
  }
  o << "};\n";
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void check_namespace(const std::string& ns) {
  const auto bad = [&] { return UsageError("--namespace '" + ns + "' is not a C++ namespace name"); };
  if (ns.empty()) throw bad();
  size_t start = 0;
  while (true) {
    const size_t end = ns.find("::", start);
    const std::string part = ns.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (part.empty() || std::isdigit(static_cast<unsigned char>(part[0])) != 0) throw bad();
    for (char c : part)
      if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') throw bad();
    if (end == std::string::npos) break;
    start = end + 2;
  }
}

// Layer l's weights transposed to [in][out]: the generated loop runs over outputs innermost, which the
// compiler vectorises without reassociating any sum (y[o] accumulates x[0] w[0][o], x[1] w[1][o], ... in
// order, as a row-major dot product would).
std::vector<float> transposed(const PolicyLayer& L) {
  std::vector<float> t(L.weight.size());
  for (int o = 0; o < L.out; ++o)
    for (int i = 0; i < L.in; ++i)
      t[static_cast<size_t>(i) * static_cast<size_t>(L.out) + static_cast<size_t>(o)] =
          L.weight[static_cast<size_t>(o) * static_cast<size_t>(L.in) + static_cast<size_t>(i)];
  return t;
}

// The generic part of every header: the kernels the forward pass is built from.
constexpr const char* kKernels =
    R"(// y = b + W x with W stored [in][out]; the inner loop over outputs vectorises.
template <int In, int Out>
inline void affine(const float* w, const float* b, const float* x, float* y) noexcept {
  for (int o = 0; o < Out; ++o) y[o] = b[o];
  for (int i = 0; i < In; ++i) {
    const float xi = x[i];
    const float* wi = w + i * Out;
    for (int o = 0; o < Out; ++o) y[o] += wi[o] * xi;
  }
}

// tanh as finerl's networks compute it in training (Eigen 3.4's rational approximation, within 3e-7 of
// std::tanh), branch-free so that the loop over units vectorises.
inline float tanh_approx(float a) noexcept {
  const float c = 7.90531110763549805f;
  const float x = a > c ? c : (a < -c ? -c : a);
  const float x2 = x * x;
  float p = x2 * -2.76076847742355e-16f + 2.00018790482477e-13f;
  p = x2 * p + -8.60467152213735e-11f;
  p = x2 * p + 5.12229709037114e-08f;
  p = x2 * p + 1.48572235717979e-05f;
  p = x2 * p + 6.37261928875436e-04f;
  p = x2 * p + 4.89352455891786e-03f;
  p = x * p;
  float q = x2 * 1.19825839466702e-06f + 1.18534705686654e-04f;
  q = x2 * q + 2.26843463243900e-03f;
  q = x2 * q + 4.89352518554385e-03f;
  const float r = p / q;
  return (a < 0.0004f && a > -0.0004f) ? a : r;
}

template <int N>
inline void tanh_inplace(float* y) noexcept {
  for (int o = 0; o < N; ++o) y[o] = tanh_approx(y[o]);
}

template <int N>
inline void relu_inplace(float* y) noexcept {
  for (int o = 0; o < N; ++o) y[o] = y[o] > 0.0f ? y[o] : 0.0f;
}

// LayerNorm over the N outputs: (y - mean) / sqrt(var + eps) * gain + bias.
template <int N>
inline void layer_norm(float* y, const float* gain, const float* bias, float eps) noexcept {
  float mean = 0.0f, var = 0.0f;
  for (int o = 0; o < N; ++o) mean += y[o];
  mean /= static_cast<float>(N);
  for (int o = 0; o < N; ++o) var += (y[o] - mean) * (y[o] - mean);
  var /= static_cast<float>(N);
  const float inv = 1.0f / std::sqrt(var + eps);
  for (int o = 0; o < N; ++o) y[o] = (y[o] - mean) * inv * gain[o] + bias[o];
}
)";

}  // namespace

std::string policy_header(const PolicyDescription& p, const HeaderOptions& opts) {
  validate_policy(p);
  check_namespace(opts.name_space);
  if (opts.ar1) {
    if (!(opts.ar1->alpha >= 0.0 && opts.ar1->alpha < 1.0))
      throw UsageError("--ar1-alpha = " + number(opts.ar1->alpha) + " is out of range: must be in [0, 1)");
    if (!(opts.ar1->std > 0.0) || !std::isfinite(opts.ar1->std))
      throw UsageError("--ar1-std = " + number(opts.ar1->std) + " is out of range: must be > 0");
  }
  std::ostringstream o;
  o << "// Generated by `finerl export --format header`"
    << (opts.source.empty() ? std::string() : " from " + opts.source) << ".\n"
    << "// The deterministic policy of the run's '" << p.algo << "' agent"
    << (p.env.empty() ? std::string()
                      : " on " + p.env + " (time divisor " + std::to_string(p.time_divisor) + ")")
    << ": forward(obs, action) maps one observation to the action the env applies";
  o << (p.rescale ? ", in the env's action units.\n" : ".\n");
  o << "// Self-contained C++17: no allocation, no exceptions, only the standard library. Compile with -O3 "
       "and\n"
       "// the target's -march (e.g. -march=native): the layer loops then use the CPU's vector units.\n"
       "#pragma once\n\n#include <cmath>\n#include <cstdint>\n\n";
  o << "namespace " << opts.name_space << " {\n\n";
  o << "constexpr const char kAlgo[] = \"" << p.algo << "\";\n";
  o << "constexpr const char kEnvName[] = \"" << p.env << "\";  // the task (\"\": unknown)\n";
  o << "constexpr int kObsDim = " << p.obs_dim << ";\n";
  o << "constexpr int kActDim = " << p.act_dim << ";\n";
  o << "constexpr int kTimeDivisor = " << p.time_divisor << ";\n";
  o << "constexpr double kControlPeriod = " << double_literal(p.control_period)
    << ";  // seconds per env step (0: unknown)\n";
  o << "constexpr bool kRescale = " << (p.rescale ? "true" : "false") << ";  // outputs in the env's units\n";
  const size_t A = static_cast<size_t>(p.act_dim);
  std::vector<float> low(A, -1.0f), high(A, 1.0f);
  if (p.rescale) {
    low = p.low;
    high = p.high;
  }
  o << "// The action box forward() writes into.\n";
  write_array(o, "float", "kActionLow", low, float_literal);
  write_array(o, "float", "kActionHigh", high, float_literal);
  o << "constexpr int kLayerSizes[" << p.layers.size() + 1 << "] = {" << p.obs_dim;
  for (const auto& L : p.layers) o << ", " << L.out;
  o << "};\n\nnamespace detail {\n\n" << kKernels << "\n";

  // Constants.
  if (!p.obs_scale.empty()) {
    o << "// The env's observation scaling (env.velocity_scale): forward() takes the raw observation.\n";
    write_array(o, "double", "kObsScale", p.obs_scale, double_literal);
  }
  if (p.normalizer) {
    const auto& n = *p.normalizer;
    std::vector<double> sd(n.var.size());
    for (size_t i = 0; i < sd.size(); ++i) sd[i] = std::sqrt(n.var[i] + n.eps);
    o << "// Observation normaliser: x = clip((s - mean) / std, -clip, clip), std = sqrt(var + "
      << double_literal(n.eps) << ").\n";
    write_array(o, "double", "kObsMean", n.mean, double_literal);
    write_array(o, "double", "kObsStd", sd, double_literal);
    o << "constexpr double kObsClip = " << double_literal(n.clip) << ";\n";
  }
  for (size_t l = 0; l < p.layers.size(); ++l) {
    const auto& L = p.layers[l];
    o << "// Layer " << l << ": " << L.in << " -> " << L.out << ", " << to_string(L.activation)
      << (L.norm_gain.empty() ? "" : " after LayerNorm") << "; weights [in][out].\n";
    write_array(o, "float", "kW" + std::to_string(l), transposed(L), float_literal);
    write_array(o, "float", "kB" + std::to_string(l), L.bias, float_literal);
    if (!L.norm_gain.empty()) {
      write_array(o, "float", "kG" + std::to_string(l), L.norm_gain, float_literal);
      write_array(o, "float", "kN" + std::to_string(l), L.norm_bias, float_literal);
    }
  }
  std::vector<double> half(A, 1.0), low_d(A, 0.0);
  for (size_t i = 0; i < A; ++i)
    if (p.rescale) {
      low_d[i] = p.low[i];
      half[i] = 0.5 * (static_cast<double>(p.high[i]) - p.low[i]);
    }
  if (p.rescale) {
    o << "// Rescaling from [-1, 1]: a_env = low + (a + 1) * half_range.\n";
    write_array(o, "double", "kRescaleLow", low_d, double_literal);
    write_array(o, "double", "kHalfRange", half, double_literal);
  }

  // The network up to its head (normaliser, layers, mean clamp).
  o << "\n// The network's output u (before the output transform).\ninline void network_output(const float* "
       "obs, float* u) "
       "noexcept {\n";
  std::string x = "obs";
  if (!p.obs_scale.empty()) {
    o << "  float s[kObsDim];\n  for (int i = 0; i < kObsDim; ++i) s[i] = "
         "static_cast<float>(static_cast<double>"
         "(obs[i]) * kObsScale[i]);\n";
    x = "s";
  }
  if (p.normalizer) {
    o << "  float x[kObsDim];\n  for (int i = 0; i < kObsDim; ++i) {\n"
         "    const double z = (static_cast<double>("
      << x
      << "[i]) - kObsMean[i]) / kObsStd[i];\n"
         "    x[i] = static_cast<float>(z < -kObsClip ? -kObsClip : (z > kObsClip ? kObsClip : z));\n  }\n";
    x = "x";
  }
  for (size_t l = 0; l < p.layers.size(); ++l) {
    const auto& L = p.layers[l];
    const bool head = l + 1 == p.layers.size();
    const std::string y = head ? "u" : "h" + std::to_string(l);
    const std::string ls = std::to_string(l);
    if (!head) o << "  float " << y << "[" << L.out << "];\n";
    o << "  affine<" << L.in << ", " << L.out << ">(kW" << ls << ", kB" << ls << ", " << x << ", " << y
      << ");\n";
    if (!L.norm_gain.empty())
      o << "  layer_norm<" << L.out << ">(" << y << ", kG" << ls << ", kN" << ls << ", "
        << float_literal(static_cast<float>(L.norm_eps)) << ");\n";
    if (L.activation == PolicyActivation::Tanh) o << "  tanh_inplace<" << L.out << ">(" << y << ");\n";
    if (L.activation == PolicyActivation::ReLU) o << "  relu_inplace<" << L.out << ">(" << y << ");\n";
    x = y;
  }
  if (p.mean_clamp > 0.0)
    o << "  for (int i = 0; i < kActDim; ++i) {\n    const double m = " << double_literal(p.mean_clamp)
      << ";\n    const double v = u[i];\n    u[i] = static_cast<float>(v < -m ? -m : (v > m ? m : v));\n  "
         "}\n";
  o << "}\n\n";

  // Output transform and rescaling.
  o << "// Output transform (" << to_string(p.output) << ")" << (p.rescale ? " and rescaling" : "")
    << ": u -> the action the env applies.\ninline void finish(const float* u, float* action) noexcept {\n"
       "  for (int i = 0; i < kActDim; ++i) {\n    double v = u[i];\n";
  if (p.output == PolicyOutput::Tanh) o << "    v = std::tanh(v);\n";
  if (p.output == PolicyOutput::Clip) o << "    v = v < -1.0 ? -1.0 : (v > 1.0 ? 1.0 : v);\n";
  if (p.rescale)
    o << "    const float a = static_cast<float>(v);\n"
         "    action[i] = static_cast<float>(kRescaleLow[i] + (static_cast<double>(a) + 1.0) * "
         "kHalfRange[i]);\n";
  else
    o << "    action[i] = static_cast<float>(v);\n";
  o << "  }\n}\n\n";
  if (opts.ar1) {
    o << "// SplitMix64 and a Box-Muller normal draw (one per call).\n"
         "inline std::uint64_t next_u64(std::uint64_t& s) noexcept {\n"
         "  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);\n"
         "  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;\n"
         "  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;\n"
         "  return z ^ (z >> 31);\n}\n\n"
         "inline double normal(std::uint64_t& s) noexcept {\n"
         "  const double u1 = (static_cast<double>(next_u64(s) >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]\n"
         "  const double u2 = static_cast<double>(next_u64(s) >> 11) * 0x1.0p-53;          // [0, 1)\n"
         "  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);\n}\n\n";
  }
  o << "}  // namespace detail\n\n";
  o << "// The deterministic policy: obs [kObsDim] -> action [kActDim].\n"
       "inline void forward(const float* obs, float* action) noexcept {\n"
       "  float u[kActDim];\n  detail::network_output(obs, u);\n  detail::finish(u, action);\n}\n";
  if (opts.ar1) {
    o << "\n// The AR(1) behaviour policy (on-robot exploration): a_t = transform(u(s_t) + xi_t), xi_1 = std "
         "eps_1,\n"
         "// xi_t = alpha xi_{t-1} + sqrt(1 - alpha^2) std eps_t, eps ~ N(0, 1) per dimension. Call reset() "
         "at every\n"
         "// episode start; the same seed gives the same noise sequence.\n";
    o << "constexpr double kAr1Alpha = " << double_literal(opts.ar1->alpha) << ";\n";
    o << "constexpr double kAr1Std = " << double_literal(opts.ar1->std) << ";\n\n";
    o << "struct NoiseState {\n  std::uint64_t rng = 0;\n  double xi[kActDim] = {};\n  bool started = "
         "false;\n};\n\n"
         "inline void reset(NoiseState& s, std::uint64_t seed) noexcept {\n"
         "  s.rng = seed;\n  for (double& v : s.xi) v = 0.0;\n  s.started = false;\n}\n\n"
         "inline void behaviour(const float* obs, float* action, NoiseState& s) noexcept {\n"
         "  float u[kActDim];\n  detail::network_output(obs, u);\n"
         "  const double innovation = s.started ? std::sqrt(1.0 - kAr1Alpha * kAr1Alpha) : 1.0;\n"
         "  for (int i = 0; i < kActDim; ++i) {\n"
         "    s.xi[i] = (s.started ? kAr1Alpha * s.xi[i] : 0.0) + innovation * kAr1Std * "
         "detail::normal(s.rng);\n"
         "    u[i] = static_cast<float>(static_cast<double>(u[i]) + s.xi[i]);\n  }\n"
         "  s.started = true;\n  detail::finish(u, action);\n}\n";
  }
  o << "\n}  // namespace " << opts.name_space << "\n";
  return o.str();
}

std::string policy_json(const PolicyDescription& p, const std::string& source) {
  validate_policy(p);
  using nlohmann::json;
  json j;
  j["format"] = "finerl-policy";
  j["version"] = 2;  // 2: obs_scale (a version-1 reader would feed a scaled run's policy the wrong inputs)
  j["source"] = source;
  j["algo"] = p.algo;
  j["env"] = p.env;
  j["time_divisor"] = p.time_divisor;
  j["control_period"] = p.control_period;
  j["obs_dim"] = p.obs_dim;
  j["act_dim"] = p.act_dim;
  j["computation"] =
      "s = obs * obs_scale if obs_scale (the env's observation scaling; obs is the raw observation); "
      "x = clip((s - mean) / sqrt(var + eps), -clip, clip) if normalizer; for each layer: x = activation("
      "layer_norm(W x + b)) (layer_norm if present; W [out][in]); u = clamp(x, -mean_clamp, mean_clamp) if "
      "mean_clamp > 0; a = output(u) (identity | tanh | clip to [-1, 1]); a_env = low + (a + 1) / 2 * "
      "(high - low) if action.rescale";
  if (p.obs_scale.empty())
    j["obs_scale"] = nullptr;
  else
    j["obs_scale"] = p.obs_scale;
  if (p.normalizer)
    j["normalizer"] = {{"mean", p.normalizer->mean},
                       {"var", p.normalizer->var},
                       {"clip", p.normalizer->clip},
                       {"eps", p.normalizer->eps}};
  else
    j["normalizer"] = nullptr;
  json layers = json::array();
  for (const auto& L : p.layers) {
    json w = json::array();
    for (int r = 0; r < L.out; ++r) {
      const auto* row = L.weight.data() + static_cast<size_t>(r) * static_cast<size_t>(L.in);
      w.push_back(std::vector<float>(row, row + L.in));
    }
    json layer = {{"in", L.in},
                  {"out", L.out},
                  {"activation", to_string(L.activation)},
                  {"weight", w},
                  {"bias", L.bias}};
    if (L.norm_gain.empty())
      layer["layer_norm"] = nullptr;
    else
      layer["layer_norm"] = {{"gain", L.norm_gain}, {"bias", L.norm_bias}, {"eps", L.norm_eps}};
    layers.push_back(std::move(layer));
  }
  j["layers"] = std::move(layers);
  j["mean_clamp"] = p.mean_clamp;
  j["output"] = to_string(p.output);
  j["action"] = {{"rescale", p.rescale}, {"low", p.low}, {"high", p.high}};
  return j.dump() + "\n";
}

}  // namespace finerl
