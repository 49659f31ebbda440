#pragma once
// The four robot tasks (Gymnasium v4 semantics; docs/envs.md has the observation/action/reward tables).
// These build the bare env in its native action box without a time-limit wrapper; make_env() adds both
// wrappers.
#include <memory>

#include "finerl/env/env.hpp"
#include "finerl/env/mujoco/mujoco_env.hpp"

namespace finerl {

struct AntOptions {
  // v4 `use_contact_forces`: append the 14 bodies' clipped cfrc_ext (84 values) to the observation and
  // subtract the contact cost 5e-4·||clip(cfrc_ext, -1, 1)||² from the reward. Off by default, as in v4.
  bool use_contact_forces = false;
};

std::unique_ptr<MujocoEnv> make_ant(const EnvOptions& opts = {}, const AntOptions& ant = {});
std::unique_ptr<MujocoEnv> make_half_cheetah(const EnvOptions& opts = {});
std::unique_ptr<MujocoEnv> make_hopper(const EnvOptions& opts = {});
std::unique_ptr<MujocoEnv> make_walker2d(const EnvOptions& opts = {});

}  // namespace finerl
