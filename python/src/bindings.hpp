#pragma once
// The parts of the extension module, one per file, and the conversions they share.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <string>

#include "finerl/env/env.hpp"

namespace finerl::python {

namespace py = pybind11;

void bind_env(py::module_& m);      // Env, make_env options, rollout (bind_env.cpp)
void bind_vec_env(py::module_& m);  // VecEnv (bind_vec_env.cpp)
void bind_agent(py::module_& m);    // Agent (bind_agent.cpp)

// A float32 C-contiguous view of `x` with exactly `n` entries (shape (n,), or `rows` x n when rows > 0).
// Float arrays of other widths are converted (one copy); integer, boolean, object and string arrays, and
// wrong shapes, are a ValueError naming `what`, the expected shape and what was given.
py::array_t<float, py::array::c_style | py::array::forcecast> float_array(const py::handle& x,
                                                                          const char* what, size_t n,
                                                                          size_t rows = 0);
// A new float32 numpy array holding a copy of `v` (shape (v.size(),)).
py::array_t<float> copy_to_numpy(std::span<const float> v);
// EnvOptions from make_env's keyword arguments (time_divisor, max_episode_steps, rescale_actions, goal_view,
// velocity_scale, ctrl_cost_on_raw_action, reset_keeps_control), checked like the config keys env.*.
EnvOptions env_options(int time_divisor, int max_episode_steps, bool rescale_actions,
                       const std::string& goal_view, double velocity_scale, bool ctrl_cost_on_raw_action,
                       bool reset_keeps_control);

}  // namespace finerl::python
