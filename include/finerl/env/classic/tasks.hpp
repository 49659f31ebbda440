#pragma once
// Classic-control task factories, used by the env registry (src/env/registry.cpp).
#include <vector>

#include "finerl/env/mujoco/tasks.hpp"  // EnvFactoryEntry

namespace finerl {

std::vector<EnvFactoryEntry> classic_tasks();  // Pendulum

}  // namespace finerl
