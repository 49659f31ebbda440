// MuJoCo env base: model loading from a string, stepping with frame skip, reset noise, state save/restore.
#include "finerl/env/mujoco/mujoco_env.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <string>

#include "finerl/core/error.hpp"
#include "finerl/env/wrappers.hpp"  // check_action, check_state
#include "render.hpp"

namespace finerl {
namespace {

constexpr double kStateTag = 20220202.0;  // format tag of get_state() (MuJoCo 2.2.2 layout)

// MuJoCo's default handlers print to stdout, write MUJOCO_LOG.TXT into the working directory and (for errors)
// call exit(). Warnings are reported through StepResult.unstable instead; errors become EnvError.
void quiet_warning(const char*) {}
[[noreturn]] void throwing_error(const char* msg) {
  throw EnvError(std::string("MuJoCo error: ") + msg);
}
void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mju_user_warning == nullptr) mju_user_warning = quiet_warning;
    if (mju_user_error == nullptr) mju_user_error = throwing_error;
  });
}

bool all_finite(const mjtNum* x, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

}  // namespace

mjModel* load_mjcf_string(const std::string& xml, const std::string& name) {
  install_mujoco_handlers();
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: never on the stack
  mj_defaultVFS(vfs.get());
  const std::string file = name + ".xml";
  const int len = static_cast<int>(xml.size());
  if (mj_makeEmptyFileVFS(vfs.get(), file.c_str(), len) != 0)
    throw EnvError(name + ": cannot create the virtual MJCF file");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file.c_str())], xml.data(), xml.size());
  char err[1000] = "";
  mjModel* m = mj_loadXML(file.c_str(), vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw EnvError(name + ": MJCF does not compile: " + err);
  return m;
}

MujocoEnv::MujocoEnv(MujocoTaskSpec task, const EnvOptions& opts) : task_(std::move(task)) {
  if (opts.time_divisor < 1)
    throw ConfigError("env.time_divisor = " + std::to_string(opts.time_divisor) +
                      ": must be an integer >= 1");
  if (opts.max_episode_steps < -1)
    throw ConfigError("env.max_episode_steps = " + std::to_string(opts.max_episode_steps) +
                      ": must be -1 (default), 0 (no limit) or positive");
  // Checked before the model exists: a constructor that throws runs no destructor.
  if (!(opts.velocity_scale > 0.0) || !std::isfinite(opts.velocity_scale))
    throw ConfigError("env.velocity_scale = " + std::to_string(opts.velocity_scale) +
                      " is out of range: must be finite and > 0");
  m_ = load_mjcf_string(task_.xml, task_.id);
  d_ = mj_makeData(m_);
  const int dv = opts.time_divisor;
  m_->opt.timestep /= dv;  // same frame skip: the control period is dt / d
  reward_scale_ = 1.0 / dv;

  std::vector<float> lo(m_->nu), hi(m_->nu);
  for (int i = 0; i < m_->nu; ++i) {
    const bool limited = m_->actuator_ctrllimited[i] != 0;
    lo[i] = limited ? static_cast<float>(m_->actuator_ctrlrange[2 * i]) : -INFINITY;
    hi[i] = limited ? static_cast<float>(m_->actuator_ctrlrange[2 * i + 1]) : INFINITY;
  }
  spec_.id = task_.id;
  spec_.action = Box(lo, hi);
  spec_.observation = Box::uniform(task_.obs_dim, -INFINITY, INFINITY);
  spec_.dt = m_->opt.timestep * task_.frame_skip;
  spec_.time_divisor = dv;
  spec_.max_episode_steps =
      opts.max_episode_steps == -1 ? task_.base_max_episode_steps * dv : opts.max_episode_steps;

  ctrl_.assign(m_->nu, 0.0);
  raw_action_.assign(m_->nu, 0.0);
  ctrl_cost_on_raw_action_ = opts.ctrl_cost_on_raw_action;
  velocity_scale_ = opts.velocity_scale;
  velocity_begin_ = m_->nq - task_.obs_qpos_skip;
  if (velocity_scale_ != 1.0) {
    spec_.obs_scale.assign(static_cast<size_t>(task_.obs_dim), 1.0);
    for (int i = velocity_begin_; i < velocity_begin_ + m_->nv; ++i)
      spec_.obs_scale[static_cast<size_t>(i)] = velocity_scale_;
  }
  obs_d_.assign(task_.obs_dim, 0.0);
  obs_.assign(task_.obs_dim, 0.0f);
  info_values_.assign(task_.info_names.size(), 0.0);
  for (auto name : task_.info_names) info_.push_back({name, 0.0});
}

