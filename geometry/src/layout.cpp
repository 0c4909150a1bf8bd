#include "uavnav/geometry/layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "layout_parser.h"
#include "uavnav/core/random.h"
#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/scene_summary.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

using internal::FormatNumber;
using internal::kDegToRad;
using internal::Reader;

constexpr double kTwoPi = 6.283185307179586476925;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Spacing of the samples along the start-goal segment for the cut test, metres.
constexpr double kSegmentStepM = 0.05;

// ---------------------------------------------------------------------------------------------
// Parsing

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

LayoutSpec ParseLayout(const Reader& r, const YAML::Node& node, int fixed_static,
                       int fixed_dynamic, const Eigen::Vector3d& bounds_min,
                       const Eigen::Vector3d& bounds_max, double min_altitude) {
  (void)fixed_dynamic;
  const std::string path = "layout";
  r.RequireMap(node, path);
  r.CheckKeys(node, path, {"seed", "episodes_per_layout", "max_attempts", "start", "goal",
                           "corridor", "static", "dynamic", "constraints"});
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
    r.CheckKeys(c, cpath, {"cutting_static", "dynamic_line_distance", "endpoint_clearance",
                           "safety_distance", "uav_radius", "path_check", "samples_per_period"});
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
           "must be <= the most static obstacles a layout can hold (" +
               std::to_string(max_static) + "), got " +
               std::to_string(spec.constraints.cutting_static));
  }
  return spec;
}

}  // namespace internal

namespace {

// ---------------------------------------------------------------------------------------------
// Portable random draws

// One SplitMix64 step from state z (core::MixSeed's first stream).
uint64_t Mix64(uint64_t z) { return core::MixSeed(z, 0); }

// SplitMix64 (Steele et al. 2014): fully specified integer arithmetic, the same everywhere.
class LayoutRng {
 public:
  LayoutRng(uint64_t salt, uint64_t index) : state_(Mix64(Mix64(salt) ^ Mix64(~index))) {}

  uint64_t Next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return core::SplitMix64Finalize(state_);
  }
  uint64_t operator()() { return Next(); }
  // [0, 1) from the top 53 bits.
  double Unit() { return core::UniformUnit(*this); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Unit(); }
  double Uniform(const Range& r) { return Uniform(r.min, r.max); }
  // Uniform integer in [0, n), by rejection (unbiased).
  uint64_t Index(uint64_t n) { return core::UniformIndex(*this, n); }
  int Int(const IntRange& r) {
    return r.min + static_cast<int>(Index(static_cast<uint64_t>(r.max - r.min) + 1));
  }
  Eigen::Vector3d Box(const BoxRange& b) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = Uniform(b.min[i], b.max[i]);
    return v;
  }

 private:
  uint64_t state_;
};

Shape DrawShape(LayoutRng& rng, const ShapeRange& range) {
  Shape shape;
  shape.type = range.shape;
  switch (range.shape) {
    case ShapeType::kSphere:
      shape.radius_m = rng.Uniform(range.radius_m);
      break;
    case ShapeType::kCylinder:
      shape.radius_m = rng.Uniform(range.radius_m);
      shape.height_m = rng.Uniform(range.height_m);
      break;
    case ShapeType::kBox:
      shape.box_size_m = rng.Box(range.box_size_m);
      break;
  }
  return shape;
}

// The start→goal segment and its horizontal normal (for corridor offsets).
struct Corridor {
  Eigen::Vector3d a, b, lateral;

  Corridor(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) : a(start), b(goal) {
    Eigen::Vector3d d = b - a;
    d.z() = 0;
    if (d.norm() < 1e-9) d = Eigen::Vector3d::UnitX();
    lateral = Eigen::Vector3d(-d.y(), d.x(), 0).normalized();
  }

  // A point on the segment at fraction U(along), moved sideways and up by the corridor's ranges.
  Eigen::Vector3d Draw(LayoutRng& rng, const CorridorSpec& spec) const {
    const double s = rng.Uniform(spec.along);
    const double side = rng.Uniform(-spec.half_width_m, spec.half_width_m);
    const double up = rng.Uniform(spec.vertical_m);
    return a + s * (b - a) + side * lateral + up * Eigen::Vector3d::UnitZ();
  }
};

