// Hopper-v4: one-legged planar hopper. obs = [qpos[1:] (z, angle, 3 joints), clip(qvel, ±10) (6)];
// reward and dynamics shared with Walker2d (planar_walker.hpp).
#include "finerl/env/mujoco/robots.hpp"
#include "models.hpp"
#include "planar_walker.hpp"

namespace finerl {
namespace {

// v4 healthy: every entry of (qpos[2:], qvel) in (−100, 100), z > 0.7, |angle| < 0.2 (strict bounds).
bool hopper_healthy(const mjModel* m, const mjData* d) {
  bool healthy = d->qpos[1] > 0.7 && d->qpos[2] > -0.2 && d->qpos[2] < 0.2;
  for (int i = 2; i < m->nq; ++i) healthy = healthy && d->qpos[i] > -100.0 && d->qpos[i] < 100.0;
  for (int i = 0; i < m->nv; ++i) healthy = healthy && d->qvel[i] > -100.0 && d->qvel[i] < 100.0;
  return healthy;
}

}  // namespace

std::unique_ptr<MujocoEnv> make_hopper(const EnvOptions& opts) {
  return planar::make_walker({"Hopper", mjcf::hopper(), 11, hopper_healthy}, opts);
}

}  // namespace finerl
