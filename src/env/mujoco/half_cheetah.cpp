// HalfCheetah-v4: planar quadruped-like runner. obs = [qpos[1:] (8), qvel (9)]; reward = Δx/dt − 0.1·||a||²;
// never terminates (Gymnasium's half_cheetah_v4.py; docs/envs.md, "HalfCheetah").
#include "finerl/env/mujoco/robots.hpp"
#include "models.hpp"

namespace finerl {
namespace {

class HalfCheetah final : public MujocoEnv {
 public:
  explicit HalfCheetah(const EnvOptions& opts)
      : MujocoEnv({.id = "HalfCheetah",
                   .xml = mjcf::half_cheetah(),
                   .frame_skip = 5,
                   .obs_dim = 17,
                   .info_names = {"reward_forward", "reward_ctrl", "x_position", "x_velocity"}},
                  opts) {}

 private:
  void reset_noise(Rng& rng, mjData* d) const override {
    for (int i = 0; i < model()->nq; ++i) d->qpos[i] += rng.uniform(-0.1, 0.1);
    for (int i = 0; i < model()->nv; ++i) d->qvel[i] += 0.1 * rng.normal();
  }
  void observe(const mjData* d, double* obs) const override {
    for (int i = 1; i < model()->nq; ++i) *obs++ = d->qpos[i];
    for (int i = 0; i < model()->nv; ++i) *obs++ = d->qvel[i];
  }
  void pre_step(const mjData* d) override { x_before_ = d->qpos[0]; }
  double post_step(const mjData* d, std::span<const double> a, double dt, double* info,
                   bool& terminated) const override {
    const double x_velocity = (d->qpos[0] - x_before_) / dt;
    double ctrl_cost = 0.0;
    for (double ai : a) ctrl_cost += 0.1 * ai * ai;
    terminated = false;
    info[0] = x_velocity;  // v4 calls it reward_run
    info[1] = -ctrl_cost;
    info[2] = d->qpos[0];
    info[3] = x_velocity;
    return x_velocity - ctrl_cost;
  }
  double x_before_ = 0.0;
};

}  // namespace

std::unique_ptr<MujocoEnv> make_half_cheetah(const EnvOptions& opts) {
  return std::make_unique<HalfCheetah>(opts);
}

}  // namespace finerl