// Smallest signed distance from the segment [a, b] to the obstacle at its t = 0 position,
// sampled every kSegmentStepM (an upper bound of the true minimum).
double SegmentDistance(const Obstacle& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d center = o.trajectory.Position(0.0);
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kSegmentStepM)));
  double best = kInf;
  for (int k = 0; k <= n; ++k) {
    best = std::min(best, SignedDistanceToShape(o, center, a + (b - a) * (k / double(n)), nullptr));
  }
  return best;
}

// Over one period of a moving obstacle: closest centre approach to the segment, and the
// guaranteed (sample minimum minus the largest drift between samples) start / goal clearance.
struct MotionCheck {
  double line_distance_m = kInf;
  double start_clearance_m = kInf;
  double goal_clearance_m = kInf;
};

MotionCheck CheckMotion(const Obstacle& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        int samples) {
  MotionCheck m;
  const double period = o.trajectory.period_s();
  const int n = period > 0 ? samples : 1;
  double v_max = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = period * k / n;
    const Eigen::Vector3d c = o.trajectory.Position(t);
    v_max = std::max(v_max, o.trajectory.Velocity(t).norm());
    m.line_distance_m = std::min(m.line_distance_m, DistanceToSegment(c, a, b));
    m.start_clearance_m = std::min(m.start_clearance_m, SignedDistanceToShape(o, c, a, nullptr));
    m.goal_clearance_m = std::min(m.goal_clearance_m, SignedDistanceToShape(o, c, b, nullptr));
  }
  // The distance to a point is 1-Lipschitz in the centre; between samples the centre moves at
  // most v·Δt (v_max is sampled too: take 1 % more).
  const double drift = period > 0 ? 1.01 * v_max * period / (2.0 * n) : 0.0;
  m.start_clearance_m -= drift;
  m.goal_clearance_m -= drift;
  return m;
}

std::string UniqueName(const std::string& base, std::set<std::string>* names) {
  std::string name = base;
  for (int k = 2; !names->insert(name).second; ++k) name = base + "_" + std::to_string(k);
  return name;
}

}  // namespace

double PeakSpeed(const Trajectory& trajectory, int samples) {
  const double period = trajectory.period_s();
  if (period <= 0) return 0.0;
  double best = 0.0, best_t = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double t = period * k / samples;
    const double v = trajectory.Velocity(t).norm();
    if (v > best) best = v, best_t = t;
  }
  // Refine around the best sample by golden-section search (the speed is smooth).
  const double h = period / samples;
  double lo = best_t - h, hi = best_t + h;
  const double g = 0.6180339887498949;
  for (int it = 0; it < 60; ++it) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (trajectory.Velocity(x1).norm() < trajectory.Velocity(x2).norm()) {
      lo = x1;
    } else {
      hi = x2;
    }
  }
  return std::max(best, trajectory.Velocity(0.5 * (lo + hi)).norm());
}

