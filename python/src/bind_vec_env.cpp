// finerl._finerl.VecEnv: n copies of a registered task stepped in C++ (finerl/env/vec_env.hpp), returning
// Gymnasium vector-API arrays; the Python class finerl.VecEnv adds the spaces and the info dicts.
#include <pybind11/stl.h>

#include <cstring>
#include <random>

#include "bindings.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/vec_env.hpp"

namespace finerl::python {
namespace {

class NativeVecEnv {
 public:
  NativeVecEnv(const std::string& name, int n, const EnvOptions& o, int threads, const std::string& mode)
      : vec_(make_copies(name, n, o), threads, parse_mode(mode)) {
    const size_t rows = static_cast<size_t>(vec_.num_envs());
    ended_.resize(rows);
    final_obs_.resize(rows * vec_.spec().observation.dim());
  }

  // reset(seeds) -> obs (n, obs_dim); seeds: one per copy.
  py::array_t<float> reset(const std::vector<uint64_t>& seeds) {
    const auto n = static_cast<py::ssize_t>(vec_.num_envs());
    py::array_t<float> obs({n, static_cast<py::ssize_t>(vec_.spec().observation.dim())});
    std::span<float> out(obs.mutable_data(), static_cast<size_t>(obs.size()));
    py::gil_scoped_release release;
    vec_.reset(seeds, out);
    return obs;
  }

  // step(actions (n, act_dim)) -> (obs, rewards, terminated, truncated, final_obs or None, ended or None)
  py::tuple step(const py::handle& actions_in) {
    const size_t n = static_cast<size_t>(vec_.num_envs()), od = vec_.spec().observation.dim();
    const auto actions = float_array(actions_in, "actions", vec_.spec().action.dim(), n);
    const auto rows = static_cast<py::ssize_t>(n);
    py::array_t<float> obs({rows, static_cast<py::ssize_t>(od)});
    py::array_t<double> rewards(rows);
    py::array_t<bool> terminated(rows), truncated(rows);
    static_assert(sizeof(bool) == sizeof(uint8_t));
    const bool same_step = vec_.autoreset() == AutoresetMode::SameStep;
    VecStepOutput out{{obs.mutable_data(), n * od},
                      {rewards.mutable_data(), n},
                      {reinterpret_cast<uint8_t*>(terminated.mutable_data()), n},
                      {reinterpret_cast<uint8_t*>(truncated.mutable_data()), n},
                      same_step ? std::span<float>(final_obs_) : std::span<float>(),
                      same_step ? std::span<uint8_t>(ended_) : std::span<uint8_t>()};
    {
      py::gil_scoped_release release;
      vec_.step(std::span<const float>(actions.data(), static_cast<size_t>(actions.size())), out);
    }
    if (!same_step) return py::make_tuple(obs, rewards, terminated, truncated, py::none(), py::none());
    // Gymnasium's SameStep infos: "final_obs" (an object array, None where the copy did not end) and its
    // mask "_final_obs".
    py::array final_obs(py::dtype("O"), std::vector<py::ssize_t>{rows});
    py::array_t<bool> mask(rows);
    auto* cells = static_cast<PyObject**>(final_obs.mutable_data());
    for (size_t i = 0; i < n; ++i) {
      mask.mutable_data()[i] = ended_[i] != 0;
      py::object v = ended_[i] ? py::object(copy_to_numpy({final_obs_.data() + i * od, od})) : py::none();
      Py_XDECREF(cells[i]);
      cells[i] = v.release().ptr();
    }
    return py::make_tuple(obs, rewards, terminated, truncated, final_obs, mask);
  }

  const VecEnv& vec() const { return vec_; }

 private:
  static std::vector<std::unique_ptr<Env>> make_copies(const std::string& name, int n, const EnvOptions& o) {
    if (n < 1 || n > 65536)
      throw UsageError("num_envs = " + std::to_string(n) + " is out of range: must be in [1, 65536]");
    std::vector<std::unique_ptr<Env>> envs;
    for (int i = 0; i < n; ++i) envs.push_back(make_env(name, o));
    return envs;
  }
  static AutoresetMode parse_mode(const std::string& m) {
    if (m == "next_step") return AutoresetMode::NextStep;
    if (m == "same_step") return AutoresetMode::SameStep;
    throw UsageError("autoreset_mode = '" + m + "': must be next_step or same_step");
  }

  VecEnv vec_;
  std::vector<uint8_t> ended_;
  std::vector<float> final_obs_;
};

}  // namespace

void bind_vec_env(py::module_& m) {
  py::class_<NativeVecEnv>(m, "VecEnv")
      .def(py::init([](const std::string& name, int n, int time_divisor, int max_episode_steps,
                       bool rescale_actions, const std::string& goal_view, double velocity_scale,
                       bool ctrl_cost_on_raw_action, bool reset_keeps_control, int threads,
                       const std::string& autoreset_mode) {
             if (threads < 1)
               throw UsageError("threads = " + std::to_string(threads) + " is out of range: must be >= 1");
             return std::make_unique<NativeVecEnv>(
                 name, n,
                 env_options(time_divisor, max_episode_steps, rescale_actions, goal_view, velocity_scale,
                             ctrl_cost_on_raw_action, reset_keeps_control),
                 threads, autoreset_mode);
           }),
           py::arg("name"), py::arg("num_envs"), py::arg("time_divisor") = 1,
           py::arg("max_episode_steps") = -1, py::arg("rescale_actions") = true,
           py::arg("goal_view") = "flat", py::arg("velocity_scale") = 1.0,
           py::arg("ctrl_cost_on_raw_action") = false, py::arg("reset_keeps_control") = true,
           py::arg("threads") = 1, py::arg("autoreset_mode") = "next_step")
      .def("reset", &NativeVecEnv::reset, py::arg("seeds"))
      .def("step", &NativeVecEnv::step, py::arg("actions"))
      .def_property_readonly("num_envs", [](const NativeVecEnv& v) { return v.vec().num_envs(); })
      .def_property_readonly("threads", [](const NativeVecEnv& v) { return v.vec().threads(); });
}

}  // namespace finerl::python