MujocoEnv::~MujocoEnv() {
  renderer_.reset();  // needs the model
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

std::span<const float> MujocoEnv::reset(uint64_t seed) {
  mj_resetData(m_, d_);
  Rng rng(seed);
  reset_noise(rng, d_);
  mj_forward(m_, d_);
  if (task_.needs_contact_forces) mj_rnePostConstraint(m_, d_);
  std::fill(ctrl_.begin(), ctrl_.end(), 0.0);
  std::fill(info_values_.begin(), info_values_.end(), 0.0);
  for (auto& t : info_) t.value = 0.0;
  observe(d_, obs_d_.data());
  finish_observation();
  return obs_;
}

bool MujocoEnv::state_is_bad() const {
  return d_->warning[mjWARN_BADQPOS].number > 0 || d_->warning[mjWARN_BADQVEL].number > 0 ||
         d_->warning[mjWARN_BADQACC].number > 0 || !all_finite(d_->qpos, m_->nq) ||
         !all_finite(d_->qvel, m_->nv);
}

StepResult MujocoEnv::step(std::span<const float> action) {
  check_action(spec_, action);  // size and finiteness: a NaN/inf action is a caller bug
  for (size_t i = 0; i < ctrl_.size(); ++i) {
    // The env clips before applying (docs/envs.md, "Common semantics"); the wrappers hand the native box
    // through unclipped.
    raw_action_[i] = static_cast<double>(action[i]);
    ctrl_[i] = std::clamp(raw_action_[i], static_cast<double>(spec_.action.low[i]),
                          static_cast<double>(spec_.action.high[i]));
    d_->ctrl[i] = ctrl_[i];
  }
  for (int w = mjWARN_BADQPOS; w <= mjWARN_BADQACC; ++w) d_->warning[w].number = 0;

  pre_step(d_);
  for (int k = 0; k < task_.frame_skip; ++k) mj_step(m_, d_);
  if (task_.needs_contact_forces) mj_rnePostConstraint(m_, d_);  // v4: fills cfrc_ext after stepping

  StepResult r;
  if (state_is_bad()) {
    // MuJoCo has already reset the data after a bad qpos/qvel/qacc; a non-finite state is replaced the same
    // way, so the observation handed out is finite. The transition's reward is meaningless: report 0.
    if (!all_finite(d_->qpos, m_->nq) || !all_finite(d_->qvel, m_->nv)) {
      mj_resetData(m_, d_);
      mj_forward(m_, d_);
    }
    r.unstable = r.terminated = true;
    std::fill(info_values_.begin(), info_values_.end(), 0.0);
    for (auto& t : info_) t.value = 0.0;
    observe(d_, obs_d_.data());
    finish_observation();
    r.obs = obs_;
    return r;
  }
  bool terminated = false;
  const double reward = post_step(d_, ctrl_cost_on_raw_action_ ? raw_action_ : ctrl_, spec_.dt,
                                  info_values_.data(), terminated);
  for (size_t i = 0; i < info_.size(); ++i) {
    // Reward terms are divided by d (docs/envs.md, "Time divisor d"); physical quantities (x_velocity ...)
    // are reported as they are.
    const bool is_reward_term = info_[i].name.starts_with("reward_");
    info_[i].value = is_reward_term ? info_values_[i] * reward_scale_ : info_values_[i];
  }
  observe(d_, obs_d_.data());
  finish_observation();
  r.obs = obs_;
  r.reward = reward * reward_scale_;
  r.terminated = terminated;
  return r;
}

void MujocoEnv::finish_observation() {
  if (velocity_scale_ != 1.0)
    for (int i = velocity_begin_; i < velocity_begin_ + m_->nv; ++i)
      obs_d_[static_cast<size_t>(i)] *= velocity_scale_;
  for (size_t i = 0; i < obs_.size(); ++i)
    obs_[i] = std::isfinite(obs_d_[i]) ? static_cast<float>(obs_d_[i]) : 0.0f;
}

double MujocoEnv::info_value(std::string_view name) const {
  for (const auto& t : info_)
    if (t.name == name) return t.value;
  throw EnvError(spec_.id + ": no info term '" + std::string(name) + "'");
}

std::vector<double> MujocoEnv::get_state() const {
  std::vector<double> s;
  s.reserve(6 + m_->nq + 2 * m_->nv + m_->na);
  s.push_back(kStateTag);
  s.push_back(m_->nq);
  s.push_back(m_->nv);
  s.push_back(m_->na);
  s.insert(s.end(), d_->qpos, d_->qpos + m_->nq);
  s.insert(s.end(), d_->qvel, d_->qvel + m_->nv);
  s.insert(s.end(), d_->act, d_->act + m_->na);
  s.push_back(d_->time);
  s.insert(s.end(), d_->qacc_warmstart, d_->qacc_warmstart + m_->nv);  // the solver's warm start: exactness
  return s;
}

void MujocoEnv::set_state(std::span<const double> s) {
  const size_t expected = 5 + m_->nq + 2 * m_->nv + m_->na;
  check_state(spec_, s, expected);  // size and finiteness
  if (s[0] != kStateTag || s[1] != m_->nq || s[2] != m_->nv || s[3] != m_->na)
    throw EnvError(spec_.id + ": set_state got a state that does not belong to this env (expected tag " +
                   std::to_string(kStateTag) + ", nq " + std::to_string(m_->nq) + ", nv " +
                   std::to_string(m_->nv) + ", na " + std::to_string(m_->na) + ")");
  const double* p = s.data() + 4;
  mj_resetData(m_, d_);
  std::copy(p, p + m_->nq, d_->qpos);
  p += m_->nq;
  std::copy(p, p + m_->nv, d_->qvel);
  p += m_->nv;
  std::copy(p, p + m_->na, d_->act);
  p += m_->na;
  d_->time = *p++;
  mj_forward(m_, d_);  // derived quantities for observation and rendering
  if (task_.needs_contact_forces) mj_rnePostConstraint(m_, d_);
  std::copy(p, p + m_->nv, d_->qacc_warmstart);  // after mj_forward, so nothing overwrites it
  observe(d_, obs_d_.data());
  finish_observation();
}

bool MujocoEnv::render(int width, int height, Frame& out) {
  if (!renderer_) renderer_ = std::make_unique<MujocoRenderer>();
  return renderer_->render(m_, d_, width, height, out);
}

}  // namespace finerl
