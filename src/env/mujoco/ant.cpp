// Ant-v4: quadruped on a free joint. obs = [qpos[2:] (z, quat, 8 joints), qvel (14)] (+ 84 clipped cfrc_ext
// with use_contact_forces); reward = Δx/dt + 1 − 0.5·||a||² (− 5e-4·||clip(cfrc_ext, ±1)||²); terminated when
// the state is not finite or the torso z ∉ [0.2, 1.0] (Gymnasium's ant_v4.py; docs/envs.md, "Ant"). The
// torso x, y come from the free joint's qpos (= the torso frame position). v4 reads data.xpos after stepping
// instead; with the Ant's RK4 integrator that is the kinematics of the last RK4 stage, close to the new qpos
// but not equal to it (docs/envs.md, "Where finerl differs from Gymnasium v4", item 2).
#include <algorithm>
#include <cmath>

#include "finerl/env/mujoco/robots.hpp"
#include "models.hpp"

namespace finerl {
namespace {

class Ant final : public MujocoEnv {
 public:
  Ant(const EnvOptions& opts, const AntOptions& ant)
      : MujocoEnv(
            {.id = "Ant",
             .xml = mjcf::ant(),
             .frame_skip = 5,
             .obs_dim = ant.use_contact_forces ? 27 + 14 * 6 : 27,
             .obs_qpos_skip = 2,
             .info_names = {"reward_forward", "reward_ctrl", "reward_healthy", "reward_contact", "x_position",
                            "y_position", "x_velocity", "y_velocity", "distance_from_origin"},
             .needs_contact_forces = ant.use_contact_forces},
            opts),
        contact_(ant.use_contact_forces) {}

 private:
  void reset_noise(Rng& rng, mjData* d) const override {
    for (int i = 0; i < model()->nq; ++i) d->qpos[i] += rng.uniform(-0.1, 0.1);
    for (int i = 0; i < model()->nv; ++i) d->qvel[i] += 0.1 * rng.normal();
  }
  void observe(const mjData* d, double* obs) const override {
    for (int i = 2; i < model()->nq; ++i) *obs++ = d->qpos[i];
    for (int i = 0; i < model()->nv; ++i) *obs++ = d->qvel[i];
    if (contact_)
      for (int i = 0; i < 6 * model()->nbody; ++i) *obs++ = std::clamp(d->cfrc_ext[i], -1.0, 1.0);
  }
  void pre_step(const mjData* d) override {
    x_before_ = d->qpos[0];
    y_before_ = d->qpos[1];
  }
  double post_step(const mjData* d, std::span<const double> a, double dt, double* info,
                   bool& terminated) const override {
    const double x_velocity = (d->qpos[0] - x_before_) / dt, y_velocity = (d->qpos[1] - y_before_) / dt;
    double ctrl_cost = 0.0, contact_cost = 0.0;
    for (double ai : a) ctrl_cost += 0.5 * ai * ai;
    if (contact_)
      for (int i = 0; i < 6 * model()->nbody; ++i) {
        const double f = std::clamp(d->cfrc_ext[i], -1.0, 1.0);
        contact_cost += 5e-4 * f * f;
      }
    // v4 healthy: the whole state finite (checked by the base) and 0.2 <= z <= 1.0 (inclusive).
    terminated = !(d->qpos[2] >= 0.2 && d->qpos[2] <= 1.0);
    const double healthy_reward = 1.0;  // v4 pays it on every step when terminating on unhealthy states
    info[0] = x_velocity;
    info[1] = -ctrl_cost;
    info[2] = healthy_reward;
    info[3] = -contact_cost;
    info[4] = d->qpos[0];
    info[5] = d->qpos[1];
    info[6] = x_velocity;
    info[7] = y_velocity;
    info[8] = std::hypot(d->qpos[0], d->qpos[1]);
    return x_velocity + healthy_reward - ctrl_cost - contact_cost;
  }
  bool contact_;
  double x_before_ = 0.0, y_before_ = 0.0;
};

}  // namespace

std::unique_ptr<MujocoEnv> make_ant(const EnvOptions& opts, const AntOptions& ant) {
  return std::make_unique<Ant>(opts, ant);
}

}  // namespace finerl
