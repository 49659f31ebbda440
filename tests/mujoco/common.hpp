#pragma once
// Shared helpers of the MuJoCo tests.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "finerl/core/rng.hpp"
#include "finerl/env/mujoco/robots.hpp"

namespace finerl::test {

struct TaskCase {
  std::string name;
  std::function<std::unique_ptr<MujocoEnv>(const EnvOptions&)> make;
};

inline std::vector<TaskCase> all_tasks() {
  return {{"Ant", [](const EnvOptions& o) { return make_ant(o); }},
          {"HalfCheetah", [](const EnvOptions& o) { return make_half_cheetah(o); }},
          {"Hopper", [](const EnvOptions& o) { return make_hopper(o); }},
          {"Walker2d", [](const EnvOptions& o) { return make_walker2d(o); }}};
}

// Uniform random action in [-scale, scale]^dim.
inline std::vector<float> random_action(Rng& rng, size_t dim, double scale = 1.0) {
  std::vector<float> a(dim);
  for (auto& x : a) x = static_cast<float>(rng.uniform(-scale, scale));
  return a;
}

}  // namespace finerl::test
