#pragma once
// MuJoCo env base with Gymnasium v4 semantics: one mjModel + one mjData per env, the model compiled from
// embedded MJCF (no file on disk), frame skip, reset noise from Rng(seed), observation computed in double and
// handed out as float, per-step reward terms in info(), offscreen rendering (OSMesa) with the model's
// tracking camera.
//
// Time divisor d (docs/envs.md, "Time divisor d"): the physics timestep is divided by d with the same frame
// skip, so the control period is dt/d; the time limit is 1000·d steps; every per-step reward term is divided
// by d, so returns stay on the d = 1 scale.
//
// A blown-up simulation (MuJoCo's bad-qpos/qvel/qacc warnings, which make MuJoCo reset the data, or a
// non-finite state) ends the episode: StepResult.unstable = terminated = true, reward 0, and the observation
// is finite.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "finerl/core/rng.hpp"
#include "finerl/env/env.hpp"

namespace finerl {

// What a task tells the base.
struct MujocoTaskSpec {
  std::string id;      // "Hopper"
  std::string xml;     // MJCF text
  int frame_skip = 1;  // mj_step calls per env step
  int obs_dim = 0;
  int obs_qpos_skip = 1;  // obs = [qpos[skip:], qvel, extras]: the nv velocity entries start at nq - skip
  std::vector<std::string_view> info_names;  // names starting with "reward_" are reward terms (scaled by 1/d)
  bool needs_contact_forces = false;         // call mj_rnePostConstraint after stepping (fills cfrc_ext)
  int base_max_episode_steps = 1000;         // at d = 1
};

class MujocoRenderer;  // OSMesa context + MuJoCo scene (src/env/mujoco/render.cpp)

class MujocoEnv : public Env {
 public:
  ~MujocoEnv() override;
  MujocoEnv(const MujocoEnv&) = delete;
  MujocoEnv& operator=(const MujocoEnv&) = delete;

  const EnvSpec& spec() const override { return spec_; }
  std::span<const float> reset(uint64_t seed) override;
  StepResult step(std::span<const float> action) override;
  std::span<const InfoTerm> info() const override { return info_; }
  // [tag, nq, nv, na, qpos, qvel, act, time, qacc_warmstart]: set_state continues bit for bit.
  std::vector<double> get_state() const override;
  void set_state(std::span<const double> state) override;
  bool render(int width, int height, Frame& out) override;

  // For tests and tools: the simulation itself.
  const mjModel* model() const { return m_; }
  const mjData* data() const { return d_; }
  int frame_skip() const { return task_.frame_skip; }
  int time_divisor() const { return spec_.time_divisor; }
  std::span<const double> applied_action() const { return ctrl_; }  // the clipped action of the last step
  double info_value(std::string_view name) const;                   // throws EnvError for an unknown name

 protected:
  MujocoEnv(MujocoTaskSpec task, const EnvOptions& opts);

  // Adds the task's reset noise to qpos/qvel (d_ was just reset to qpos0, qvel 0).
  virtual void reset_noise(Rng& rng, mjData* d) const = 0;
  // Writes the task_.obs_dim observation values.
  virtual void observe(const mjData* d, double* obs) const = 0;
  // Records what the reward needs before the frame-skip loop (e.g. x position).
  virtual void pre_step(const mjData* d) = 0;
  // Computes the d = 1 per-step reward terms into info (in info_names order) and returns the reward;
  // `dt` is the control period; sets terminated. `ctrl` is the applied (clipped) action, or the action as
  // given with EnvOptions::ctrl_cost_on_raw_action (the tasks use it for the control cost only).
  virtual double post_step(const mjData* d, std::span<const double> ctrl, double dt, double* info,
                           bool& terminated) const = 0;

 private:
  void finish_observation();  // obs_d_ -> obs_ (non-finite values -> 0)
  bool state_is_bad() const;

  MujocoTaskSpec task_;
  EnvSpec spec_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<double> ctrl_;
  std::vector<double> raw_action_;  // the action as given (ctrl_cost_on_raw_action)
  bool ctrl_cost_on_raw_action_ = false;
  double velocity_scale_ = 1.0;  // applied to obs entries [velocity_begin_, velocity_begin_ + nv)
  int velocity_begin_ = 0;
  std::vector<double> obs_d_;
  std::vector<float> obs_;
  std::vector<double> info_values_;
  std::vector<InfoTerm> info_;
  double reward_scale_ = 1.0;
  std::unique_ptr<MujocoRenderer> renderer_;
};

// Compiles MJCF text through a virtual file system (no file on disk); throws EnvError with MuJoCo's message.
mjModel* load_mjcf_string(const std::string& xml, const std::string& name);

}  // namespace finerl
