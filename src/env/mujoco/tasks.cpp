// Placeholder until the MuJoCo tasks land (issue 4): registers no tasks.
#include "finerl/env/mujoco/tasks.hpp"

namespace finerl {
std::vector<EnvFactoryEntry> mujoco_tasks() { return {}; }
}  // namespace finerl
