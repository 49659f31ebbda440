#pragma once
// A Python object with the Gymnasium Env API seen as a finerl::Env, so that the C++ agents and trainer can
// train on it (slower than a registered task: every reset and step calls into Python, holding the GIL).
//  * spec: observation_space / action_space (Box-like: low, high, shape) give the bounds; dt is the
//    object's `dt` attribute (or unwrapped.dt, or 1 / metadata["render_fps"], else 1 s); max_episode_steps
//    is spec.max_episode_steps where the object has one (the object truncates its episodes itself);
//    time_divisor is the object's `time_divisor` attribute, else 1.
//  * reset(seed) calls reset(seed=seed); step(a) calls step(numpy float32 array).
//  * get_state / set_state call the object's methods of those names where it has them. Without them a
//    checkpoint taken mid-episode cannot be resumed (the training env's set_state throws UsageError saying
//    so); the evaluation env's state is then not restored (its episodes start from seeded resets).
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "finerl/env/env.hpp"

namespace finerl::python {

class PyEnv final : public Env {
 public:
  PyEnv(pybind11::object env, bool evaluation_env);
  ~PyEnv() override;
  const EnvSpec& spec() const override { return spec_; }
  std::span<const float> reset(uint64_t seed) override;
  StepResult step(std::span<const float> action) override;
  std::vector<double> get_state() const override;
  void set_state(std::span<const double> state) override;

 private:
  void read_obs(const pybind11::handle& obs, const char* where);

  pybind11::object env_;
  EnvSpec spec_;
  std::vector<float> obs_;
  bool evaluation_env_;
};

// The name a Python env gets in a run's config (run.env): "python:<spec.id or class name>".
std::string python_env_name(const pybind11::handle& env);

}  // namespace finerl::python
