#include "py_env.hpp"

#include <pybind11/numpy.h>

#include <cmath>
#include <cstring>

#include "finerl/core/error.hpp"

namespace finerl::python {

namespace py = pybind11;

namespace {

std::vector<float> bound(const py::handle& space, const char* which, const char* space_name) {
  if (!py::hasattr(space, which))
    throw UsageError(std::string("Python env: ") + space_name + " has no '" + which +
                     "' (a Box-like space with low, high and shape is needed)");
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(space.attr(which));
  if (!a || a.ndim() != 1)
    throw UsageError(std::string("Python env: ") + space_name + "." + which +
                     " must be a 1-D float array (finerl's agents take flat Box spaces)");
  return {a.data(), a.data() + a.size()};
}

double attr_or(const py::handle& o, const char* name, double fallback) {
  if (!py::hasattr(o, name)) return fallback;
  const py::object v = o.attr(name);
  if (v.is_none()) return fallback;
  return v.cast<double>();
}

}  // namespace

std::string python_env_name(const py::handle& env) {
  if (py::hasattr(env, "spec")) {
    const py::object s = env.attr("spec");
    if (!s.is_none() && py::hasattr(s, "id")) return "python:" + s.attr("id").cast<std::string>();
  }
  return "python:" + py::type::of(env).attr("__name__").cast<std::string>();
}

PyEnv::PyEnv(py::object env, bool evaluation_env) : env_(std::move(env)), evaluation_env_(evaluation_env) {
  py::gil_scoped_acquire gil;
  for (const char* m : {"reset", "step", "observation_space", "action_space"})
    if (!py::hasattr(env_, m))
      throw UsageError(std::string("Python env has no '") + m + "': it must follow the Gymnasium Env API");
  spec_.id = python_env_name(env_);
  const py::object os = env_.attr("observation_space"), as = env_.attr("action_space");
  spec_.observation = Box(bound(os, "low", "observation_space"), bound(os, "high", "observation_space"));
  spec_.action = Box(bound(as, "low", "action_space"), bound(as, "high", "action_space"));
  double dt = attr_or(env_, "dt", 0.0);
  if (!(dt > 0) && py::hasattr(env_, "unwrapped")) dt = attr_or(env_.attr("unwrapped"), "dt", 0.0);
  if (!(dt > 0) && py::hasattr(env_, "metadata")) {
    const py::object md = env_.attr("metadata");
    if (py::isinstance<py::dict>(md) && md.contains("render_fps") && !md["render_fps"].is_none())
      dt = 1.0 / md["render_fps"].cast<double>();
  }
  spec_.dt = dt > 0 && std::isfinite(dt) ? dt : 1.0;
  if (py::hasattr(env_, "spec")) {
    const py::object s = env_.attr("spec");
    if (!s.is_none() && py::hasattr(s, "max_episode_steps") && !s.attr("max_episode_steps").is_none())
      spec_.max_episode_steps = s.attr("max_episode_steps").cast<int>();
  }
  spec_.time_divisor = static_cast<int>(attr_or(env_, "time_divisor", 1.0));
  if (spec_.time_divisor < 1) spec_.time_divisor = 1;
  obs_.resize(spec_.observation.dim());
}

PyEnv::~PyEnv() {
  py::gil_scoped_acquire gil;
  env_ = py::object();
}

void PyEnv::read_obs(const py::handle& obs, const char* where) {
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(obs);
  if (!a || static_cast<size_t>(a.size()) != obs_.size())
    throw EnvError("Python env " + spec_.id + ": " + where + " returned an observation of " +
                   std::to_string(a ? a.size() : 0) + " values, its observation_space has " +
                   std::to_string(obs_.size()));
  std::memcpy(obs_.data(), a.data(), obs_.size() * sizeof(float));
}

std::span<const float> PyEnv::reset(uint64_t seed) {
  py::gil_scoped_acquire gil;
  const py::object r = env_.attr("reset")(py::arg("seed") = seed);
  if (!py::isinstance<py::tuple>(r) || py::len(r) != 2)
    throw EnvError("Python env " + spec_.id + ": reset() must return (obs, info)");
  read_obs(r.cast<py::tuple>()[0], "reset()");
  return obs_;
}

StepResult PyEnv::step(std::span<const float> action) {
  py::gil_scoped_acquire gil;
  py::array_t<float> a(static_cast<py::ssize_t>(action.size()));
  std::memcpy(a.mutable_data(), action.data(), action.size() * sizeof(float));
  const py::object r = env_.attr("step")(a);
  if (!py::isinstance<py::tuple>(r) || py::len(r) != 5)
    throw EnvError("Python env " + spec_.id +
                   ": step() must return (obs, reward, terminated, truncated, info)");
  const auto t = r.cast<py::tuple>();
  read_obs(t[0], "step()");
  StepResult s;
  s.obs = obs_;
  s.reward = t[1].cast<double>();
  s.terminated = t[2].cast<bool>();
  s.truncated = t[3].cast<bool>();
  return s;
}

std::vector<double> PyEnv::get_state() const {
  py::gil_scoped_acquire gil;
  if (!py::hasattr(env_, "get_state")) return {};
  const auto a =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(env_.attr("get_state")());
  if (!a) throw EnvError("Python env " + spec_.id + ": get_state() must return a 1-D array of numbers");
  return {a.data(), a.data() + a.size()};
}

void PyEnv::set_state(std::span<const double> state) {
  py::gil_scoped_acquire gil;
  if (!py::hasattr(env_, "set_state")) {
    if (evaluation_env_) return;
    throw UsageError("Python env " + spec_.id +
                     " has no get_state/set_state: a checkpoint taken mid-episode cannot be resumed on it");
  }
  py::array_t<double> a(static_cast<py::ssize_t>(state.size()));
  if (!state.empty()) std::memcpy(a.mutable_data(), state.data(), state.size() * sizeof(double));
  env_.attr("set_state")(a);
}

}  // namespace finerl::python
