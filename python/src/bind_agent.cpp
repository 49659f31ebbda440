// finerl._finerl.Agent: a run built by the CLI's own rules (run_setup: preset, config keys, checks), trained by
// the C++ Trainer, with the CLI's run folder and checkpoint files (docs/python.md, "Agents").
#include <pybind11/stl.h>

#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "finerl/algo/presets.hpp"
#include "finerl/algo/registry.hpp"
#include "finerl/core/archive.hpp"
#include "finerl/core/error.hpp"
#include "finerl/env/registry.hpp"
#include "finerl/nn/cpu_kernels.hpp"
#include "finerl/nn/threads.hpp"
#include "finerl/train/evaluate.hpp"
#include "finerl/train/metrics.hpp"
#include "finerl/train/run_identity.hpp"
#include "finerl/train/trainer.hpp"
#include "py_env.hpp"
#include "run_setup.hpp"

namespace finerl::python {
namespace {

namespace fs = std::filesystem;

py::dict row_dict(const MetricRow& row) {
  py::dict d;
  for (const auto& c : metric_columns()) {
    if (c.kind == ColumnKind::Count)
      d[c.name] = row.*(c.count);
    else
      d[c.name] = row.*(c.real);
  }
  for (const auto& [name, v] : row.stats) d[py::str(name)] = v;
  return d;
}

// finerl's SIGINT/SIGTERM handlers while the trainer runs without the GIL (Python's own handler could not
// run then), Python's again afterwards. A Ctrl-C thus ends learn() with a checkpoint, as in the CLI.
class TrainerSignals {
 public:
  TrainerSignals() {
    for (int s : kSignals) sigaction(s, nullptr, &saved_[index(s)]);
    install_signal_handlers();
  }
  ~TrainerSignals() {
    for (int s : kSignals) sigaction(s, &saved_[index(s)], nullptr);
  }

 private:
  static constexpr int kSignals[] = {SIGINT, SIGTERM, SIGUSR1};
  static size_t index(int s) { return s == SIGINT ? 0 : s == SIGTERM ? 1 : 2; }
  struct sigaction saved_[3]{};
};

struct NewAgent {
  std::string algo, env, preset, config_file, out;
  std::optional<int> time_divisor, threads;
  uint64_t seed = 0;
  std::vector<std::string> sets;
  bool force = false;
  py::object py_env, py_eval_env;  // None: `env` is a registered task
};

class NativeAgent {
 public:
  // A new run (the flags of `finerl train`); out "" writes no run folder.
  explicit NativeAgent(const NewAgent& a) : write_(!a.out.empty()) {
    cli::NewRunFlags f;
    f.algo = a.algo;
    f.env = a.py_env.is_none() ? a.env : python_env_name(a.py_env);
    f.config = a.config_file;
    f.preset = a.preset;
    if (a.time_divisor) f.time_divisor = std::to_string(*a.time_divisor);
    f.seed = std::to_string(a.seed);
    if (a.threads) f.threads = std::to_string(*a.threads);
    f.sets = a.sets;
    cfg_ = cli::new_run_config(f);
    if (!write_) cfg_.set("run.out", "");
    build(a.out, a.py_env, a.py_eval_env);
    if (write_) cli::prepare_out_dir(out_, a.force);
  }

  // An existing run folder: its config.yaml and the checkpoint `which` (latest: training continues there and
  // writes into the folder, as `finerl train --resume`; best: the policy only, for predict / evaluate).
  NativeAgent(const std::string& run_dir, const std::string& which) : write_(which == "latest") {
    if (which != "latest" && which != "best")
      throw UsageError("checkpoint = '" + which + "': must be latest or best");
    const std::string cfg_path = run_dir + "/config.yaml";
    if (!fs::exists(cfg_path))
      throw UsageError("'" + run_dir + "' is not a finerl run folder (no config.yaml)");
    cfg_ = Config::from_yaml_file(cfg_path);
    build(run_dir, py::none(), py::none());
    out_ = run_dir;
    const std::string ck = run_dir + "/checkpoints/" + which + ".ckpt";
    if (fs::exists(ck))
      load(ck);
    else if (which == "best")
      throw CheckpointError("run '" + run_dir + "' has no checkpoint (" + ck + ")");
  }

  NativeAgent(const NativeAgent&) = delete;
  NativeAgent& operator=(const NativeAgent&) = delete;

