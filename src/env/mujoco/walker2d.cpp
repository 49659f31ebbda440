// Walker2d-v4: planar biped. obs = [qpos[1:] (z, angle, 6 joints), clip(qvel, ±10) (9)];
// reward = Δx/dt + 1 − 1e-3·||a||²; terminated when z ∉ (0.8, 2) or angle ∉ (−1, 1) (anchors.md §1.1).
#include <algorithm>

#include "finerl/env/mujoco/robots.hpp"
#include "models.hpp"

namespace finerl {
namespace {

class Walker2d final : public MujocoEnv {
 public:
  explicit Walker2d(const EnvOptions& opts)
      : MujocoEnv(
            {.id = "Walker2d",
             .xml = mjcf::walker2d(),
             .frame_skip = 4,
             .obs_dim = 17,
             .info_names = {"reward_forward", "reward_ctrl", "reward_healthy", "x_position", "x_velocity"}},
            opts) {}

 private:
  void reset_noise(Rng& rng, mjData* d) const override {
    for (int i = 0; i < model()->nq; ++i) d->qpos[i] += rng.uniform(-5e-3, 5e-3);
    for (int i = 0; i < model()->nv; ++i) d->qvel[i] += rng.uniform(-5e-3, 5e-3);
  }
  void observe(const mjData* d, double* obs) const override {
    const int nq = model()->nq, nv = model()->nv;
    for (int i = 1; i < nq; ++i) *obs++ = d->qpos[i];
    for (int i = 0; i < nv; ++i) *obs++ = std::clamp(d->qvel[i], -10.0, 10.0);
  }
  void pre_step(const mjData* d) override { x_before_ = d->qpos[0]; }
  double post_step(const mjData* d, std::span<const double> a, double dt, double* info,
                   bool& terminated) const override {
    const double x_velocity = (d->qpos[0] - x_before_) / dt;
    double ctrl_cost = 0.0;
    for (double ai : a) ctrl_cost += 1e-3 * ai * ai;
    const double z = d->qpos[1], angle = d->qpos[2];
    terminated = !(z > 0.8 && z < 2.0 && angle > -1.0 && angle < 1.0);
    const double healthy_reward = 1.0;  // v4 pays it on every step when terminating on unhealthy states
    info[0] = x_velocity;
    info[1] = -ctrl_cost;
    info[2] = healthy_reward;
    info[3] = d->qpos[0];
    info[4] = x_velocity;
    return x_velocity + healthy_reward - ctrl_cost;
  }
  double x_before_ = 0.0;
};

}  // namespace

std::unique_ptr<MujocoEnv> make_walker2d(const EnvOptions& opts) {
  return std::make_unique<Walker2d>(opts);
}

}  // namespace finerl