/** Builds layouts (friend of Scenario). */
class LayoutBuilder {
 public:
  static std::shared_ptr<const Scenario> Build(const Scenario& gen, uint64_t index,
                                               const LayoutPathCheck& path_check) {
    if (!gen.layout_) return std::make_shared<const Scenario>(gen);
    const LayoutSpec& spec = *gen.layout_;
    const LayoutConstraints& limits = spec.constraints;
    if (limits.path_check && !path_check) {
      throw std::invalid_argument(
          gen.source_ + ": layout.constraints.path_check is on but no path check was given "
                        "(pass planning::MakeLayoutPathCheck(), or set path_check: false)");
    }
    LayoutRng rng(spec.seed, index);
    std::map<std::string, int> failures;  // constraint key -> failed attempts
    std::string detail;                   // the last failure, for the message

    for (int attempt = 0; attempt < spec.max_attempts; ++attempt) {
      Scenario s = gen;
      s.layout_.reset();
      s.name_ = gen.name_ + "[" + std::to_string(index) + "]";
      if (spec.start) s.start_ = rng.Box(*spec.start);
      if (spec.goal) s.goal_ = rng.Box(*spec.goal);
      const Corridor corridor(s.start_, s.goal_);
      std::set<std::string> names;
      for (const Obstacle& o : gen.obstacles_) names.insert(o.name);

      // Static obstacles: the file's, then the generated ones.
      std::vector<Obstacle> statics(gen.obstacles_.begin(), gen.obstacles_.begin() + gen.num_static_);
      int k = 0;
      for (const StaticKindSpec& kind : spec.static_kinds) {
        const int count = rng.Int(kind.count);
        for (int j = 0; j < count; ++j, ++k) {
          Obstacle o;
          o.shape = DrawShape(rng, kind.size);
          o.rpy_deg = rng.Box(kind.rpy_deg);
          const Eigen::Vector3d rpy = kDegToRad * o.rpy_deg;
          o.rotation = RotationFromRpy(rpy[0], rpy[1], rpy[2]);
          TrajectoryParams q;
          q.center_m = corridor.Draw(rng, spec.corridor);
          if (kind.z_m) q.center_m.z() = rng.Uniform(*kind.z_m);
          o.trajectory = Trajectory(q);
          o.name = UniqueName("s" + std::to_string(k) + "_" + ToString(o.shape.type), &names);
          statics.push_back(o);
        }
      }
      const std::vector<Obstacle> fixed_dynamic(gen.obstacles_.begin() + gen.num_static_,
                                                gen.obstacles_.end());
      const std::string failed = CheckStatic(s, limits, statics, fixed_dynamic, &detail);
      if (!failed.empty()) {
        ++failures[failed];
        continue;
      }
      s.obstacles_ = statics;
      s.num_static_ = static_cast<int>(statics.size());
      if (limits.path_check) {
        const auto candidate = std::make_shared<const Scenario>(s);
        if (!path_check(candidate, limits)) {
          ++failures["path_check"];
          detail = "no path for the UAV sphere at the safety distance past the static obstacles";
          continue;
        }
      }

      // Moving obstacles: the file's, then the generated ones, each redrawn until it fits.
      s.obstacles_.insert(s.obstacles_.end(), fixed_dynamic.begin(), fixed_dynamic.end());
      const int count = rng.Int(spec.dynamic_count);
      std::vector<int> deck;
      for (int j = 0; j < count; ++j) {
        if (deck.empty()) {
          // A shuffled round of every kind (Fisher-Yates, drawn from the end).
          for (int t = 0; t < static_cast<int>(spec.trajectories.size()); ++t) deck.push_back(t);
          for (int t = static_cast<int>(deck.size()) - 1; t > 0; --t) {
            std::swap(deck[t], deck[rng.Index(static_cast<uint64_t>(t) + 1)]);
          }
        }
        const TrajectoryKindSpec& kind = spec.trajectories[deck.back()];
        deck.pop_back();
        Obstacle o = DrawMoving(rng, spec, kind, corridor, s, index);
        o.name = UniqueName("d" + std::to_string(j) + "_" + ToString(kind.type), &names);
        s.obstacles_.push_back(std::move(o));
      }
      return std::make_shared<const Scenario>(std::move(s));
    }
    Fail(gen.source_, spec.max_attempts, failures, detail, index);
  }

