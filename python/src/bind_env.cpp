// finerl._finerl.Env: one registered task behind Gymnasium's reset/step signatures (the Python class
// finerl.Env wraps it; docs/python.md), and rollout(), the same episode driven entirely from C++.
#include <pybind11/stl.h>

#include <chrono>
#include <cstring>
#include <limits>
#include <optional>
#include <random>

#include "bindings.hpp"
#include "finerl/core/config.hpp"
#include "finerl/core/error.hpp"
#include "finerl/core/rng.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/env/vec_env.hpp"

namespace finerl::python {
namespace {

// Gymnasium seeds: non-negative integers; finerl's resets take 64 bits.
uint64_t seed_value(const py::handle& seed) {
  if (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed))
    throw UsageError("seed must be an int in [0, 2^64) or None, got " +
                     std::string(py::str(py::type::of(seed).attr("__name__"))));
  const py::int_ v = py::reinterpret_borrow<py::int_>(seed);
  if (py::bool_(v < py::int_(0)) || py::bool_(v >= py::int_(1).attr("__lshift__")(64)))
    throw UsageError("seed = " + py::cast<std::string>(py::str(py::object(v))) +
                     " is out of range: must be in [0, 2^64)");
  return v.cast<uint64_t>();
}

py::array_t<float> box_bound(const std::vector<float>& v) {
  return copy_to_numpy(v);
}

class NativeEnv {
 public:
  NativeEnv(const std::string& name, const EnvOptions& o, int render_width, int render_height)
      : env_(make_env(name, o)), width_(render_width), height_(render_height) {
    if (render_width < 1 || render_height < 1 || render_width > 8192 || render_height > 8192)
      throw UsageError("render size " + std::to_string(render_width) + "x" + std::to_string(render_height) +
                       " is out of range: width and height must be in [1, 8192]");
  }

  const EnvSpec& spec() const { return env_->spec(); }

  // reset(seed=None) -> (obs, info). A seed restarts the stream of later reset seeds, as Gymnasium's
  // reset(seed=...) reseeds the env's np_random; without any seed so far the stream starts from entropy.
  py::tuple reset(const py::object& seed) {
    uint64_t s;
    if (!seed.is_none()) {
      s = seed_value(seed);
      seeds_ = reset_seed_stream(s);
      seeded_ = true;
    } else {
      if (!seeded_) {
        std::random_device rd;
        seeds_ = Rng((static_cast<uint64_t>(rd()) << 32) ^ rd());
        seeded_ = true;
      }
      s = seeds_.derive_seed();
    }
    std::span<const float> obs;
    {
      py::gil_scoped_release release;
      obs = env_->reset(s);
    }
    return py::make_tuple(copy_to_numpy(obs), info_dict(nullptr));
  }

  // step(action) -> (obs, reward, terminated, truncated, info)
  py::tuple step(const py::handle& action) {
    const auto a = float_array(action, "action", env_->spec().action.dim());
    StepResult r;
    {
      py::gil_scoped_release release;
      r = env_->step(std::span<const float>(a.data(), static_cast<size_t>(a.size())));
    }
    return py::make_tuple(copy_to_numpy(r.obs), r.reward, r.terminated, r.truncated, info_dict(&r));
  }

  py::object render() {
    Frame f;
    if (!env_->render(width_, height_, f))
      throw UsageError(env_->spec().id + " cannot render here (MuJoCo tasks need OSMesa: libosmesa6-dev)");
    py::array_t<uint8_t> out({f.height, f.width, 3});
    std::memcpy(out.mutable_data(), f.rgb.data(), f.rgb.size());
    return out;
  }

  py::array_t<double> get_state() const {
    const auto s = env_->get_state();
    py::array_t<double> out(static_cast<py::ssize_t>(s.size()));
    std::memcpy(out.mutable_data(), s.data(), s.size() * sizeof(double));
    return out;
  }
  void set_state(const py::array_t<double, py::array::c_style | py::array::forcecast>& s) {
    if (s.ndim() != 1) throw UsageError("set_state: the state must be a 1-D array (from get_state())");
    env_->set_state(std::span<const double>(s.data(), static_cast<size_t>(s.size())));
  }

 private:
  py::dict info_dict(const StepResult* r) const {
    py::dict d;
    for (const auto& t : env_->info()) d[py::str(std::string(t.name))] = t.value;
    if (r && r->unstable) d["unstable"] = true;
    return d;
  }

