#pragma once
/** @file Argument checks and conversions shared by the bindings (the GIL must be held). */

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <exception>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>

namespace uavnav::geometry {
class World;
}

namespace uavnav::hybrid {
struct EpisodeInfo;
}

namespace uavnav::python {

namespace py = pybind11;

/** Raises FileNotFoundError with `message` (a C++ exception pybind11 turns into it). */
[[noreturn]] void ThrowFileNotFound(const std::string& message);

/**
 * Call inside a catch block for `error`: raises FileNotFoundError with its message when one of
 * `paths` (the non-empty ones) does not exist, and returns otherwise.
 */
void ThrowIfAnyMissing(std::initializer_list<std::string> paths, const std::exception& error);

/**
 * Runs `load` (a library call that reads `path`) and turns its exceptions into Python ones with
 * the library's one-line message: FileNotFoundError when `path` does not exist, ValueError for
 * any other bad input (config errors, corrupt or mismatched checkpoints).
 */
template <typename Load>
auto LoadingFile(const std::string& path, Load&& load) -> decltype(load()) {
  try {
    return load();
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::exception& e) {
    ThrowIfAnyMissing({path}, e);
    throw py::value_error(e.what());
  }
}

/**
 * Checks that `object` is a real-valued array-like (float, int; not bool, complex, str, object)
 * and returns it as a C-contiguous float32 array; `what` names the argument in errors.
 * @throws py::value_error naming `what` and the dtype.
 */
py::array_t<float, py::array::c_style> AsFloat32Array(py::handle object, const char* what);
/** The same as AsFloat32Array in double precision. */
py::array_t<double, py::array::c_style> AsFloat64Array(py::handle object, const char* what);

/** "(2, 3)": the shape of `array` as Python prints it. */
std::string ShapeText(const py::array& array);

/**
 * Reads one action of `size` entries from a 1-D array-like into `out` (float32 as the env's
 * Action). Fast path for float32/float64 NumPy vectors; other real dtypes are converted.
 * @throws py::value_error for a wrong shape or dtype.
 */
void ReadVector(py::handle object, int size, const char* what, float* out);

/**
 * A seed argument: None, or an int (or NumPy integer) in [0, 2**64).
 * @throws py::value_error naming `what` otherwise.
 */
std::optional<uint64_t> ToSeed(py::handle object, const char* what);

/** A Python str kept alive for the process (interned; never released, safe at exit). */
py::handle InternedString(const char* text);

/** The centres of the world's active obstacles at its time, shape (k, 3), metres. */
py::array_t<double> ObstaclePositions(const geometry::World& world);

/** The episode statistics of DESIGN §3 (hybrid::EpisodeInfo) as a dict. */
py::dict EpisodeDict(const hybrid::EpisodeInfo& info);

}  // namespace uavnav::python
