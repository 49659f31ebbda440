// The extension module finerl._finerl (docs/python.md). finerl's error types become Python exceptions with
// the same messages: ConfigError and UsageError derive from ValueError, the others from RuntimeError, all
// from finerl.Error.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "finerl/core/error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_finerl, m) {
  m.doc() = "finerl: fine time discretization RL (C++ core). Use the `finerl` package, not this module.";
  // Translators run newest first, so the base class is registered first and the specific ones after it.
  static py::exception<finerl::Error> error(m, "Error", PyExc_RuntimeError);
  // The classes live as long as the interpreter: held by the module and by these never-released pointers.
  auto derived = [&](const char* name, PyObject* base) {
    py::tuple bases = py::make_tuple(error, py::handle(base));
    PyObject* cls = PyErr_NewException((std::string("finerl._finerl.") + name).c_str(), bases.ptr(), nullptr);
    if (!cls) throw py::error_already_set();
    m.attr(name) = py::handle(cls);
    return cls;
  };
  static PyObject* const config_error = derived("ConfigError", PyExc_ValueError);
  static PyObject* const usage_error = derived("UsageError", PyExc_ValueError);
  static PyObject* const checkpoint_error = derived("CheckpointError", PyExc_RuntimeError);
  static PyObject* const env_error = derived("EnvError", PyExc_RuntimeError);
  static PyObject* const diverged_error = derived("DivergedError", PyExc_RuntimeError);
  static PyObject* const io_error = derived("IoError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const finerl::ConfigError& e) {
      PyErr_SetString(config_error, e.what());
    } catch (const finerl::UsageError& e) {
      PyErr_SetString(usage_error, e.what());
    } catch (const finerl::CheckpointError& e) {
      PyErr_SetString(checkpoint_error, e.what());
    } catch (const finerl::EnvError& e) {
      PyErr_SetString(env_error, e.what());
    } catch (const finerl::DivergedError& e) {
      PyErr_SetString(diverged_error, e.what());
    } catch (const finerl::IoError& e) {
      PyErr_SetString(io_error, e.what());
    }
  });
  finerl::python::bind_env(m);
  finerl::python::bind_vec_env(m);
  finerl::python::bind_agent(m);
}
