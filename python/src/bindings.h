#pragma once
/** @file The parts of the `_uavnav` extension module, each defined in its own file. */

#include <pybind11/pybind11.h>

namespace uavnav::python {

namespace py = pybind11;

/** Scenario, EnvConfig, SupervisorConfig, their loaders, World, plan, evaluate, train. */
void BindTools(py::module_& m);
/** Env: one UavNavEnv with Gymnasium's step/reset. */
void BindEnv(py::module_& m);
/** VectorEnv: n UavNavEnvs on worker threads, Gymnasium's vector API. */
void BindVectorEnv(py::module_& m);
/** Policy: a checkpointed agent with act(obs, deterministic). */
void BindPolicy(py::module_& m);

}  // namespace uavnav::python
