// The MuJoCo task table used by the env registry (src/env/registry.cpp wraps these bare envs).
#include "finerl/env/mujoco/tasks.hpp"

#include "finerl/env/mujoco/robots.hpp"

namespace finerl {

std::vector<EnvFactoryEntry> mujoco_tasks() {
  return {
      {"Ant",
       {"Ant-v4"},
       "MuJoCo quadruped, run forward; obs 27, act 8, dt 0.05 s, 1000 steps (Gymnasium Ant-v4)",
       [](const EnvOptions& o) -> std::unique_ptr<Env> { return make_ant(o); }},
      {"HalfCheetah",
       {"HalfCheetah-v4"},
       "MuJoCo planar runner; obs 17, act 6, dt 0.05 s, 1000 steps (Gymnasium HalfCheetah-v4)",
       [](const EnvOptions& o) -> std::unique_ptr<Env> { return make_half_cheetah(o); }},
      {"Hopper",
       {"Hopper-v4"},
       "MuJoCo one-legged hopper; obs 11, act 3, dt 0.008 s, 1000 steps (Gymnasium Hopper-v4)",
       [](const EnvOptions& o) -> std::unique_ptr<Env> { return make_hopper(o); }},
      {"Walker2d",
       {"Walker2d-v4"},
       "MuJoCo planar biped; obs 17, act 6, dt 0.008 s, 1000 steps (Gymnasium Walker2d-v4)",
       [](const EnvOptions& o) -> std::unique_ptr<Env> { return make_walker2d(o); }},
  };
}

}  // namespace finerl