  // Trains `steps` more env steps; callback(row: dict) -> bool | None after every evaluation row (False stops
  // training with a checkpoint). Returns True when the budget was reached, False when stopped early.
  bool learn(int64_t steps, const py::object& callback) {
    if (steps < 1) throw UsageError("total_steps = " + std::to_string(steps) + ": must be >= 1");
    if (policy_only_)
      throw UsageError(
          "this agent was loaded from a policy file (best.ckpt): it can predict and evaluate "
          "but not train; load the run's latest checkpoint to continue training");
    const int64_t total = trainer_->state().env_step + steps;
    trainer_->set_total_steps(total);
    cfg_.set("train.steps", std::to_string(total));
    if (write_) write_file_atomic(out_ + "/config.yaml", cfg_.to_yaml() + "\n");
    callback_ = callback;
    callback_error_.reset();
    TrainOutcome outcome;
    bool interrupted_by_signal = false;
    try {
      TrainerSignals signals;
      py::gil_scoped_release release;
      outcome = trainer_->run();
      interrupted_by_signal = stop_requested();
      clear_stop_request();
    } catch (...) {
      callback_ = py::none();
      if (callback_error_) {
        py::error_already_set original = std::move(*callback_error_);  // the callback's own exception
        callback_error_.reset();
        throw original;
      }
      throw;
    }
    callback_ = py::none();
    if (interrupted_by_signal) {  // the checkpoint is written; Python sees the Ctrl-C it would have seen
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
    return outcome == TrainOutcome::Finished;
  }

  // The agent's action for one observation (shape (obs_dim,)) or a batch (n, obs_dim), in the agent's
  // normalised box [-1, 1] (the envs of make_env rescale it). deterministic: A(s); else the behaviour policy,
  // which advances its noise state.
  py::array_t<float> predict(const py::handle& obs_in, bool deterministic) {
    const size_t od = parts_.env->spec().observation.dim(), ad = parts_.env->spec().action.dim();
    const py::array probe = py::array::ensure(obs_in);
    const bool batch = probe && probe.ndim() == 2;
    const size_t rows = batch ? static_cast<size_t>(probe.shape(0)) : 0;
    const auto obs = float_array(obs_in, "observation", od, rows);
    const size_t n = batch ? rows : 1;
    py::array_t<float> out =
        batch ? py::array_t<float>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(ad)})
              : py::array_t<float>(static_cast<py::ssize_t>(ad));
    {
      py::gil_scoped_release release;
      for (size_t i = 0; i < n; ++i)
        parts_.agent->act(std::span<const float>(obs.data() + i * od, od), !deterministic,
                          std::span<float>(out.mutable_data() + i * ad, ad));
    }
    return out;
  }

  py::dict evaluate(int episodes, uint64_t seed) {
    if (episodes < 1 || episodes > 100000)
      throw UsageError("episodes = " + std::to_string(episodes) + " is out of range: must be in [1, 100000]");
    Rng seeds = Rng::derive(seed, "eval-cli");  // the seeds of `finerl eval --seed`
    std::vector<float> scratch;
    EvalResult r;
    {
      py::gil_scoped_release release;
      r = evaluate_policy(evaluation_env(), *parts_.agent, episodes, seeds,
                          default_hf_cutoff_hz(parts_.env->spec()), scratch);
    }
    py::dict d;
    d["return_mean"] = r.return_mean;
    d["return_std"] = r.return_std;
    d["length_mean"] = r.length_mean;
    d["success_rate"] = r.success_rate;
    d["smoothness"] = r.smoothness;
    d["hf_share"] = r.hf_share;
    d["returns"] = r.returns;
    return d;
  }

  // The CLI's checkpoint format (checkpoints/latest.ckpt): the whole run state, for exact continuation.
  void save(const std::string& path) const {
    py::gil_scoped_release release;
    trainer_->save_checkpoint(path);
  }

  // A checkpoint (whole run state) or a policy file (best.ckpt: weights only), of this algorithm, env and
  // config (CheckpointError naming the first difference otherwise).
  void load(const std::string& path) {
    py::gil_scoped_release release;
    const Archive ar = Archive::read_file(path);
    if (ar.has("meta/kind") && ar.get_string("meta/kind") == "policy") {
      check_identity(ar, run_identity(parts_.algo, parts_.env_name, parts_.env->spec(), cfg_.to_yaml()),
                     path);
      parts_.agent->load_policy(ar);
      policy_only_ = true;
      return;
    }
    trainer_->load_checkpoint(path);
    policy_only_ = false;
  }

  const cli::RunParts& parts() const { return parts_; }
  const Trainer& trainer() const { return *trainer_; }
  std::string config_yaml() const { return cfg_.to_yaml(); }
  std::string out() const { return write_ ? out_ : std::string(); }