 private:
  // Empty when the static set (and the file's moving obstacles) passes, else the failed key.
  static std::string CheckStatic(const Scenario& s, const LayoutConstraints& limits,
                                 const std::vector<Obstacle>& statics,
                                 const std::vector<Obstacle>& fixed_dynamic, std::string* detail) {
    const Eigen::Vector3d a = s.start_, b = s.goal_;
    for (const Obstacle& o : statics) {
      const Eigen::Vector3d c = o.trajectory.Position(0.0);
      const double clearance = std::min(SignedDistanceToShape(o, c, a, nullptr),
                                        SignedDistanceToShape(o, c, b, nullptr));
      if (clearance < limits.endpoint_clearance_m) {
        *detail = "static obstacle " + o.name + " " + FormatNumber(clearance) +
                  " m from the start or goal";
        return "endpoint_clearance";
      }
    }
    for (const Obstacle& o : fixed_dynamic) {
      const MotionCheck m = CheckMotion(o, a, b, limits.samples_per_period);
      if (std::min(m.start_clearance_m, m.goal_clearance_m) < limits.endpoint_clearance_m) {
        *detail = "moving obstacle " + o.name + " too close to the start or goal";
        return "endpoint_clearance";
      }
      if (m.line_distance_m > limits.dynamic_line_distance_m) {
        *detail = "moving obstacle " + o.name + " never within " +
                  FormatNumber(limits.dynamic_line_distance_m) + " m of the segment";
        return "dynamic_line_distance";
      }
    }
    const double cut = limits.uav_radius_m + limits.safety_distance_m;
    int cutting = 0;
    for (const Obstacle& o : statics) cutting += SegmentDistance(o, a, b) < cut;
    if (cutting < limits.cutting_static) {
      *detail = std::to_string(cutting) + " of the required " +
                std::to_string(limits.cutting_static) + " static obstacles cut the segment";
      return "cutting_static";
    }
    return std::string();
  }

  // One generated moving obstacle, redrawn until it passes; throws when none does.
  static Obstacle DrawMoving(LayoutRng& rng, const LayoutSpec& spec,
                             const TrajectoryKindSpec& kind, const Corridor& corridor,
                             const Scenario& s, uint64_t index) {
    const LayoutConstraints& limits = spec.constraints;
    double total_weight = 0.0;
    for (const DynamicShapeSpec& d : spec.dynamic_shapes) total_weight += d.weight;
    std::map<std::string, int> failures;
    std::string detail;
    for (int attempt = 0; attempt < spec.max_attempts; ++attempt) {
      Obstacle o;
      o.dynamic = true;
      // Shape by weight.
      const double u = rng.Unit() * total_weight;
      double acc = 0.0;
      size_t pick = spec.dynamic_shapes.size() - 1;
      for (size_t i = 0; i < spec.dynamic_shapes.size(); ++i) {
        acc += spec.dynamic_shapes[i].weight;
        if (u < acc) {
          pick = i;
          break;
        }
      }
      o.shape = DrawShape(rng, spec.dynamic_shapes[pick].size);

      TrajectoryParams q;
      q.type = kind.type;
      q.center_m = corridor.Draw(rng, spec.corridor);
      q.angular_speed_radps = 1.0;
      auto plane = [&] {
        return kind.planes.empty() ? Plane::kXY : kind.planes[rng.Index(kind.planes.size())];
      };
      switch (kind.type) {
        case TrajectoryType::kCircular:
          q.radius_m = rng.Uniform(kind.radius_m);
          q.plane = plane();
          break;
        case TrajectoryType::kHelix:
          q.radius_m = rng.Uniform(kind.radius_m);
          q.vertical_amplitude_m = rng.Uniform(kind.vertical_amplitude_m);
          q.vertical_cycles = rng.Int(kind.vertical_cycles);
          break;
        case TrajectoryType::kLissajous:
          q.amplitude_m = rng.Box(kind.amplitude_m);
          for (int i = 0; i < 3; ++i) {
            q.multipliers[i] = rng.Int({1, kind.max_multiplier});
            q.axis_phase_rad[i] = kDegToRad * rng.Uniform(0.0, 360.0);
          }
          if (q.amplitude_m.isZero()) q.amplitude_m = kind.amplitude_m.max;
          break;
        case TrajectoryType::kAsymmetric:
          q.semi_axes_m = Eigen::Vector2d(rng.Uniform(kind.semi_axis_u_m),
                                          rng.Uniform(kind.semi_axis_v_m));
          q.asymmetry = rng.Uniform(kind.asymmetry);
          q.plane = plane();
          break;
        case TrajectoryType::kLineWave: {
          const double length = rng.Uniform(kind.length_m);
          const double heading = rng.Uniform(0.0, kTwoPi);
          const Eigen::Vector3d half = 0.5 * length * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0);
          q.segment_start_m = q.center_m - half;
          q.segment_end_m = q.center_m + half;
          q.wave_amplitude_m = rng.Uniform(kind.wave_amplitude_m);
          q.wave_cycles = rng.Int(kind.wave_cycles);
          break;
        }
        case TrajectoryType::kVertical:
          q.vertical_amplitude_m = rng.Uniform(kind.vertical_amplitude_m);
          break;
        case TrajectoryType::kStatic:
          break;
      }
      // Velocity is linear in ω: scale it so the peak speed is the drawn one; random direction.
      const double speed = rng.Uniform(kind.speed_mps);
      const double direction = rng.Unit() < 0.5 ? -1.0 : 1.0;
      const double peak = PeakSpeed(Trajectory(q));
      q.angular_speed_radps = direction * speed / peak;
      o.trajectory = Trajectory(q);

      const MotionCheck m = CheckMotion(o, s.start_, s.goal_, limits.samples_per_period);
      if (m.line_distance_m > limits.dynamic_line_distance_m) {
        ++failures["dynamic_line_distance"];
        detail = ToString(kind.type) + " obstacle " + FormatNumber(m.line_distance_m) +
                 " m from the segment at best";
        continue;
      }
      if (std::min(m.start_clearance_m, m.goal_clearance_m) < limits.endpoint_clearance_m) {
        ++failures["endpoint_clearance"];
        detail = ToString(kind.type) + " obstacle within " +
                 FormatNumber(limits.endpoint_clearance_m) + " m of the start or goal";
        continue;
      }
      return o;
    }
    Fail(s.source_, spec.max_attempts, failures, detail, index);
  }

  [[noreturn]] static void Fail(const std::string& source, int attempts,
                                const std::map<std::string, int>& failures,
                                const std::string& detail, uint64_t index) {
    std::string key = "path_check";
    int most = -1;
    for (const auto& [k, n] : failures) {
      if (n > most) most = n, key = k;
    }
    throw ConfigError(source, "layout.constraints." + key,
                      "not satisfied within " + std::to_string(attempts) + " attempts (layout " +
                          std::to_string(index) + "; last: " + detail +
                          "); widen the ranges or relax the constraint");
  }
};

