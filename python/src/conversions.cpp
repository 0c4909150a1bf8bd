#include "conversions.h"

#include <cstring>
#include <filesystem>

#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/episode_info.h"

namespace uavnav::python {

void ThrowFileNotFound(const std::string& message) {
  PyErr_SetString(PyExc_FileNotFoundError, message.c_str());
  throw py::error_already_set();
}

void ThrowIfAnyMissing(std::initializer_list<std::string> paths, const std::exception& error) {
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!path.empty() && !std::filesystem::exists(path, ec)) ThrowFileNotFound(error.what());
  }
}

std::string ShapeText(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) {
    text += std::to_string(array.shape(i));
    if (array.ndim() == 1 || i + 1 < array.ndim()) text += array.ndim() == 1 ? "," : ", ";
  }
  return text + ")";
}

py::array RealArray(py::handle object, const char* what) {
  py::array array = py::array::ensure(object);
  if (!array) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected a real-valued array, got " +
                          std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  }
  const char kind = array.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u') {
    throw py::value_error(std::string(what) +
                          ": expected a real-valued (float or int) array, got dtype " +
                          std::string(py::str(array.dtype())));
  }
  return array;
}

py::array_t<float, py::array::c_style> AsFloat32Array(py::handle object, const char* what) {
  // Fast path: already a C-contiguous float32 array (what a policy hands a VectorEnv at every
  // step), without NumPy's conversion machinery.
  if (py::array_t<float, py::array::c_style>::check_(object)) {
    return py::reinterpret_borrow<py::array_t<float, py::array::c_style>>(object);
  }
  return py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(
      RealArray(object, what));
}

py::array_t<double, py::array::c_style> AsFloat64Array(py::handle object, const char* what) {
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      RealArray(object, what));
}

void ReadVector(py::handle object, int size, const char* what, float* out) {
  // Fast path: a 1-D float32 or float64 NumPy array (what agents produce).
  if (py::isinstance<py::array>(object)) {
    auto array = py::reinterpret_borrow<py::array>(object);
    if (array.ndim() == 1 && array.shape(0) == size) {
      const py::ssize_t stride = array.strides(0);
      const char* data = static_cast<const char*>(array.data());
      if (array.dtype().is(py::dtype::of<float>())) {
        for (int i = 0; i < size; ++i) std::memcpy(out + i, data + i * stride, sizeof(float));
        return;
      }
      if (array.dtype().is(py::dtype::of<double>())) {
        for (int i = 0; i < size; ++i) {
          double x;
          std::memcpy(&x, data + i * stride, sizeof(double));
          out[i] = static_cast<float>(x);
        }
        return;
      }
    }
  }
  const py::array_t<float, py::array::c_style> array = AsFloat32Array(object, what);
  if (array.ndim() != 1 || array.shape(0) != size) {
    throw py::value_error(std::string(what) + ": expected shape (" + std::to_string(size) +
                          ",), got " + ShapeText(array));
  }
  std::memcpy(out, array.data(), sizeof(float) * size);
}

std::optional<uint64_t> ToSeed(py::handle object, const char* what) {
  if (object.is_none()) return std::nullopt;
  // ints and NumPy integers (anything with __index__), not bools or floats.
  if (PyBool_Check(object.ptr()) || !PyIndex_Check(object.ptr())) {
    throw py::value_error(std::string(what) + ": expected None or an int, got " +
                          std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  }
  const py::object index = py::reinterpret_steal<py::object>(PyNumber_Index(object.ptr()));
  if (!index) throw py::error_already_set();
  const unsigned long long value = PyLong_AsUnsignedLongLong(index.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": must be in [0, 2**64), got " +
                          std::string(py::str(object)));
  }
  return static_cast<uint64_t>(value);
}

py::handle InternedString(const char* text) {
  PyObject* s = PyUnicode_InternFromString(text);
  if (!s) throw py::error_already_set();
  return s;  // one reference leaked on purpose: lives until the process exits
}

/** The episode statistics of DESIGN §3 as a dict (for info["episode"] and episode_info()). */
py::array_t<double> ObstaclePositions(const geometry::World& world) {
  const std::vector<int>& active = world.active();
  py::array_t<double> out({static_cast<py::ssize_t>(active.size()), py::ssize_t{3}});
  for (size_t k = 0; k < active.size(); ++k) {
    const Eigen::Vector3d p = world.ObstaclePosition(active[k]);
    for (int j = 0; j < 3; ++j) out.mutable_at(k, j) = p[j];
  }
  return out;
}

py::dict EpisodeDict(const hybrid::EpisodeInfo& e) {
  py::dict d;
  d["seed"] = e.seed;
  d["outcome"] = hybrid::ToString(e.outcome);
  d["steps"] = e.steps;
  d["return"] = e.episode_return;
  d["path_length"] = e.path_length_m;
  d["time"] = e.time_s;
  d["min_clearance"] = e.min_clearance_m;
  d["safety_violated"] = e.safety_violated;
  d["safety_violation_steps"] = e.safety_violation_steps;
  d["interventions"] = e.supervisor_interventions;
  d["supervised_steps"] = e.supervised_steps;
  d["final_position"] =
      py::make_tuple(e.final_position[0], e.final_position[1], e.final_position[2]);
  d["final_goal_distance"] = e.final_goal_distance_m;
  return d;
}

}  // namespace uavnav::python
