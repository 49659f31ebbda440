#pragma once
// Hopper-v4 and Walker2d-v4 share everything but their model and their health rule: obs = [qpos[1:],
// clip(qvel, ±10)]; reward = Δx/dt + 1 − 1e-3·||a||² (the healthy reward is paid on every step, as v4 does
// when it terminates on unhealthy states); terminated when the task's rule says unhealthy (Gymnasium's
// hopper_v4.py / walker2d_v4.py; docs/envs.md, "Hopper", "Walker2d").
#include <memory>
#include <string>

#include "finerl/env/mujoco/mujoco_env.hpp"

namespace finerl::planar {

using HealthRule = bool (*)(const mjModel* m, const mjData* d);

struct WalkerTask {
  std::string id;
  std::string xml;
  int obs_dim = 0;
  HealthRule healthy = nullptr;
};

std::unique_ptr<MujocoEnv> make_walker(const WalkerTask& task, const EnvOptions& opts);

}  // namespace finerl::planar
