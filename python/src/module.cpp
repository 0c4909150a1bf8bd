// The compiled half of the Python package `uavnav` (the pure-Python half is uavnav/__init__.py).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "uavnav/policy/agent.h"
#include "uavnav/policy/checkpoint.h"

namespace py = pybind11;

PYBIND11_MODULE(_uavnav, m) {
  m.doc() = "uavnav's C++ library (UavNavEnv, SafetySupervisor, agents, FCL clearances, OMPL "
            "planning) for Python; use the package `uavnav`, which wraps this module.";
  // Library exceptions that are not std::invalid_argument (pybind11 already maps that, and
  // geometry::ConfigError, to ValueError): a bad checkpoint is bad input too.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const uavnav::policy::CheckpointError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const uavnav::policy::DivergenceError& e) {
      PyErr_SetString(PyExc_FloatingPointError, e.what());
    }
  });
  uavnav::python::BindTools(m);
  uavnav::python::BindEnv(m);
  uavnav::python::BindVectorEnv(m);
  uavnav::python::BindPolicy(m);
}
