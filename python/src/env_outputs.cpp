#include "env_outputs.h"

#include <cstring>
#include <string>

#include "conversions.h"

namespace uavnav::python {
namespace {

// Stores `value` in an object array's entry (one reference of it).
void SetObject(PyObject** slot, PyObject* value) {
  if (*slot == value) return;  // a recycled array's entry, unchanged since the last call
  Py_INCREF(value);
  Py_XDECREF(*slot);  // NULL in a new object array
  *slot = value;
}

}  // namespace

const InfoNames& GetInfoNames() {
  static const InfoNames* names = [] {
    auto* n = new InfoNames;  // never freed: the handles live as long as the process
    for (int i = 0; i < 4; ++i) {
      n->outcome[i] = InternedString(hybrid::ToString(static_cast<hybrid::Outcome>(i)).c_str());
    }
    for (int i = 0; i < hybrid::kNumManeuvers; ++i) {
      n->maneuver[i] = InternedString(hybrid::ToString(static_cast<hybrid::Maneuver>(i)).c_str());
    }
    for (int i = 0; i < 5; ++i) {
      n->trigger[i] = InternedString(hybrid::ToString(static_cast<hybrid::Trigger>(i)).c_str());
    }
    n->object_dtype = py::dtype("O").release();
    n->k_outcome = InternedString("outcome");
    n->k_clearance = InternedString("clearance");
    n->k_supervised = InternedString("supervised");
    n->k_maneuver = InternedString("maneuver");
    n->k_trigger = InternedString("trigger");
    n->k_seed = InternedString("seed");
    n->k_episode = InternedString("episode");
    n->k_outcome_mask = InternedString("_outcome");
    n->k_clearance_mask = InternedString("_clearance");
    n->k_supervised_mask = InternedString("_supervised");
    n->k_maneuver_mask = InternedString("_maneuver");
    n->k_trigger_mask = InternedString("_trigger");
    n->k_seed_mask = InternedString("_seed");
    n->k_episode_mask = InternedString("_episode");
    return n;
  }();
  return *names;
}

void CheckResetOptions(py::handle options) {
  if (options.is_none()) return;
  if (!PyDict_Check(options.ptr())) throw py::value_error("options: expected None or a dict");
  if (PyDict_Size(options.ptr()) != 0) {
    throw py::value_error("options: UavNavEnv.reset takes no options, got " +
                          std::string(py::str(options)));
  }
}

py::array_t<double> Vector3(const Eigen::Vector3d& v) {
  py::array_t<double> out(3);
  std::memcpy(out.mutable_data(), v.data(), 3 * sizeof(double));
  return out;
}

py::array NewArray(PyObject* descr, int ndim, const Py_intptr_t* shape) {
  const auto& api = py::detail::npy_api::get();
  PyObject* array = api.PyArray_NewFromDescr_(api.PyArray_Type_, descr, ndim, shape, nullptr,
                                              nullptr, 0, nullptr);
  if (!array) throw py::error_already_set();
  return py::reinterpret_steal<py::array>(array);
}

py::array NewArray(PyObject* descr, std::initializer_list<Py_intptr_t> shape) {
  return NewArray(descr, static_cast<int>(shape.size()), shape.begin());
}

py::array ObjectArray(const std::vector<int8_t>& codes, const py::handle* names) {
  py::array out = NewArray(GetInfoNames().object_dtype.inc_ref().ptr(),
                           {static_cast<Py_intptr_t>(codes.size())});
  auto** data = static_cast<PyObject**>(out.mutable_data());
  for (size_t i = 0; i < codes.size(); ++i) {
    PyObject* value = codes[i] < 0 ? Py_None : names[codes[i]].ptr();
    Py_INCREF(value);
    Py_XDECREF(data[i]);
    data[i] = value;
  }
  return out;
}

StepOutputs::StepOutputs(int n, bool resets, RecycledOutputs& r)
    : rewards(r.rewards.NextAs<double>()),
      terminated(r.terminated.NextAs<bool>()),
      truncated(r.truncated.NextAs<bool>()),
      clearance(r.clearance.NextAs<double>()),
      supervised(r.supervised.NextAs<bool>()),
      all(r.all.NextAs<bool>()),
      outcome(r.outcome.Next()),
      maneuver(r.maneuver.Next()),
      trigger(r.trigger.Next()) {
  std::fill_n(all.mutable_data(), n, true);
  const InfoNames& names = GetInfoNames();
  PyObject* d = infos.ptr();
  SetItem(d, names.k_outcome, outcome.inc_ref().ptr());
  SetItem(d, names.k_outcome_mask, all.inc_ref().ptr());
  SetItem(d, names.k_clearance, clearance.inc_ref().ptr());
  SetItem(d, names.k_clearance_mask, all.inc_ref().ptr());
  SetItem(d, names.k_supervised, supervised.inc_ref().ptr());
  SetItem(d, names.k_supervised_mask, all.inc_ref().ptr());
  SetItem(d, names.k_maneuver, maneuver.inc_ref().ptr());
  SetItem(d, names.k_maneuver_mask, all.inc_ref().ptr());
  SetItem(d, names.k_trigger, trigger.inc_ref().ptr());
  SetItem(d, names.k_trigger_mask, all.inc_ref().ptr());
  if (resets) {
    seeds = r.seeds.NextAs<uint64_t>();
    seed_mask = r.seed_mask.NextAs<bool>();
    SetItem(d, names.k_seed, seeds->inc_ref().ptr());
    SetItem(d, names.k_seed_mask, seed_mask->inc_ref().ptr());
  }
}

bool StepOutputs::Fill(const std::vector<EnvResult>& results) {
  const InfoNames& names = GetInfoNames();
  auto** outcomes = static_cast<PyObject**>(outcome.mutable_data());
  auto** maneuvers = static_cast<PyObject**>(maneuver.mutable_data());
  auto** triggers = static_cast<PyObject**>(trigger.mutable_data());
  double* reward = rewards.mutable_data();
  bool* terminal = terminated.mutable_data();
  bool* truncation = truncated.mutable_data();
  double* distance = clearance.mutable_data();
  bool* flown = supervised.mutable_data();
  uint64_t* seed = seeds ? seeds->mutable_data() : nullptr;
  bool* reset = seed_mask ? seed_mask->mutable_data() : nullptr;
  bool any_ended = false;
  for (size_t i = 0; i < results.size(); ++i) {
    const EnvResult& r = results[i];
    reward[i] = r.reward;
    terminal[i] = r.terminated;
    truncation[i] = r.truncated;
    distance[i] = r.clearance;
    flown[i] = r.supervised;
    SetObject(&outcomes[i], names.outcome[r.outcome].ptr());
    SetObject(&maneuvers[i], r.maneuver < 0 ? Py_None : names.maneuver[r.maneuver].ptr());
    SetObject(&triggers[i], names.trigger[r.trigger].ptr());
    if (seed) {
      seed[i] = r.reset ? r.reset_seed : 0;
      reset[i] = r.reset;
    }
    any_ended |= r.ended;
  }
  return any_ended;
}

py::array_t<bool> StepOutputs::EndedMask(const std::vector<EnvResult>& results) {
  py::array_t<bool> out = NewArray<bool>({static_cast<Py_intptr_t>(results.size())});
  for (size_t i = 0; i < results.size(); ++i) out.mutable_data()[i] = results[i].ended;
  return out;
}

py::dict EpisodeInfos(const std::vector<hybrid::EpisodeInfo>& episodes) {
  const int n = static_cast<int>(episodes.size());
  py::array_t<double> ret = NewArray<double>({n}), length = NewArray<double>({n}),
                      time = NewArray<double>({n}), clearance = NewArray<double>({n}),
                      goal = NewArray<double>({n});
  py::array_t<int64_t> steps = NewArray<int64_t>({n}), interventions = NewArray<int64_t>({n}),
                       supervised = NewArray<int64_t>({n});
  py::array_t<uint64_t> seed = NewArray<uint64_t>({n});
  std::vector<int8_t> outcome(n);
  for (int i = 0; i < n; ++i) {
    const hybrid::EpisodeInfo& e = episodes[i];
    ret.mutable_data()[i] = e.episode_return;
    length.mutable_data()[i] = e.path_length_m;
    time.mutable_data()[i] = e.time_s;
    clearance.mutable_data()[i] = e.min_clearance_m;
    goal.mutable_data()[i] = e.final_goal_distance_m;
    steps.mutable_data()[i] = e.steps;
    interventions.mutable_data()[i] = e.supervisor_interventions;
    supervised.mutable_data()[i] = e.supervised_steps;
    seed.mutable_data()[i] = e.seed;
    outcome[i] = static_cast<int8_t>(e.outcome);
  }
  py::dict d;
  d["seed"] = seed;
  d["outcome"] = ObjectArray(outcome, GetInfoNames().outcome);
  d["steps"] = steps;
  d["return"] = ret;
  d["path_length"] = length;
  d["time"] = time;
  d["min_clearance"] = clearance;
  d["interventions"] = interventions;
  d["supervised_steps"] = supervised;
  d["final_goal_distance"] = goal;
  return d;
}

py::dict StateDict(const EnvSlot& slot) {
  const hybrid::UavNavEnv& env = slot.env();
  py::dict d;
  d["time"] = env.time();
  d["steps"] = env.steps();
  d["position"] = Vector3(env.position());
  d["velocity"] = Vector3(env.velocity());
  d["goal_distance"] = env.goal_distance();
  d["min_clearance"] = env.min_clearance();
  d["supervisor_active"] = slot.supervisor() ? slot.supervisor()->active() : false;
  return d;
}

py::dict RewardTermsDict(const hybrid::RewardTerms& t) {
  py::dict d;
  d["progress"] = t.progress;
  d["goal"] = t.goal;
  d["obstacle"] = t.obstacle;
  d["hover"] = t.hover;
  return d;
}

}  // namespace uavnav::python
