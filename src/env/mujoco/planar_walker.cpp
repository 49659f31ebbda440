#include "planar_walker.hpp"

#include <algorithm>

namespace finerl::planar {
namespace {

class PlanarWalker final : public MujocoEnv {
 public:
  PlanarWalker(const WalkerTask& task, const EnvOptions& opts)
      : MujocoEnv(
            {.id = task.id,
             .xml = task.xml,
             .frame_skip = 4,
             .obs_dim = task.obs_dim,
             .info_names = {"reward_forward", "reward_ctrl", "reward_healthy", "x_position", "x_velocity"}},
            opts),
        healthy_(task.healthy) {}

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
    terminated = !healthy_(model(), d);
    const double healthy_reward = 1.0;
    info[0] = x_velocity;
    info[1] = -ctrl_cost;
    info[2] = healthy_reward;
    info[3] = d->qpos[0];
    info[4] = x_velocity;
    return x_velocity + healthy_reward - ctrl_cost;
  }

  HealthRule healthy_;
  double x_before_ = 0.0;
};

}  // namespace

std::unique_ptr<MujocoEnv> make_walker(const WalkerTask& task, const EnvOptions& opts) {
  return std::make_unique<PlanarWalker>(task, opts);
}

}  // namespace finerl::planar
