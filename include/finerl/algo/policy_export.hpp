#pragma once
// Writers of a PolicyDescription (algo/policy.hpp) for deployment, torch-free (docs/deploy.md): JSON for any
// runtime, and a self-contained C++17 header (constexpr weights, forward() without allocation or exceptions,
// only the standard library). The TorchScript writer is in algo/policy_torchscript.hpp (LibTorch).
#include <cstdint>
#include <optional>
#include <string>

#include "finerl/algo/policy.hpp"

namespace finerl {

// The AR(1) behaviour noise the header can add (docs/algorithms.md, AR(1) noise): xi_1 = std eps_1,
// xi_t = alpha xi_{t-1} + sqrt(1 - alpha^2) std eps_t, eps ~ N(0, 1) per action dimension, added to the
// network's output before the output transform. alpha and std are per env step at the run's time divisor.
struct Ar1HeaderNoise {
  double alpha = 0.0;  // [0, 1)
  double std = 0.0;    // > 0, in the agent's action units ([-1, 1] when the env rescales)
};

struct HeaderOptions {
  std::string name_space = "finerl_policy";  // C++ namespace, nested with "::" allowed
  std::optional<Ar1HeaderNoise> ar1;
  std::string source;  // one line for the header's comment (e.g. the run folder and checkpoint)
};

// Throws UsageError for an invalid namespace ("--namespace '1x' is not a C++ identifier") or AR(1) setting
// ("--ar1-alpha = 1 is out of range: must be in [0, 1)"), and validate_policy's errors.
std::string policy_header(const PolicyDescription& p, const HeaderOptions& opts);

// The description as one JSON object ("format": "finerl-policy", "version": 2; weights as [out][in] lists,
// every number exactly the float or double it is in the description). Validates first.
std::string policy_json(const PolicyDescription& p, const std::string& source = "");

}  // namespace finerl