  std::unique_ptr<Env> env_;
  Rng seeds_;
  bool seeded_ = false;
  int width_, height_;
};

// The C++ reference of a Python-driven episode: reset(seed), then the actions' rows in order until the
// episode ends; every observation, reward and flag is returned (also the baseline of the step benchmarks).
py::dict rollout(const std::string& name, const EnvOptions& o, uint64_t seed, const py::handle& actions_in) {
  auto env = make_env(name, o);
  const size_t ad = env->spec().action.dim(), od = env->spec().observation.dim();
  const py::array a0 = py::array::ensure(actions_in);
  if (!a0 || a0.ndim() != 2)
    throw UsageError("rollout: actions must be a 2-D array (steps x " + std::to_string(ad) + ")");
  const auto steps = static_cast<size_t>(a0.shape(0));
  const auto actions = float_array(actions_in, "actions", ad, steps);
  std::vector<float> obs;
  std::vector<double> rewards;
  std::vector<uint8_t> terminated, truncated;
  obs.reserve((steps + 1) * od);
  double seconds = 0.0;
  {
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    const auto first = env->reset(seed);
    obs.insert(obs.end(), first.begin(), first.end());
    for (size_t t = 0; t < steps; ++t) {
      const StepResult r = env->step(std::span<const float>(actions.data() + t * ad, ad));
      obs.insert(obs.end(), r.obs.begin(), r.obs.end());
      rewards.push_back(r.reward);
      terminated.push_back(r.terminated);
      truncated.push_back(r.truncated);
      if (r.terminated || r.truncated) break;
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  const auto n = static_cast<py::ssize_t>(rewards.size());
  py::array_t<float> o_arr({n + 1, static_cast<py::ssize_t>(od)});
  std::memcpy(o_arr.mutable_data(), obs.data(), obs.size() * sizeof(float));
  py::array_t<bool> term(n), trunc(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    term.mutable_data()[i] = terminated[static_cast<size_t>(i)] != 0;
    trunc.mutable_data()[i] = truncated[static_cast<size_t>(i)] != 0;
  }
  py::dict d;
  d["obs"] = o_arr;
  d["rewards"] = py::array_t<double>(n, rewards.data());
  d["terminated"] = term;
  d["truncated"] = trunc;
  d["seconds"] = seconds;
  return d;
}

}  // namespace

py::array_t<float, py::array::c_style | py::array::forcecast> float_array(const py::handle& x,
                                                                          const char* what, size_t n,
                                                                          size_t rows) {
  const std::string shape =
      rows > 0 ? "(" + std::to_string(rows) + ", " + std::to_string(n) + ")" : "(" + std::to_string(n) + ",)";
  py::array arr = py::array::ensure(x);
  if (!arr) throw UsageError(std::string(what) + " must be an array of shape " + shape);
  const char kind = arr.dtype().kind();
  if (kind != 'f')
    throw UsageError(std::string(what) + " must hold floats (float32 preferred), got dtype " +
                     std::string(py::str(arr.dtype())));
  const size_t want_ndim = rows > 0 ? 2 : 1;
  bool ok = static_cast<size_t>(arr.ndim()) == want_ndim;
  if (ok && rows > 0)
    ok = static_cast<size_t>(arr.shape(0)) == rows && static_cast<size_t>(arr.shape(1)) == n;
  if (ok && rows == 0) ok = static_cast<size_t>(arr.shape(0)) == n;
  if (!ok) {
    std::string got = "(";
    for (py::ssize_t i = 0; i < arr.ndim(); ++i) got += (i ? ", " : "") + std::to_string(arr.shape(i));
    got += arr.ndim() == 1 ? ",)" : ")";
    throw UsageError(std::string(what) + " has shape " + got + ", expected " + shape);
  }
  // float32 C-contiguous arrays pass through without a copy; other float widths are converted once.
  auto converted = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(arr);
  if (!converted) throw py::error_already_set();
  return converted;
}

py::array_t<float> copy_to_numpy(std::span<const float> v) {
  py::array_t<float> out(static_cast<py::ssize_t>(v.size()));
  if (!v.empty()) std::memcpy(out.mutable_data(), v.data(), v.size() * sizeof(float));
  return out;
}

EnvOptions env_options(int time_divisor, int max_episode_steps, bool rescale_actions,
                       const std::string& goal_view, double velocity_scale, bool ctrl_cost_on_raw_action,
                       bool reset_keeps_control) {
  Config c;  // the config keys' own reader, so that ranges and messages are those of env.*
  c.set("env.time_divisor", std::to_string(time_divisor));
  c.set("env.max_episode_steps", std::to_string(max_episode_steps));
  c.set("env.rescale_actions", rescale_actions ? "true" : "false");
  c.set("env.goal_view", goal_view);
  // format_double round-trips exactly (std::to_string would print 1e-7 as 0.000000), and NaN/inf become the
  // YAML spellings the key's reader refuses as "not a finite number".
  c.set("env.velocity_scale", format_double(velocity_scale));
  c.set("env.ctrl_cost_on_raw_action", ctrl_cost_on_raw_action ? "true" : "false");
  c.set("env.reset_keeps_control", reset_keeps_control ? "true" : "false");
  return env_options_from_config(c);
}

void bind_env(py::module_& m) {
  py::class_<NativeEnv>(m, "Env")
      .def(py::init([](const std::string& name, int time_divisor, int max_episode_steps, bool rescale_actions,
                       const std::string& goal_view, double velocity_scale, bool ctrl_cost_on_raw_action,
                       bool reset_keeps_control, int render_width, int render_height) {
             return NativeEnv(name,
                              env_options(time_divisor, max_episode_steps, rescale_actions, goal_view,
                                          velocity_scale, ctrl_cost_on_raw_action, reset_keeps_control),
                              render_width, render_height);
           }),
           py::arg("name"), py::arg("time_divisor") = 1, py::arg("max_episode_steps") = -1,
           py::arg("rescale_actions") = true, py::arg("goal_view") = "flat", py::arg("velocity_scale") = 1.0,
           py::arg("ctrl_cost_on_raw_action") = false, py::arg("reset_keeps_control") = true,
           py::arg("render_width") = 480, py::arg("render_height") = 480)
      .def("reset", &NativeEnv::reset, py::arg("seed") = py::none())
      .def("step", &NativeEnv::step, py::arg("action"))
      .def("render", &NativeEnv::render)
      .def("get_state", &NativeEnv::get_state)
      .def("set_state", &NativeEnv::set_state, py::arg("state"))
      .def_property_readonly("id", [](const NativeEnv& e) { return e.spec().id; })
      .def_property_readonly("dt", [](const NativeEnv& e) { return e.spec().dt; })
      .def_property_readonly("time_divisor", [](const NativeEnv& e) { return e.spec().time_divisor; })
      .def_property_readonly("max_episode_steps",
                             [](const NativeEnv& e) { return e.spec().max_episode_steps; })
      .def_property_readonly("observation_low",
                             [](const NativeEnv& e) { return box_bound(e.spec().observation.low); })
      .def_property_readonly("observation_high",
                             [](const NativeEnv& e) { return box_bound(e.spec().observation.high); })
      .def_property_readonly("action_low", [](const NativeEnv& e) { return box_bound(e.spec().action.low); })
      .def_property_readonly("action_high",
                             [](const NativeEnv& e) { return box_bound(e.spec().action.high); })
      // Empty when the env does not scale its observation, else one factor per entry (env.velocity_scale).
      .def_property_readonly("obs_scale", [](const NativeEnv& e) {
        const auto& s = e.spec().obs_scale;
        py::array_t<double> out(static_cast<py::ssize_t>(s.size()));
        if (!s.empty()) std::memcpy(out.mutable_data(), s.data(), s.size() * sizeof(double));
        return out;
      });

  m.def("list_envs", &list_envs, "Canonical names of the registered tasks, sorted");
  m.def(
      "rollout",
      [](const std::string& name, const py::handle& actions, uint64_t seed, int time_divisor,
         int max_episode_steps, bool rescale_actions, const std::string& goal_view, double velocity_scale,
         bool ctrl_cost_on_raw_action, bool reset_keeps_control) {
        return rollout(name,
                       env_options(time_divisor, max_episode_steps, rescale_actions, goal_view,
                                   velocity_scale, ctrl_cost_on_raw_action, reset_keeps_control),
                       seed, actions);
      },
      py::arg("name"), py::arg("actions"), py::arg("seed") = 0, py::arg("time_divisor") = 1,
      py::arg("max_episode_steps") = -1, py::arg("rescale_actions") = true, py::arg("goal_view") = "flat",
      py::arg("velocity_scale") = 1.0, py::arg("ctrl_cost_on_raw_action") = false,
      py::arg("reset_keeps_control") = true);
}

}  // namespace finerl::python