uint64_t LayoutIndex(const Scenario& scenario, uint64_t episode_seed) {
  return scenario.layout() ? episode_seed / scenario.layout()->episodes_per_layout : 0;
}

std::shared_ptr<const Scenario> SampleLayout(const Scenario& scenario, uint64_t layout_index,
                                             const LayoutPathCheck& path_check) {
  return LayoutBuilder::Build(scenario, layout_index, path_check);
}

namespace {

std::string Num(double x) {
  char b[40];
  std::snprintf(b, sizeof(b), "%.17g", x);
  return b;
}

std::string Vec(const Eigen::Vector3d& v) {
  return "[" + Num(v.x()) + ", " + Num(v.y()) + ", " + Num(v.z()) + "]";
}

// Degrees d with kDegToRad · d == rad exactly (the parser's conversion), when one is near.
double ExactDegrees(double rad) {
  double d = rad / kDegToRad;
  for (int k = 0; k < 8 && kDegToRad * d != rad; ++k) {
    d = std::nextafter(d, kDegToRad * d < rad ? kInf : -kInf);
  }
  return d;
}

std::string PlaneName(Plane p) { return p == Plane::kXY ? "xy" : p == Plane::kXZ ? "xz" : "yz"; }

std::string ShapeFields(const Obstacle& o) {
  const Shape& sh = o.shape;
  std::string out = "shape: " + ToString(sh.type);
  if (sh.type == ShapeType::kBox) out += ", size: " + Vec(sh.box_size_m);
  if (sh.type != ShapeType::kBox) out += ", radius: " + Num(sh.radius_m);
  if (sh.type == ShapeType::kCylinder) out += ", height: " + Num(sh.height_m);
  if (!o.rpy_deg.isZero()) out += ", rpy: " + Vec(o.rpy_deg);
  return out;
}

std::string TrajectoryFields(const TrajectoryParams& q) {
  std::string out = "type: " + ToString(q.type);
  const std::string w = ", angular_speed: " + Num(q.angular_speed_radps);
  switch (q.type) {
    case TrajectoryType::kStatic:
      out += ", position: " + Vec(q.center_m);
      break;
    case TrajectoryType::kCircular:
      out += ", center: " + Vec(q.center_m) + ", radius: " + Num(q.radius_m) + w +
             ", plane: " + PlaneName(q.plane);
      break;
    case TrajectoryType::kHelix:
      out += ", center: " + Vec(q.center_m) + ", radius: " + Num(q.radius_m) + w +
             ", vertical_amplitude: " + Num(q.vertical_amplitude_m) +
             ", vertical_cycles: " + std::to_string(q.vertical_cycles);
      break;
    case TrajectoryType::kLissajous: {
      Eigen::Vector3d phase_deg;
      for (int i = 0; i < 3; ++i) phase_deg[i] = ExactDegrees(q.axis_phase_rad[i]);
      out += ", center: " + Vec(q.center_m) + ", amplitude: " + Vec(q.amplitude_m) + w +
             ", multipliers: " + Vec(q.multipliers.cast<double>()) + ", axis_phase: " + Vec(phase_deg);
      break;
    }
    case TrajectoryType::kAsymmetric:
      out += ", center: " + Vec(q.center_m) + ", semi_axes: [" + Num(q.semi_axes_m[0]) + ", " +
             Num(q.semi_axes_m[1]) + "]" + w + ", asymmetry: " + Num(q.asymmetry) +
             ", plane: " + PlaneName(q.plane);
      break;
    case TrajectoryType::kLineWave:
      out += ", start: " + Vec(q.segment_start_m) + ", end: " + Vec(q.segment_end_m) + w +
             ", wave_amplitude: " + Num(q.wave_amplitude_m) +
             ", wave_cycles: " + std::to_string(q.wave_cycles);
      break;
    case TrajectoryType::kVertical:
      out += ", center: " + Vec(q.center_m) + ", amplitude: " + Num(q.vertical_amplitude_m) + w;
      break;
  }
  if (q.phase_s != 0.0) out += ", phase: " + Num(q.phase_s);
  return out;
}

}  // namespace

