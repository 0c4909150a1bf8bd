#pragma once
/**
 * @file What the env classes hand to Python, made with the GIL held and few allocations: the
 * interned strings of the info dicts, new and recycled NumPy arrays, the batched outputs of a
 * VectorEnv call (its per-env results, arrays and info dict), and one env's state as dicts.
 */

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <utility>
#include <vector>

#include "env_slot.h"

namespace uavnav::python {

namespace py = pybind11;

/** Python strings used in every info dict, created once. */
struct InfoNames {
  py::handle outcome[4];
  py::handle maneuver[hybrid::kNumManeuvers];
  py::handle trigger[5];
  py::handle object_dtype;  // NumPy's dtype("O")
  py::handle k_outcome, k_clearance, k_supervised, k_maneuver, k_trigger, k_seed, k_episode;
  // Gymnasium's vector-info masks: "_outcome", ...
  py::handle k_outcome_mask, k_clearance_mask, k_supervised_mask, k_maneuver_mask, k_trigger_mask,
      k_seed_mask, k_episode_mask;
};

/** The process's InfoNames, made at the first call (and never freed). */
const InfoNames& GetInfoNames();

/**
 * Gymnasium passes options=None; this env has no reset options.
 * @throws py::value_error for anything but None or an empty dict.
 */
void CheckResetOptions(py::handle options);

/** `v` as a new float64 array of shape (3,). */
py::array_t<double> Vector3(const Eigen::Vector3d& v);

/**
 * A new C-contiguous array of `shape` for the arrays a step returns (entries uninitialised;
 * NULL, read as None, for objects), made with NumPy's C API directly: pybind11's array_t
 * constructor first builds its shape and strides on the heap, which showed in a VectorEnv
 * step's time with the GIL held. `descr` is stolen.
 */
py::array NewArray(PyObject* descr, int ndim, const Py_intptr_t* shape);

/** NewArray of a shape given as a list. */
py::array NewArray(PyObject* descr, std::initializer_list<Py_intptr_t> shape);

/** NewArray of T's dtype. */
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
    constexpr int kFlags =
        py::detail::npy_api::NPY_ARRAY_C_CONTIGUOUS_ | py::detail::npy_api::NPY_ARRAY_OWNDATA_ |
        py::detail::npy_api::NPY_ARRAY_ALIGNED_ | py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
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
inline void SetItem(PyObject* dict, py::handle key, PyObject* new_reference) {
  if (!new_reference || PyDict_SetItem(dict, key.ptr(), new_reference) != 0) {
    Py_XDECREF(new_reference);
    throw py::error_already_set();
  }
  Py_DECREF(new_reference);
}

/** An object array of interned strings, names[codes[i]] (None where the code is < 0). */
py::array ObjectArray(const std::vector<int8_t>& codes, const py::handle* names);

/**
 * What env i of a VectorEnv's reset or step produced besides its observation, written by the
 * thread that ran it and read with the GIL afterwards: the calling thread then reads these
 * records, not every env's state (the info entries used to be read from the envs after the
 * step, which pulled the other core's envs across at every step). 32 bytes per env, so
 * neighbouring envs share a cache line only across a block boundary.
 */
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

/** The arrays a VectorEnv's reset or step hands out, recycled from call to call (RecycledArray). */
struct RecycledOutputs {
  RecycledOutputs(int n, int dim)
      : obs(py::dtype::of<float>(), {n, dim}),
        rewards(py::dtype::of<double>(), {n}),
        terminated(py::dtype::of<bool>(), {n}),
        truncated(py::dtype::of<bool>(), {n}),
        clearance(py::dtype::of<double>(), {n}),
        supervised(py::dtype::of<bool>(), {n}),
        all(py::dtype::of<bool>(), {n}),
        outcome(py::reinterpret_borrow<py::dtype>(GetInfoNames().object_dtype), {n}),
        maneuver(py::reinterpret_borrow<py::dtype>(GetInfoNames().object_dtype), {n}),
        trigger(py::reinterpret_borrow<py::dtype>(GetInfoNames().object_dtype), {n}),
        seeds(py::dtype::of<uint64_t>(), {n}),
        seed_mask(py::dtype::of<bool>(), {n}) {}
  RecycledArray obs, rewards, terminated, truncated, clearance, supervised, all, outcome, maneuver,
      trigger, seeds, seed_mask;
};

/**
 * The arrays (recycled) and the info dict a VectorEnv's reset or step returns: taken (with the GIL)
 * while the other workers already step, so that a step's Python objects cost the calling
 * thread's share of the envs rather than time with every other core idle; filled from the
 * results afterwards.
 * Gymnasium's vector info: a batched array per key plus a "_key" mask (`all` for the keys
 * every env reports; "seed" and "_seed" for the envs this call reset).
 */
struct StepOutputs {
  StepOutputs(int n, bool resets, RecycledOutputs& r);

  /** With the GIL (the object arrays take references). Returns whether an env ended. */
  bool Fill(const std::vector<EnvResult>& results);

  /** info["_episode"]: which envs ended this step. */
  static py::array_t<bool> EndedMask(const std::vector<EnvResult>& results);

  py::array_t<double> rewards;
  py::array_t<bool> terminated, truncated;
  py::array_t<double> clearance;
  py::array_t<bool> supervised, all;
  py::array outcome, maneuver, trigger;        // of interned strings (maneuver: None unsupervised)
  std::optional<py::array_t<uint64_t>> seeds;  // only when the call resets an env
  std::optional<py::array_t<bool>> seed_mask;
  py::dict infos;
};

/**
 * info["episode"] of a VectorEnv: each statistic batched, from `episodes`, env i's last ended
 * episode (the entries of envs that did not end this step hold their last ended episode, or
 * zeros: "_episode" says which are real).
 */
py::dict EpisodeInfos(const std::vector<hybrid::EpisodeInfo>& episodes);

/** Read-only views of one env's state, shared by Env and VectorEnv.state(i). */
py::dict StateDict(const EnvSlot& slot);

/** The reward terms R1..R4 of a step. */
py::dict RewardTermsDict(const hybrid::RewardTerms& t);

}  // namespace uavnav::python
