#pragma once
/** @file The parts of the `_uavnav` extension module, each defined in its own file. */

#include <pybind11/pybind11.h>

namespace uavnav::python {

namespace py = pybind11;

/** Scenario, EnvConfig, SupervisorConfig, their loaders, World, plan, evaluate, train. */
void BindTools(py::module_& m);
/** Env (one UavNavEnv, Gymnasium's step/reset) and VectorEnv (n envs on worker threads). */
void BindEnvs(py::module_& m);
/** Policy: a checkpointed agent with act(obs, deterministic). */
void BindPolicy(py::module_& m);

}  // namespace uavnav::python
