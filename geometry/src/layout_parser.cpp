// Parsing and validation of a scenario's `layout:` section (internal::ParseLayout).
#include "layout_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::geometry {
namespace {

using internal::FormatNumber;
using internal::kDegToRad;
using internal::Reader;

std::string RangeText(double a, double b) {
  return "[" + FormatNumber(a) + ", " + FormatNumber(b) + "]";
}

// What a range's lower end must satisfy.
enum class Bound { kAny, kNonNegative, kPositive };

void CheckBound(const Reader& r, const std::string& key, double value, Bound bound) {
  if (bound == Bound::kPositive && !(value > 0)) {
    r.Fail(key, "must be > 0, got " + FormatNumber(value));
  }
  if (bound == Bound::kNonNegative && !(value >= 0)) {
    r.Fail(key, "must be >= 0, got " + FormatNumber(value));
  }
}

// A number (a fixed value) or a list [min, max] with min <= max.
Range ReadRange(const Reader& r, const YAML::Node& map, const std::string& path,
                const std::string& key, Bound bound) {
  const std::string full = Reader::Join(path, key);
  const YAML::Node node = r.Required(map, path, key);
  Range range;
  if (node.IsScalar()) {
    range.min = range.max = r.Number(node, full);
  } else if (node.IsSequence() && node.size() == 2) {
    range.min = r.Number(node[0], full + "[0]");
    range.max = r.Number(node[1], full + "[1]");
  } else {
    r.Fail(full, "expected a number or a list [min, max], got " + internal::Describe(node) +
                     (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
  }
  if (range.min > range.max) {
    r.Fail(full, "empty range: min > max, got " + RangeText(range.min, range.max));
  }
  CheckBound(r, full, range.min, bound);
  return range;
}

Range ReadRangeOr(const Reader& r, const YAML::Node& map, const std::string& path,
                  const std::string& key, Bound bound, Range fallback) {
  return map[key].IsDefined() ? ReadRange(r, map, path, key, bound) : fallback;
}

// Bounds on the counts a layout may ask for: the work and memory of a layout grow with them, so
// a typo (count: 1e9) must be an error, not an allocation or a hang.
constexpr int kMaxLayoutObstacles = 1000;  // per static shape kind, and moving
constexpr int kMaxLayoutAttempts = 100000;
constexpr int kMaxSamplesPerPeriod = 1000000;

void RequireAtMost(const Reader& r, const std::string& key, int value, int most) {
  if (value > most) {
    r.Fail(key, "must be <= " + std::to_string(most) + ", got " + std::to_string(value));
  }
}

// An integer or a list [min, max] of integers, min >= lowest.
IntRange ReadIntRange(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& key, int lowest) {
  const std::string full = Reader::Join(path, key);
  const YAML::Node node = r.Required(map, path, key);
  IntRange range;
  if (node.IsScalar()) {
    range.min = range.max = r.Integer(node, full);
  } else if (node.IsSequence() && node.size() == 2) {
    range.min = r.Integer(node[0], full + "[0]");
    range.max = r.Integer(node[1], full + "[1]");
  } else {
    r.Fail(full, "expected an integer or a list [min, max], got " + internal::Describe(node) +
                     (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
  }
  if (range.min > range.max) {
    r.Fail(full, "empty range: min > max, got " + RangeText(range.min, range.max));
  }
  if (range.min < lowest) {
    r.Fail(full, "must be >= " + std::to_string(lowest) + ", got " + std::to_string(range.min));
  }
  return range;
}

IntRange ReadIntRangeOr(const Reader& r, const YAML::Node& map, const std::string& path,
                        const std::string& key, int lowest, IntRange fallback) {
  return map[key].IsDefined() ? ReadIntRange(r, map, path, key, lowest) : fallback;
}

// `<prefix>_min` and `<prefix>_max`, per axis min <= max.
BoxRange ReadBoxRange(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& prefix, Bound bound) {
  BoxRange box;
  box.min = r.Vector3(map, path, prefix + "_min");
  box.max = r.Vector3(map, path, prefix + "_max");
  const std::string key_min = Reader::Join(path, prefix + "_min");
  for (int i = 0; i < 3; ++i) {
    if (box.min[i] > box.max[i]) {
      r.Fail(key_min, "empty range: " + prefix + "_min[" + std::to_string(i) + "] > " + prefix +
                          "_max[" + std::to_string(i) + "], got " +
                          RangeText(box.min[i], box.max[i]));
    }
    CheckBound(r, key_min + "[" + std::to_string(i) + "]", box.min[i], bound);
  }
  return box;
}

// {min: [x, y, z], max: [x, y, z]} within the bounds and above min_altitude.
BoxRange ReadPointBox(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& key, const Eigen::Vector3d& bounds_min,
                      const Eigen::Vector3d& bounds_max, double min_altitude) {
  const std::string full = Reader::Join(path, key);
  const YAML::Node node = map[key];
  r.RequireMap(node, full);
  r.CheckKeys(node, full, {"min", "max"});
  BoxRange box;
  box.min = r.Vector3(node, full, "min");
  box.max = r.Vector3(node, full, "max");
  for (int i = 0; i < 3; ++i) {
    if (box.min[i] > box.max[i]) {
      r.Fail(full + ".min", "empty range: min[" + std::to_string(i) + "] > max[" +
                                std::to_string(i) + "], got " + RangeText(box.min[i], box.max[i]));
    }
  }
  Eigen::Vector3d low = bounds_min;
  low.z() = std::max(low.z(), min_altitude);
  if ((box.min.array() < low.array()).any()) {
    r.Fail(full + ".min", "outside the bounds (or below min_altitude)");
  }
  if ((box.max.array() > bounds_max.array()).any()) r.Fail(full + ".max", "outside the bounds");
  return box;
}

// Which keys a shape kind reads: radius (sphere, cylinder), height (cylinder), size (box).
ShapeRange ReadShapeRange(const Reader& r, const YAML::Node& map, const std::string& path,
                          ShapeType shape, std::set<std::string>* keys) {
  ShapeRange size;
  size.shape = shape;
  if (shape == ShapeType::kSphere || shape == ShapeType::kCylinder) {
    size.radius_m = ReadRange(r, map, path, "radius", Bound::kPositive);
    keys->insert("radius");
  }
  if (shape == ShapeType::kCylinder) {
    size.height_m = ReadRange(r, map, path, "height", Bound::kPositive);
    keys->insert("height");
  }
  if (shape == ShapeType::kBox) {
    size.box_size_m = ReadBoxRange(r, map, path, "size", Bound::kPositive);
    keys->insert({"size_min", "size_max"});
  }
  return size;
}

ShapeType ParseShapeName(const Reader& r, const std::string& path, const std::string& name) {
  if (!ShapeTypeNames().Contains(name)) {
    r.Fail(Reader::Join(path, name),
           "unknown shape '" + name + "' (expected " + ShapeTypeNames().List() + ")");
  }
  return ShapeTypeNames().Parse(name);
}

std::vector<Plane> ReadPlanes(const Reader& r, const YAML::Node& map, const std::string& path) {
  const YAML::Node node = map["planes"];
  if (!node.IsDefined()) return {Plane::kXY};
  const std::string full = Reader::Join(path, "planes");
  if (!node.IsSequence() || node.size() == 0) {
    r.Fail(full, "expected a non-empty list of xy, xz, yz, got " + internal::Describe(node));
  }
  std::vector<Plane> planes;
  for (size_t k = 0; k < node.size(); ++k) {
    const std::string key = full + "[" + std::to_string(k) + "]";
    const std::string name = node[k].IsScalar() ? node[k].Scalar() : "";
    if (name == "xy") {
      planes.push_back(Plane::kXY);
    } else if (name == "xz") {
      planes.push_back(Plane::kXZ);
    } else if (name == "yz") {
      planes.push_back(Plane::kYZ);
    } else {
      r.Fail(key, "expected xy, xz or yz, got " + internal::Describe(node[k]));
    }
  }
  return planes;
}

TrajectoryKindSpec ReadTrajectoryKind(const Reader& r, const YAML::Node& map,
                                      const std::string& path, const std::string& type) {
  r.RequireMap(map, path);
  TrajectoryKindSpec k;
  std::set<std::string> keys = {"speed"};
  k.speed_mps = ReadRange(r, map, path, "speed", Bound::kPositive);
  if (type == "circular") {
    k.type = TrajectoryType::kCircular;
    keys.insert({"radius", "planes"});
    k.radius_m = ReadRange(r, map, path, "radius", Bound::kPositive);
    k.planes = ReadPlanes(r, map, path);
  } else if (type == "helix") {
    k.type = TrajectoryType::kHelix;
    keys.insert({"radius", "vertical_amplitude", "vertical_cycles"});
    k.radius_m = ReadRange(r, map, path, "radius", Bound::kPositive);
    k.vertical_amplitude_m = ReadRange(r, map, path, "vertical_amplitude", Bound::kPositive);
    k.vertical_cycles = ReadIntRangeOr(r, map, path, "vertical_cycles", 1, {1, 1});
  } else if (type == "lissajous") {
    k.type = TrajectoryType::kLissajous;
    keys.insert({"amplitude_min", "amplitude_max", "max_multiplier"});
    k.amplitude_m = ReadBoxRange(r, map, path, "amplitude", Bound::kNonNegative);
    if (k.amplitude_m.max.isZero()) {
      r.Fail(Reader::Join(path, "amplitude_max"), "must not be all zero");
    }
    k.max_multiplier = ReadIntRangeOr(r, map, path, "max_multiplier", 1, {1, 1}).max;
    if (map["max_multiplier"].IsDefined() && !map["max_multiplier"].IsScalar()) {
      r.Fail(Reader::Join(path, "max_multiplier"), "expected an integer");
    }
  } else if (type == "asymmetric") {
    k.type = TrajectoryType::kAsymmetric;
    keys.insert({"semi_axis_u", "semi_axis_v", "asymmetry", "planes"});
    k.semi_axis_u_m = ReadRange(r, map, path, "semi_axis_u", Bound::kPositive);
    k.semi_axis_v_m = ReadRange(r, map, path, "semi_axis_v", Bound::kPositive);
    k.asymmetry = ReadRange(r, map, path, "asymmetry", Bound::kNonNegative);
    if (k.asymmetry.max >= 1) {
      r.Fail(Reader::Join(path, "asymmetry"),
             "must be in [0, 1), got " + RangeText(k.asymmetry.min, k.asymmetry.max));
    }
    k.planes = ReadPlanes(r, map, path);
  } else if (type == "line_wave") {
    k.type = TrajectoryType::kLineWave;
    keys.insert({"length", "wave_amplitude", "wave_cycles"});
    k.length_m = ReadRange(r, map, path, "length", Bound::kPositive);
    k.wave_amplitude_m = ReadRangeOr(r, map, path, "wave_amplitude", Bound::kNonNegative, {0, 0});
    k.wave_cycles = ReadIntRangeOr(r, map, path, "wave_cycles", 1, {1, 1});
  } else if (type == "vertical") {
    k.type = TrajectoryType::kVertical;
    keys.insert({"amplitude"});
    k.vertical_amplitude_m = ReadRange(r, map, path, "amplitude", Bound::kPositive);
  } else {
    r.Fail(path, "unknown trajectory type '" + type +
                     "' for a moving obstacle (expected circular, helix, lissajous, asymmetric, "
                     "line_wave, vertical)");
  }
  r.CheckKeys(map, path, keys);
  return k;
}

}  // namespace

namespace internal {

LayoutSpec ParseLayout(const Reader& r, const YAML::Node& node, int fixed_static, int fixed_dynamic,
                       const Eigen::Vector3d& bounds_min, const Eigen::Vector3d& bounds_max,
                       double min_altitude) {
  (void)fixed_dynamic;
  const std::string path = "layout";
  r.RequireMap(node, path);
  r.CheckKeys(node, path,
              {"seed", "episodes_per_layout", "max_attempts", "start", "goal", "corridor", "static",
               "dynamic", "constraints"});
  LayoutSpec spec;
  spec.source = r.source();
  if (node["seed"].IsDefined()) {
    const int seed = r.Integer(node["seed"], "layout.seed");
    if (seed < 0) r.Fail("layout.seed", "must be >= 0, got " + std::to_string(seed));
    spec.seed = static_cast<uint64_t>(seed);
  }
  spec.episodes_per_layout =
      static_cast<uint64_t>(r.PositiveIntegerOr(node, path, "episodes_per_layout", 1));
  spec.max_attempts = r.PositiveIntegerOr(node, path, "max_attempts", 200);
  RequireAtMost(r, Reader::Join(path, "max_attempts"), spec.max_attempts, kMaxLayoutAttempts);
  if (node["start"].IsDefined()) {
    spec.start = ReadPointBox(r, node, path, "start", bounds_min, bounds_max, min_altitude);
  }
  if (node["goal"].IsDefined()) {
    spec.goal = ReadPointBox(r, node, path, "goal", bounds_min, bounds_max, min_altitude);
  }

  if (node["corridor"].IsDefined()) {
    const std::string cpath = "layout.corridor";
    const YAML::Node c = node["corridor"];
    r.RequireMap(c, cpath);
    r.CheckKeys(c, cpath, {"along", "half_width", "vertical"});
    spec.corridor.along = ReadRangeOr(r, c, cpath, "along", Bound::kNonNegative, {0, 1});
    if (spec.corridor.along.max > 1) {
      r.Fail(cpath + ".along", "must be within [0, 1], got " +
                                   RangeText(spec.corridor.along.min, spec.corridor.along.max));
    }
    spec.corridor.half_width_m = r.NumberOr(c, cpath, "half_width", 0.0);
    if (spec.corridor.half_width_m < 0) {
      r.Fail(cpath + ".half_width",
             "must be >= 0, got " + FormatNumber(spec.corridor.half_width_m));
    }
    spec.corridor.vertical_m = ReadRangeOr(r, c, cpath, "vertical", Bound::kAny, {0, 0});
  }

  int max_static = fixed_static;
  if (node["static"].IsDefined()) {
    const YAML::Node s = node["static"];
    r.RequireMap(s, "layout.static");
    // Shapes in a fixed order, whatever the file's order, so that the draw does not depend on it.
    for (const auto& item : s) {
      const std::string name = r.Key(item.first, "layout.static");
      (void)ParseShapeName(r, "layout.static", name);
    }
    for (const char* name : {"sphere", "box", "cylinder"}) {
      const YAML::Node k = s[name];
      if (!k.IsDefined()) continue;
      const std::string kpath = std::string("layout.static.") + name;
      r.RequireMap(k, kpath);
      StaticKindSpec kind;
      std::set<std::string> keys = {"count", "rpy_min", "rpy_max", "z"};
      kind.size = ReadShapeRange(r, k, kpath, ParseShapeName(r, "layout.static", name), &keys);
      kind.count = ReadIntRange(r, k, kpath, "count", 0);
      RequireAtMost(r, kpath + ".count", kind.count.max, kMaxLayoutObstacles);
      if (k["rpy_min"].IsDefined() || k["rpy_max"].IsDefined()) {
        kind.rpy_deg = ReadBoxRange(r, k, kpath, "rpy", Bound::kAny);
      }
      if (k["z"].IsDefined()) kind.z_m = ReadRange(r, k, kpath, "z", Bound::kAny);
      r.CheckKeys(k, kpath, keys);
      max_static += kind.count.max;
      spec.static_kinds.push_back(kind);
    }
  }

  if (node["dynamic"].IsDefined()) {
    const std::string dpath = "layout.dynamic";
    const YAML::Node d = node["dynamic"];
    r.RequireMap(d, dpath);
    r.CheckKeys(d, dpath, {"count", "shapes", "trajectories"});
    spec.dynamic_count = ReadIntRange(r, d, dpath, "count", 0);
    RequireAtMost(r, dpath + ".count", spec.dynamic_count.max, kMaxLayoutObstacles);
    if (spec.dynamic_count.max > 0) {
      const YAML::Node shapes = r.Required(d, dpath, "shapes");
      r.RequireMap(shapes, dpath + ".shapes");
      for (const auto& item : shapes) {
        const std::string name = r.Key(item.first, dpath + ".shapes");
        const std::string spath = dpath + ".shapes." + name;
        const ShapeType shape = ParseShapeName(r, dpath + ".shapes", name);
        r.RequireMap(item.second, spath);
        DynamicShapeSpec ds;
        std::set<std::string> keys = {"weight"};
        ds.size = ReadShapeRange(r, item.second, spath, shape, &keys);
        ds.weight = r.NumberOr(item.second, spath, "weight", 1.0);
        if (!(ds.weight > 0)) {
          r.Fail(spath + ".weight", "must be > 0, got " + FormatNumber(ds.weight));
        }
        r.CheckKeys(item.second, spath, keys);
        spec.dynamic_shapes.push_back(ds);
      }
      if (spec.dynamic_shapes.empty()) {
        r.Fail(dpath + ".shapes", "must list at least one shape (count allows " +
                                      std::to_string(spec.dynamic_count.max) + ")");
      }
      const YAML::Node kinds = r.Required(d, dpath, "trajectories");
      r.RequireMap(kinds, dpath + ".trajectories");
      for (const auto& item : kinds) {
        const std::string type = r.Key(item.first, dpath + ".trajectories");
        spec.trajectories.push_back(
            ReadTrajectoryKind(r, item.second, dpath + ".trajectories." + type, type));
      }
      if (spec.trajectories.empty()) {
        r.Fail(dpath + ".trajectories", "must list at least one trajectory type (count allows " +
                                            std::to_string(spec.dynamic_count.max) + ")");
      }
    }
  }

  if (node["constraints"].IsDefined()) {
    const std::string cpath = "layout.constraints";
    const YAML::Node c = node["constraints"];
    r.RequireMap(c, cpath);
    r.CheckKeys(c, cpath,
                {"cutting_static", "dynamic_line_distance", "endpoint_clearance", "safety_distance",
                 "uav_radius", "path_check", "samples_per_period"});
    LayoutConstraints& k = spec.constraints;
    if (c["cutting_static"].IsDefined()) {
      k.cutting_static = r.Integer(c["cutting_static"], cpath + ".cutting_static");
      if (k.cutting_static < 0) {
        r.Fail(cpath + ".cutting_static", "must be >= 0, got " + std::to_string(k.cutting_static));
      }
    }
    auto non_negative = [&](const char* key, double* out) {
      if (!c[key].IsDefined()) return;
      *out = r.Number(c, cpath, key);
      if (*out < 0) r.Fail(cpath + "." + key, "must be >= 0, got " + FormatNumber(*out));
    };
    non_negative("dynamic_line_distance", &k.dynamic_line_distance_m);
    non_negative("endpoint_clearance", &k.endpoint_clearance_m);
    non_negative("safety_distance", &k.safety_distance_m);
    non_negative("uav_radius", &k.uav_radius_m);
    if (c["path_check"].IsDefined()) k.path_check = r.Bool(c["path_check"], cpath + ".path_check");
    k.samples_per_period = r.PositiveIntegerOr(c, cpath, "samples_per_period", 2000);
    RequireAtMost(r, cpath + ".samples_per_period", k.samples_per_period, kMaxSamplesPerPeriod);
    if (k.samples_per_period < 16) {
      r.Fail(cpath + ".samples_per_period",
             "must be >= 16, got " + std::to_string(k.samples_per_period));
    }
  }
  if (spec.constraints.cutting_static > max_static) {
    r.Fail("layout.constraints.cutting_static",
           "must be <= the most static obstacles a layout can hold (" + std::to_string(max_static) +
               "), got " + std::to_string(spec.constraints.cutting_static));
  }
  return spec;
}

}  // namespace internal

}  // namespace uavnav::geometry
