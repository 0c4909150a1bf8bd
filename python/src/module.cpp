// The compiled half of the Python package `uavnav` (the pure-Python half is uavnav/__init__.py).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "conversions.h"
#include "uavnav/core/build_info.h"
#include "uavnav/core/data_files.h"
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
  // The data folder (core/data_files.h) and the build's identity, as the CLI has them.
  m.def("version", &uavnav::core::VersionString,
        "The build: version, commit, build type, "
        "compiler, SIMD flags (uavnav --version)");
  m.def("set_installed_data_dir", &uavnav::core::SetInstalledDataDir, py::arg("folder"));
  m.def(
      "set_data_dir",
      [](const std::string& folder) { uavnav::core::SetDataDir(folder, "set_data_dir"); },
      py::arg("folder"));
  m.def("data_dir", [] {
    const uavnav::core::DataFolder folder = uavnav::core::CurrentDataFolder();
    return py::make_tuple(folder.path, folder.origin);
  });
  m.def(
      "find_data_file",
      [](const std::string& relative) {
        try {
          return uavnav::core::FindDataFile(relative);
        } catch (const std::invalid_argument& e) {
          uavnav::python::ThrowFileNotFound(e.what());
        }
      },
      py::arg("relative"));
  uavnav::python::BindTools(m);
  uavnav::python::BindEnv(m);
  uavnav::python::BindVectorEnv(m);
  uavnav::python::BindPolicy(m);
}
