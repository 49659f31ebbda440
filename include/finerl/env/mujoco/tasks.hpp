#pragma once
// MuJoCo task factories, used by the env registry (src/env/registry.cpp).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "finerl/env/env.hpp"

namespace finerl {

struct EnvFactoryEntry {
  std::string name;                  // canonical name, e.g. "Hopper"
  std::vector<std::string> aliases;  // e.g. {"Hopper-v4"}
  // One line for `finerl list envs`, ending in the d = 1 spec: "...; obs 11, act 3, dt 0.008 s, 1000 steps (...)"
  std::string description;
  // Builds the bare env (native action box, no time limit wrapper); time_divisor is applied by the env itself.
  std::function<std::unique_ptr<Env>(const EnvOptions&)> make;
};

// All MuJoCo tasks (Ant, HalfCheetah, Hopper, Walker2d).
std::vector<EnvFactoryEntry> mujoco_tasks();

}  // namespace finerl
