// Walker2d-v4: planar biped. obs = [qpos[1:] (z, angle, 6 joints), clip(qvel, ±10) (9)];
// reward and dynamics shared with Hopper (planar_walker.hpp).
#include "finerl/env/mujoco/robots.hpp"
#include "models.hpp"
#include "planar_walker.hpp"

namespace finerl {
namespace {

// v4 healthy: z in (0.8, 2) and angle in (−1, 1), strict bounds.
bool walker2d_healthy(const mjModel*, const mjData* d) {
  const double z = d->qpos[1], angle = d->qpos[2];
  return z > 0.8 && z < 2.0 && angle > -1.0 && angle < 1.0;
}

}  // namespace

std::unique_ptr<MujocoEnv> make_walker2d(const EnvOptions& opts) {
  return planar::make_walker({"Walker2d", mjcf::walker2d(), 17, walker2d_healthy}, opts);
}

}  // namespace finerl