 private:
  void build(const std::string& out, const py::object& py_env, const py::object& py_eval_env) {
    cli::EnvMaker maker;
    if (!py_env.is_none()) {
      if (py_eval_env.is_none())
        throw UsageError("a Python env needs a second instance for the evaluation episodes (eval_env)");
      int made = 0;
      maker = [&](const std::string&, const EnvOptions& o) -> std::unique_ptr<Env> {
        const bool evaluation = made++ > 0;  // build_run makes the training env first
        // The registry's wrappers: agents act in [-1, 1] (env.rescale_actions); the time limit is the Python
        // env's spec.max_episode_steps (where it truncates itself too), none without one.
        return wrap_env(std::make_unique<PyEnv>(evaluation ? py_eval_env : py_env, evaluation), o);
      };
    }
    cli::CheckedRun checked = cli::check_run(cfg_, out, maker);
    parts_ = std::move(checked.parts);
    TrainerOptions opts = std::move(checked.opts);
    out_ = checked.out;
    opts.seed = parts_.seed;
    opts.out_dir = write_ ? out_ : std::string();
    opts.algo = parts_.algo;
    opts.env = parts_.env_name;
    opts.config_yaml = cfg_.to_yaml();
    opts.machine = nn::current_cpu_kernels().describe() + "; " + nn::current_threads().describe();
    opts.on_row = [this](const MetricRow& row) {
      py::gil_scoped_acquire gil;
      if (callback_.is_none()) return true;
      try {
        const py::object r = callback_(row_dict(row));
        return r.is_none() || PyObject_IsTrue(r.ptr()) == 1;
      } catch (py::error_already_set& e) {
        const std::string what = e.what();
        callback_error_ = std::make_unique<py::error_already_set>(std::move(e));
        throw Error("the learn() callback raised " + what);
      }
    };
    trainer_ = std::make_unique<Trainer>(*parts_.env, *parts_.eval_env, *parts_.agent, opts);
  }

  // evaluate()'s env: an instance of its own for registered tasks, so that evaluating between learn() calls
  // cannot change the trainer's evaluation env (some tasks' resets depend on their previous episode).
  Env& evaluation_env() {
    if (parts_.env_name.rfind("python:", 0) == 0) return *parts_.eval_env;
    if (!own_eval_env_) own_eval_env_ = make_env(parts_.env_name, env_options_from_config(cfg_));
    return *own_eval_env_;
  }

  Config cfg_;
  cli::RunParts parts_;
  std::unique_ptr<Env> own_eval_env_;
  std::unique_ptr<Trainer> trainer_;
  std::string out_;
  bool write_ = false, policy_only_ = false;
  py::object callback_ = py::none();
  std::unique_ptr<py::error_already_set> callback_error_;
};

}  // namespace

void bind_agent(py::module_& m) {
  m.def("list_algos", [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& e : list_agents()) out.emplace_back(e.name, e.description);
    return out;
  });
  m.def("list_presets", [] {
    std::vector<std::tuple<std::string, std::string, std::string>> out;
    for (const auto& p : list_presets()) out.emplace_back(p.name, p.algo, p.description);
    return out;
  });
  py::class_<NativeAgent>(m, "Agent")
      .def(py::init([](const std::string& algo, const std::string& env, const std::vector<std::string>& sets,
                       uint64_t seed, std::optional<int> time_divisor, const std::string& preset,
                       const std::string& config_file, std::optional<int> threads, const std::string& out,
                       bool force, const py::object& py_env, const py::object& py_eval_env) {
             NewAgent a{algo,    env,  preset, config_file, out,    time_divisor,
                        threads, seed, sets,   force,       py_env, py_eval_env};
             return std::make_unique<NativeAgent>(a);
           }),
           py::arg("algo"), py::arg("env"), py::arg("sets"), py::arg("seed"), py::arg("time_divisor"),
           py::arg("preset"), py::arg("config_file"), py::arg("threads"), py::arg("out"), py::arg("force"),
           py::arg("py_env"), py::arg("py_eval_env"))
      .def(py::init([](const std::string& run_dir, const std::string& which) {
             return std::make_unique<NativeAgent>(run_dir, which);
           }),
           py::arg("run_dir"), py::arg("checkpoint"))
      .def("learn", &NativeAgent::learn, py::arg("total_steps"), py::arg("callback") = py::none())
      .def("predict", &NativeAgent::predict, py::arg("observation"), py::arg("deterministic") = true)
      .def("evaluate", &NativeAgent::evaluate, py::arg("episodes") = 10, py::arg("seed") = 12345)
      .def("save", &NativeAgent::save, py::arg("path"))
      .def("load", &NativeAgent::load, py::arg("path"))
      .def_property_readonly("algo", [](const NativeAgent& a) { return a.parts().algo; })
      .def_property_readonly("env_name", [](const NativeAgent& a) { return a.parts().env_name; })
      .def_property_readonly("seed", [](const NativeAgent& a) { return a.parts().seed; })
      .def_property_readonly("time_divisor", [](const NativeAgent& a) { return a.parts().time_divisor; })
      .def_property_readonly("env_step", [](const NativeAgent& a) { return a.trainer().state().env_step; })
      .def_property_readonly("episodes", [](const NativeAgent& a) { return a.trainer().state().episodes; })
      .def_property_readonly("observation_dim",
                             [](const NativeAgent& a) { return a.parts().env->spec().observation.dim(); })
      .def_property_readonly("action_dim",
                             [](const NativeAgent& a) { return a.parts().env->spec().action.dim(); })
      .def_property_readonly("config_yaml", &NativeAgent::config_yaml)
      .def_property_readonly("out", &NativeAgent::out)
      .def_property_readonly("metrics", [](const NativeAgent& a) {
        py::list rows;
        for (const auto& r : a.trainer().state().metrics.rows()) rows.append(row_dict(r));
        return rows;
      });
}

}  // namespace finerl::python
