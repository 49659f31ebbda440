// Hopper-v4: one-legged planar hopper. obs = [qpos[1:] (z, angle, 3 joints), clip(qvel, ±10) (6)];
// reward = Δx/dt + 1 − 1e-3·||a||²; terminated when unhealthy (anchors.md §1.1).
#include <algorithm>

#include "finerl/env/mujoco/robots.hpp"
#include "models.hpp"

namespace finerl {
namespace {

class Hopper final : public MujocoEnv {
 public:
  explicit Hopper(const EnvOptions& opts)
      : MujocoEnv(
            {.id = "Hopper",
             .xml = mjcf::hopper(),
             .frame_skip = 4,
             .obs_dim = 11,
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
    // v4 healthy: every entry of (qpos[2:], qvel) in (−100, 100), z > 0.7, |angle| < 0.2 (strict bounds).
    bool healthy = d->qpos[1] > 0.7 && d->qpos[2] > -0.2 && d->qpos[2] < 0.2;
    for (int i = 2; i < model()->nq; ++i) healthy = healthy && d->qpos[i] > -100.0 && d->qpos[i] < 100.0;
    for (int i = 0; i < model()->nv; ++i) healthy = healthy && d->qvel[i] > -100.0 && d->qvel[i] < 100.0;
    terminated = !healthy;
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

std::unique_ptr<MujocoEnv> make_hopper(const EnvOptions& opts) {
  return std::make_unique<Hopper>(opts);
}

}  // namespace finerl