std::string ScenarioToYaml(const Scenario& s) {
  std::string out;
  out += "# A fixed scenario written by uavnav (numbers with 17 significant digits, so that it\n";
  out += "# loads back to exactly the same obstacles).\n";
  out += "name: " + core::YamlScalar(s.name()) + "\n";
  out += "bounds: {min: " + Vec(s.bounds_min()) + ", max: " + Vec(s.bounds_max()) + "}\n";
  out += "min_altitude: " + Num(s.min_altitude()) + "\n";
  out += "start: " + Vec(s.start()) + "\n";
  out += "goal: " + Vec(s.goal()) + "\n";
  out += "static_obstacles:";
  out += s.num_static() == 0 ? " []\n" : "\n";
  for (int i = 0; i < s.num_static(); ++i) {
    const Obstacle& o = s.obstacles()[i];
    out += "  - {name: " + core::YamlScalar(o.name) + ", " + ShapeFields(o) +
           ", position: " + Vec(o.trajectory.params().center_m) + "}\n";
  }
  out += "dynamic_obstacles:";
  out += s.num_dynamic() == 0 ? " []\n" : "\n";
  for (int j = 0; j < s.num_dynamic(); ++j) {
    const Obstacle& o = s.obstacles()[s.dynamic_index(j)];
    out += "  - {name: " + core::YamlScalar(o.name) + ", " + ShapeFields(o) + ",\n     trajectory: {" +
           TrajectoryFields(o.trajectory.params()) + "}}\n";
  }
  out += "episode:\n";
  if (s.episode().dynamic_count >= 0) {
    out += "  dynamic_count: " + std::to_string(s.episode().dynamic_count) + "\n";
  }
  out += std::string("  random_phase: ") + (s.episode().random_phase ? "true" : "false") + "\n";
  return out;
}

}  // namespace uavnav::geometry
