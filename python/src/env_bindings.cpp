// _uavnav.Env and _uavnav.VectorEnv: UavNavEnv with Gymnasium's reset/step, one or n at a time.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.h"
#include "conversions.h"
#include "env_slot.h"
#include "worker_pool.h"

namespace uavnav::python {
namespace {

using hybrid::EnvConfig;
using hybrid::SupervisorConfig;
using ScenarioPtr = std::shared_ptr<geometry::Scenario>;

/** Python strings used in every info dict, created once. */
struct Names {
  py::handle outcome[4];
  py::handle maneuver[hybrid::kNumManeuvers];
  py::handle trigger[5];
  py::handle object_dtype;  // NumPy's dtype("O")
  py::handle k_outcome, k_clearance, k_supervised, k_maneuver, k_trigger, k_seed, k_episode;
  // Gymnasium's vector-info masks: "_outcome", ...
  py::handle k_outcome_mask, k_clearance_mask, k_supervised_mask, k_maneuver_mask, k_trigger_mask,
      k_seed_mask, k_episode_mask;
};

const Names& GetNames() {
  static const Names* names = [] {
    auto* n = new Names;  // never freed: the handles live as long as the process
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

/** Gymnasium passes options=None; this env has no reset options. */
void CheckOptions(py::handle options) {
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

/**
 * A new C-contiguous array of `shape` for the arrays a step returns (entries uninitialised;
 * NULL, read as None, for objects), made with NumPy's C API directly: pybind11's array_t
 * constructor first builds its shape and strides on the heap, which showed in a VectorEnv
 * step's time with the GIL held. `descr` is stolen.
 */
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

template <typename T>
py::array_t<T> NewArray(std::initializer_list<Py_intptr_t> shape) {
  return py::reinterpret_steal<py::array_t<T>>(
      NewArray(py::dtype::of<T>().release().ptr(), shape).release());
}

/**
 * An output array handed out at every call, recycled: when nothing but its owner holds the last
 * call's any more (the caller dropped it) and it is still the array it was made as (a caller may
 * reshape, retype or freeze an array in place), Next() hands out that array again instead of
 * freeing it and making a new one; otherwise a new array. An array anybody else can still see
 * is never reused. Contents are stale: the caller overwrites every entry. With the GIL.
 */
class RecycledArray {
 public:
  RecycledArray(py::dtype dtype, std::vector<Py_intptr_t> shape)
      : dtype_(std::move(dtype)), shape_(std::move(shape)) {}

  /** A new reference to an array of the shape and dtype. */
  py::array Next() {
    if (!kept_ || !Reusable()) {
      kept_ = NewArray(dtype_.inc_ref().ptr(), static_cast<int>(shape_.size()), shape_.data());
    }
    return kept_;  // a copy: one more reference
  }

  /** Next() as the array_t it is (no conversion: the dtype is T's). */
  template <typename T>
  py::array_t<T> NextAs() {
    return py::reinterpret_steal<py::array_t<T>>(Next().release());
  }

 private:
  bool Reusable() const {
    constexpr int kFlags = py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ |
                           py::detail::npy_api::NPY_ARRAY_OWNDATA_ |
                           py::detail::npy_api::NPY_ARRAY_ALIGNED_ |
                           py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    const auto* a = py::detail::array_proxy(kept_.ptr());
    if (Py_REFCNT(kept_.ptr()) != 1 || a->descr != dtype_.ptr() || (a->flags & kFlags) != kFlags ||
        a->nd != static_cast<int>(shape_.size())) {
      return false;
    }
    return std::equal(shape_.begin(), shape_.end(), a->dimensions);
  }

  py::dtype dtype_;
  std::vector<Py_intptr_t> shape_;
  py::array kept_;
};

/** A dict item without the refcount churn of py::dict::operator[] (keys are interned). */
void SetItem(PyObject* dict, py::handle key, PyObject* new_reference) {
  if (!new_reference || PyDict_SetItem(dict, key.ptr(), new_reference) != 0) {
    Py_XDECREF(new_reference);
    throw py::error_already_set();
  }
  Py_DECREF(new_reference);
}

/** One env. */
class Env {
 public:
  Env(const ScenarioPtr& scenario, const EnvConfig& config,
      const std::optional<SupervisorConfig>& supervisor)
      : slot_(scenario, config, supervisor, 1), dim_(slot_.env().observation_dim()) {}

  py::tuple Reset(py::handle seed, py::handle options) {
    const std::optional<uint64_t> s = ToSeed(seed, "seed");
    CheckOptions(options);
    const uint64_t used = slot_.Reset(s);
    py::array_t<float> obs = NewArray<float>({dim_});
    slot_.WriteObservation(obs.mutable_data());
    py::dict info = Info(StepReport{});
    info[GetNames().k_seed] = used;
    return py::make_tuple(std::move(obs), std::move(info));
  }

  py::tuple Step(py::handle action) {
    float a[3];
    ReadVector(action, 3, "action", a);
    py::array_t<float> obs = NewArray<float>({dim_});
    const StepReport report = slot_.Step(a, obs.mutable_data());
    py::dict info = Info(report);
    if (report.terminated || report.truncated) {
      info[GetNames().k_episode] = EpisodeDict(slot_.env().episode_info());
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
    const Names& n = GetNames();
    const hybrid::UavNavEnv& env = slot_.env();
    py::dict info;
    PyObject* d = info.ptr();
    SetItem(d, n.k_outcome, n.outcome[static_cast<int>(env.episode_info().outcome)].inc_ref().ptr());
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

/** An object array of interned strings (None where `code` < 0). */
py::array ObjectArray(const std::vector<int8_t>& codes, const py::handle* names) {
  py::array out =
      NewArray(GetNames().object_dtype.inc_ref().ptr(), {static_cast<Py_intptr_t>(codes.size())});
  auto** data = static_cast<PyObject**>(out.mutable_data());
  for (size_t i = 0; i < codes.size(); ++i) {
    PyObject* value = codes[i] < 0 ? Py_None : names[codes[i]].ptr();
    Py_INCREF(value);
    Py_XDECREF(data[i]);
    data[i] = value;
  }
  return out;
}

/**
 * n envs stepped on worker threads with the GIL released, Gymnasium's vector API and its
 * "next-step" autoreset (Gymnasium 1.x's default): the step on which env i ends returns its
 * final observation with terminated/truncated set; the next step() ignores actions[i], resets
 * env i and returns its first observation with reward 0, terminated = truncated = False.
 */
class VectorEnv {
 public:
  VectorEnv(int n, const ScenarioPtr& scenario, const EnvConfig& config,
            const std::optional<SupervisorConfig>& supervisor, int threads)
      : pool_(CheckedThreads(n, threads)) {
    if (n < 1 || n > static_cast<int>(Block::kMaxEnvs)) {
      throw py::value_error("num_envs: must be in [1, " + std::to_string(Block::kMaxEnvs) +
                            "], got " + std::to_string(n));
    }
    for (int i = 0; i < n; ++i) {
      slots_.push_back(std::make_unique<EnvSlot>(scenario, config, supervisor, n));
    }
    dim_ = slots_[0]->env().observation_dim();
    recycled_ = std::make_unique<Recycled>(n, dim_);
    results_.resize(n);
    episodes_.resize(n);
    errors_.resize(n);
    supervised_ = supervisor.has_value();
  }

  int num_envs() const { return static_cast<int>(slots_.size()); }
  int threads() const { return pool_.threads(); }
  int observation_dim() const { return dim_; }
  const EnvSlot& slot(int i) const {
    if (i < 0 || i >= num_envs()) throw py::index_error("env index out of range");
    return *slots_[i];
  }

  py::tuple Reset(py::handle seed, py::handle options) {
    const std::unique_lock<std::mutex> busy = Claim();
    CheckOptions(options);
    const int n = num_envs();
    std::vector<std::optional<uint64_t>> seeds(n);
    // A list, tuple or array of seeds (NumPy arrays have __index__ too, so test that second).
    if (!seed.is_none() && PySequence_Check(seed.ptr()) && !PyUnicode_Check(seed.ptr()) &&
        !PyLong_Check(seed.ptr())) {
      py::sequence list = py::reinterpret_borrow<py::sequence>(seed);
      if (static_cast<int>(list.size()) != n) {
        throw py::value_error("seed: expected " + std::to_string(n) + " seeds, got " +
                              std::to_string(list.size()));
      }
      for (int i = 0; i < n; ++i) seeds[i] = ToSeed(list[i], "seed[i]");
    } else if (const std::optional<uint64_t> s = ToSeed(seed, "seed")) {
      // Gymnasium's convention for one int: env i gets seed + i.
      for (int i = 0; i < n; ++i) seeds[i] = *s + static_cast<uint64_t>(i);
    }
    py::array_t<float> obs = recycled_->obs.NextAs<float>();
    float* obs_data = obs.mutable_data();
    std::optional<Outputs> out;
    RunEach([&] { out.emplace(n, /*resets=*/true, *recycled_); },
            [&](int i) {
              EnvResult& r = results_[i];
              r = EnvResult{};
              r.reset_seed = slots_[i]->Reset(seeds[i]);
              r.reset = true;
              slots_[i]->WriteObservation(obs_data + static_cast<size_t>(i) * dim_);
              Record(i, StepReport{});
            });
    out->Fill(results_);
    return py::make_tuple(std::move(obs), std::move(out->infos));
  }

  py::tuple Step(py::handle actions_object) {
    const std::unique_lock<std::mutex> busy = Claim();
    const int n = num_envs();
    if (!slots_[0]->was_reset()) throw std::logic_error("VectorEnv.step: call reset() first");
    const py::array_t<float, py::array::c_style> actions = AsFloat32Array(actions_object, "actions");
    if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != 3) {
      throw py::value_error("actions: expected shape (" + std::to_string(n) + ", 3), got " +
                            ShapeText(actions));
    }
    const float* a = actions.data();
    bool any_reset = false;  // an env that ended last step resets in this one
    for (int i = 0; i < n; ++i) {
      if (results_[i].ended) {
        any_reset = true;  // and its action is ignored
      } else if (!supervised_ && !(std::isfinite(a[3 * i]) && std::isfinite(a[3 * i + 1]) &&
                                   std::isfinite(a[3 * i + 2]))) {
        throw py::value_error("actions[" + std::to_string(i) +
                              "]: UavNavEnv::Step: action has a non-finite entry");
      }
    }
    py::array_t<float> obs = recycled_->obs.NextAs<float>();
    float* obs_data = obs.mutable_data();
    std::optional<Outputs> out;
    RunEach([&] { out.emplace(n, any_reset, *recycled_); },
            [&](int i) {
              float* o = obs_data + static_cast<size_t>(i) * dim_;
              EnvResult& r = results_[i];
              StepReport report;
              r.reset = r.ended;
              if (r.reset) {
                r.reset_seed = slots_[i]->Reset(std::nullopt);
                slots_[i]->WriteObservation(o);
              } else {
                report = slots_[i]->Step(a + 3 * i, o);
              }
              Record(i, report);
            });
    if (out->Fill(results_)) {  // an env ended
      const Names& names = GetNames();
      SetItem(out->infos.ptr(), names.k_episode, EpisodeInfos().release().ptr());
      SetItem(out->infos.ptr(), names.k_episode_mask, out->EndedMask(results_).release().ptr());
    }
    PyObject* tuple = PyTuple_New(5);
    if (!tuple) throw py::error_already_set();
    PyTuple_SET_ITEM(tuple, 0, obs.release().ptr());
    PyTuple_SET_ITEM(tuple, 1, out->rewards.release().ptr());
    PyTuple_SET_ITEM(tuple, 2, out->terminated.release().ptr());
    PyTuple_SET_ITEM(tuple, 3, out->truncated.release().ptr());
    PyTuple_SET_ITEM(tuple, 4, out->infos.release().ptr());
    return py::reinterpret_steal<py::tuple>(tuple);
  }

 private:
  // What env i's reset or step produced besides its observation, written by the thread that
  // ran it and read with the GIL afterwards: the calling thread then reads these records, not
  // every env's state (the info entries used to be read from the envs after the step, which
  // pulled the other core's envs across at every step). 32 bytes per env, so neighbouring envs
  // share a cache line only across a block boundary.
  struct alignas(32) EnvResult {
    double reward = 0.0;
    double clearance = 0.0;   // the env's min clearance now, metres
    uint64_t reset_seed = 0;  // the seed of the reset this call did
    int8_t outcome = 0;       // hybrid::Outcome
    int8_t maneuver = -1;     // hybrid::Maneuver flown, −1 when not supervised
    int8_t trigger = 0;       // hybrid::Trigger
    bool terminated = false;
    bool truncated = false;
    bool supervised = false;
    bool reset = false;  // this call reset the env (Reset, or the next-step autoreset)
    bool ended = false;  // terminated or truncated: the next step resets the env
  };

  // The arrays a reset or step hands out, recycled from call to call (see RecycledArray).
  struct Recycled {
    Recycled(int n, int dim)
        : obs(py::dtype::of<float>(), {n, dim}),
          rewards(py::dtype::of<double>(), {n}),
          terminated(py::dtype::of<bool>(), {n}),
          truncated(py::dtype::of<bool>(), {n}),
          clearance(py::dtype::of<double>(), {n}),
          supervised(py::dtype::of<bool>(), {n}),
          all(py::dtype::of<bool>(), {n}),
          outcome(py::reinterpret_borrow<py::dtype>(GetNames().object_dtype), {n}),
          maneuver(py::reinterpret_borrow<py::dtype>(GetNames().object_dtype), {n}),
          trigger(py::reinterpret_borrow<py::dtype>(GetNames().object_dtype), {n}),
          seeds(py::dtype::of<uint64_t>(), {n}),
          seed_mask(py::dtype::of<bool>(), {n}) {}
    RecycledArray obs, rewards, terminated, truncated, clearance, supervised, all, outcome,
        maneuver, trigger, seeds, seed_mask;
  };

  /**
   * The arrays (recycled) and the info dict a reset or step returns: taken (with the GIL)
   * while the other workers already step, so that a step's Python objects cost the calling
   * thread's share of the envs rather than time with every other core idle; filled from the
   * results afterwards.
   * Gymnasium's vector info: a batched array per key plus a "_key" mask (`all` for the keys
   * every env reports; "seed" and "_seed" for the envs this call reset).
   */
  struct Outputs {
    Outputs(int n, bool resets, Recycled& r)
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
      const Names& names = GetNames();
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

    // With the GIL (the object arrays take references). Returns whether an env ended.
    bool Fill(const std::vector<EnvResult>& results) {
      const Names& names = GetNames();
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

    // info["_episode"]: which envs ended this step.
    static py::array_t<bool> EndedMask(const std::vector<EnvResult>& results) {
      py::array_t<bool> out = NewArray<bool>({static_cast<Py_intptr_t>(results.size())});
      for (size_t i = 0; i < results.size(); ++i) out.mutable_data()[i] = results[i].ended;
      return out;
    }

    static void SetObject(PyObject** slot, PyObject* value) {
      if (*slot == value) return;  // a recycled array's entry, unchanged since the last call
      Py_INCREF(value);
      Py_XDECREF(*slot);  // NULL in a new object array
      *slot = value;
    }

    py::array_t<double> rewards;
    py::array_t<bool> terminated, truncated;
    py::array_t<double> clearance;
    py::array_t<bool> supervised, all;
    py::array outcome, maneuver, trigger;  // of interned strings (maneuver: None unsupervised)
    std::optional<py::array_t<uint64_t>> seeds;  // only when the call resets an env
    std::optional<py::array_t<bool>> seed_mask;
    py::dict infos;
  };

  // The envs step with the GIL released: a second Python thread calling reset/step meanwhile
  // is refused rather than allowed to race.
  std::unique_lock<std::mutex> Claim() {
    std::unique_lock<std::mutex> lock(busy_, std::try_to_lock);
    if (!lock.owns_lock()) {
      throw std::runtime_error("VectorEnv: reset/step called from another thread while it runs");
    }
    return lock;
  }

  static int CheckedThreads(int n, int threads) {
    if (threads < 1) throw py::value_error("threads: must be >= 1, got " + std::to_string(threads));
    return std::max(1, std::min(n, threads));
  }

  // Called with the GIL held: runs first() on this thread (with the GIL: it makes the Python
  // outputs) while the other workers already step, then fn(i) for every env on the pool's
  // threads with the GIL released; rethrows the first exception. The envs are cut into one
  // contiguous block per worker; a worker empties its own block from the front, then takes
  // what is left of the others' from their back (a worker the scheduler has not run yet never
  // holds up a step, and this thread's time in first() is made up by the others). So env i
  // stays on one core step after step and its state in that core's cache: sharing out one env
  // at a time from a single counter moved every env between the cores at each step, and two
  // threads were slower than one; taking from the front of another's block too interleaved the
  // two workers there (a few % fewer steps/s). If first() throws (MemoryError), the envs the
  // other workers took have stepped.
  template <typename First, typename Fn>
  void RunEach(First&& first, Fn&& fn) {
    const int n = num_envs();
    const int blocks = pool_.threads();
    Block* block = blocks_.get();
    if (++calls_ == 0) ++calls_;  // 0 is no call's: a new Block's word
    const uint32_t call = calls_;
    auto begin = [&](int b) { return static_cast<uint32_t>(static_cast<int64_t>(n) * b / blocks); };
    std::atomic<bool> failed{false};
    std::optional<py::gil_scoped_release> released;  // this thread's, until the pool is done
    pool_.Run([&](int worker) {
      if (worker == 0) {
        first();
        released.emplace();
      }
      for (int k = 0; k < blocks; ++k) {
        const int b = (worker + k) % blocks;
        for (int i; (i = block[b].Take(call, begin(b), begin(b + 1), /*front=*/k == 0)) >= 0;) {
          try {
            fn(i);
          } catch (...) {
            errors_[i] = std::current_exception();
            failed = true;
          }
        }
      }
    });
    released.reset();
    if (!failed) return;
    for (std::exception_ptr& e : errors_) {
      if (e) {
        const std::exception_ptr first_error = e;
        std::fill(errors_.begin(), errors_.end(), nullptr);
        std::rethrow_exception(first_error);
      }
    }
  }

  // Env i's result after a step (or a reset, with an empty report); no Python calls.
  void Record(int i, const StepReport& report) {
    const hybrid::UavNavEnv& env = slots_[i]->env();
    EnvResult& r = results_[i];
    r.reward = report.reward;
    r.terminated = report.terminated;
    r.truncated = report.truncated;
    r.ended = report.terminated || report.truncated;
    r.supervised = report.supervised;
    r.maneuver = report.supervised ? static_cast<int8_t>(report.maneuver) : -1;
    r.trigger = static_cast<int8_t>(report.trigger);
    r.outcome = static_cast<int8_t>(env.episode_info().outcome);
    r.clearance = env.min_clearance();
    if (r.ended) episodes_[i] = env.episode_info();
  }

  // info["episode"]: each statistic batched, from episodes_ (the entries of envs that did not
  // end this step hold their last ended episode, or zeros: "_episode" says which are real).
  py::dict EpisodeInfos() const {
    const int n = num_envs();
    py::array_t<double> ret = NewArray<double>({n}), length = NewArray<double>({n}),
                        time = NewArray<double>({n}), clearance = NewArray<double>({n}),
                        goal = NewArray<double>({n});
    py::array_t<int64_t> steps = NewArray<int64_t>({n}), interventions = NewArray<int64_t>({n}),
                         supervised = NewArray<int64_t>({n});
    py::array_t<uint64_t> seed = NewArray<uint64_t>({n});
    std::vector<int8_t> outcome(n);
    for (int i = 0; i < n; ++i) {
      const hybrid::EpisodeInfo& e = episodes_[i];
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
    d["outcome"] = ObjectArray(outcome, GetNames().outcome);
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

  // One worker's block of envs in RunEach: what is left of it in this call, [first, last), and
  // the call's number in one atomic word, so that its worker (from the front) and the others
  // (from the back) take each env once. The first Take of a call, by whichever thread, starts the
  // block over: the calling thread no longer writes every block before a call (the other
  // worker's block sat in the other core's cache, and writing it cost a transfer each way). Every
  // call takes every env, so a block's word is never left from 2^32 calls before. A cache line
  // each.
  class alignas(64) Block {
   public:
    static constexpr uint32_t kMaxEnvs = 0xFFFF;

    // The next env of call `call`'s block [begin, end) from the front (or the back); −1 when the
    // block is empty.
    int Take(uint32_t call, uint32_t begin, uint32_t end, bool front) {
      uint64_t word = word_.load();
      for (;;) {
        uint32_t first = begin, last = end;
        if (static_cast<uint32_t>(word >> 32) == call) {
          first = static_cast<uint32_t>(word >> 16) & kMaxEnvs;
          last = static_cast<uint32_t>(word) & kMaxEnvs;
        }
        if (first >= last) return -1;
        const uint32_t taken = front ? first : last - 1;
        const uint64_t rest = uint64_t{call} << 32 | uint64_t{front ? first + 1 : first} << 16 |
                              (front ? last : last - 1);
        if (word_.compare_exchange_weak(word, rest)) return static_cast<int>(taken);
      }
    }

   private:
    std::atomic<uint64_t> word_{0};  // call << 32 | first << 16 | last
  };

  WorkerPool pool_;
  std::unique_ptr<Block[]> blocks_ = std::make_unique<Block[]>(pool_.threads());
  uint32_t calls_ = 0;  // RunEach calls so far (wraps)
  std::mutex busy_;
  std::vector<std::unique_ptr<EnvSlot>> slots_;
  int dim_ = 0;
  bool supervised_ = false;
  std::unique_ptr<Recycled> recycled_;      // made with the GIL in the constructor
  std::vector<EnvResult> results_;          // env i's by the thread that ran it, read with the GIL
  std::vector<hybrid::EpisodeInfo> episodes_;  // env i's last ended episode, by its thread
  std::vector<std::exception_ptr> errors_;  // what env i's call threw in this RunEach
};

/** Read-only views of one env's state, shared by Env and VectorEnv.env_state(i). */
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

}  // namespace

void BindEnvs(py::module_& m) {
  GetNames();
  py::class_<Env>(m, "Env", "One UavNavEnv with Gymnasium's reset/step (use uavnav.UavNavEnv).")
      .def(py::init<const ScenarioPtr&, const EnvConfig&, const std::optional<SupervisorConfig>&>(),
           py::arg("scenario"), py::arg("config"), py::arg("supervisor") = py::none())
      .def("reset", &Env::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none(),
           "Starts an episode: (observation, info). seed=S flies the C++ episode S; without a "
           "seed, the next of the env's own sequence (S+1, S+2, ...).")
      .def("step", &Env::Step, py::arg("action"),
           "(observation, reward, terminated, truncated, info) for an action of shape (3,).")
      .def_property_readonly("observation_dim", &Env::observation_dim)
      .def_property_readonly("has_supervisor", [](const Env& e) { return e.slot().supervisor() != nullptr; })
      .def_property_readonly("goal", [](const Env& e) { return Vector3(e.slot().env().goal()); })
      .def("state", [](const Env& e) { return StateDict(e.slot()); },
           "Time, steps, UAV position and velocity, goal distance, min clearance.")
      .def("episode_info", [](const Env& e) { return EpisodeDict(e.slot().env().episode_info()); },
           "Statistics of the current (or just finished) episode.")
      .def("reward_terms", [](const Env& e) { return RewardTermsDict(e.slot().env().last_reward_terms()); },
           "The last step's reward terms R1..R4 (progress, goal, obstacle, hover).")
      .def("obstacle_positions",
           [](const Env& e) {
             const geometry::World& world = e.slot().env().world();
             const std::vector<int>& active = world.active();
             py::array_t<double> out({static_cast<py::ssize_t>(active.size()), py::ssize_t{3}});
             for (size_t k = 0; k < active.size(); ++k) {
               const Eigen::Vector3d p = world.ObstaclePosition(active[k]);
               for (int j = 0; j < 3; ++j) out.mutable_at(k, j) = p[j];
             }
             return out;
           },
           "Centres of the active obstacles now, shape (k, 3), metres.");

  py::class_<VectorEnv>(m, "VectorEnv", "n UavNavEnvs stepped on worker threads (use uavnav.VectorEnv).")
      .def(py::init<int, const ScenarioPtr&, const EnvConfig&, const std::optional<SupervisorConfig>&, int>(),
           py::arg("num_envs"), py::arg("scenario"), py::arg("config"),
           py::arg("supervisor") = py::none(), py::arg("threads") = 2)
      .def("reset", &VectorEnv::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &VectorEnv::Step, py::arg("actions"))
      .def_property_readonly("num_envs", &VectorEnv::num_envs)
      .def_property_readonly("threads", &VectorEnv::threads)
      .def_property_readonly("observation_dim", &VectorEnv::observation_dim)
      .def("state", [](const VectorEnv& v, int i) { return StateDict(v.slot(i)); }, py::arg("index"))
      .def("episode_info", [](const VectorEnv& v, int i) { return EpisodeDict(v.slot(i).env().episode_info()); },
           py::arg("index"));
}

}  // namespace uavnav::python
