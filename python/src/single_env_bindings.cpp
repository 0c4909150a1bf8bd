// _uavnav.Env: one UavNavEnv with Gymnasium's reset/step.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.h"
#include "conversions.h"
#include "env_outputs.h"
#include "env_slot.h"

namespace uavnav::python {
namespace {

using hybrid::EnvConfig;
using hybrid::SupervisorConfig;
using ScenarioPtr = std::shared_ptr<geometry::Scenario>;

/** One env. */
class Env {
 public:
  Env(const ScenarioPtr& scenario, const EnvConfig& config,
      const std::optional<SupervisorConfig>& supervisor)
      : slot_(scenario, config, supervisor, 1), dim_(slot_.env().observation_dim()) {}

  py::tuple Reset(py::handle seed, py::handle options) {
    const std::optional<uint64_t> s = ToSeed(seed, "seed");
    CheckResetOptions(options);
    const uint64_t used = slot_.Reset(s);
    py::array_t<float> obs = NewArray<float>({dim_});
    slot_.WriteObservation(obs.mutable_data());
    py::dict info = Info(StepReport{});
    info[GetInfoNames().k_seed] = used;
    return py::make_tuple(std::move(obs), std::move(info));
  }

  py::tuple Step(py::handle action) {
    float a[3];
    ReadVector(action, 3, "action", a);
    py::array_t<float> obs = NewArray<float>({dim_});
    const StepReport report = slot_.Step(a, obs.mutable_data());
    py::dict info = Info(report);
    if (report.terminated || report.truncated) {
      info[GetInfoNames().k_episode] = EpisodeDict(slot_.env().episode_info());
    }
    PyObject* tuple = PyTuple_New(5);
    if (!tuple) throw py::error_already_set();
    PyTuple_SET_ITEM(tuple, 0, obs.release().ptr());
    PyTuple_SET_ITEM(tuple, 1, PyFloat_FromDouble(report.reward));
    PyTuple_SET_ITEM(tuple, 2, py::bool_(report.terminated).release().ptr());
    PyTuple_SET_ITEM(tuple, 3, py::bool_(report.truncated).release().ptr());
    PyTuple_SET_ITEM(tuple, 4, info.release().ptr());
    return py::reinterpret_steal<py::tuple>(tuple);
  }

  const EnvSlot& slot() const { return slot_; }
  int observation_dim() const { return dim_; }

 private:
  py::dict Info(const StepReport& report) const {
    const InfoNames& n = GetInfoNames();
    const hybrid::UavNavEnv& env = slot_.env();
    py::dict info;
    PyObject* d = info.ptr();
    SetItem(d, n.k_outcome,
            n.outcome[static_cast<int>(env.episode_info().outcome)].inc_ref().ptr());
    SetItem(d, n.k_clearance, PyFloat_FromDouble(env.min_clearance()));
    SetItem(d, n.k_supervised, py::bool_(report.supervised).release().ptr());
    PyObject* maneuver =
        report.supervised ? n.maneuver[static_cast<int>(report.maneuver)].ptr() : Py_None;
    Py_INCREF(maneuver);
    SetItem(d, n.k_maneuver, maneuver);
    SetItem(d, n.k_trigger, n.trigger[static_cast<int>(report.trigger)].inc_ref().ptr());
    return info;
  }

  EnvSlot slot_;
  int dim_;
};

}  // namespace

void BindEnv(py::module_& m) {
  GetInfoNames();
  py::class_<Env>(m, "Env", "One UavNavEnv with Gymnasium's reset/step (use uavnav.UavNavEnv).")
      .def(py::init<const ScenarioPtr&, const EnvConfig&, const std::optional<SupervisorConfig>&>(),
           py::arg("scenario"), py::arg("config"), py::arg("supervisor") = py::none())
      .def("reset", &Env::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "Starts an episode: (observation, info). seed=S flies the C++ episode S; without a "
           "seed, the next of the env's own sequence (S+1, S+2, ...).")
      .def("step", &Env::Step, py::arg("action"),
           "(observation, reward, terminated, truncated, info) for an action of shape (3,).")
      .def_property_readonly("observation_dim", &Env::observation_dim)
      .def_property_readonly("has_supervisor",
                             [](const Env& e) { return e.slot().supervisor() != nullptr; })
      .def_property_readonly("goal", [](const Env& e) { return Vector3(e.slot().env().goal()); })
      .def(
          "state", [](const Env& e) { return StateDict(e.slot()); },
          "Time, steps, UAV position and velocity, goal distance, min clearance.")
      .def(
          "episode_info", [](const Env& e) { return EpisodeDict(e.slot().env().episode_info()); },
          "Statistics of the current (or just finished) episode.")
      .def(
          "reward_terms",
          [](const Env& e) { return RewardTermsDict(e.slot().env().last_reward_terms()); },
          "The last step's reward terms R1..R4 (progress, goal, obstacle, hover).")
      .def(
          "obstacle_positions",
          [](const Env& e) { return ObstaclePositions(e.slot().env().world()); },
          "Centres of the active obstacles now, shape (k, 3), metres.");
}

}  // namespace uavnav::python
