// Parsing and validation of a scenario's `layout:` section (internal::ParseLayout).
#include "layout_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "layout_map_parser.h"
#include "layout_ranges.h"
#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::geometry {
namespace {

using internal::FormatNumber;
using internal::kDegToRad;
using internal::Reader;
using namespace internal::ranges;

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

// One entry of `trajectories`: its name is its type unless it gives `type:` (so that one type
// can appear twice, e.g. a crossing and a head-on line_wave flow).
TrajectoryKindSpec ReadTrajectoryKind(const Reader& r, const YAML::Node& map,
                                      const std::string& path, const std::string& name) {
  r.RequireMap(map, path);
  TrajectoryKindSpec k;
  k.name = name;
  std::set<std::string> keys = {"speed", "type"};
  const std::string type = map["type"].IsDefined() ? r.String(map, path, "type") : name;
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
    keys.insert("heading");
    if (map["heading"].IsDefined()) k.heading_deg = ReadRange(r, map, path, "heading", Bound::kAny);
  } else if (type == "vertical") {
    k.type = TrajectoryType::kVertical;
    keys.insert({"amplitude"});
    k.vertical_amplitude_m = ReadRange(r, map, path, "amplitude", Bound::kPositive);
  } else {
    r.Fail(map["type"].IsDefined() ? Reader::Join(path, "type") : path,
           "unknown trajectory type '" + type +
               "' for a moving obstacle (expected circular, helix, lissajous, asymmetric, "
               "line_wave, vertical)");
  }
  r.CheckKeys(map, path, keys);
  return k;
}

// The most obstacles a count or a density can give over a distance of at most longest_m.
int MostCount(const IntRange& count, const std::optional<Range>& per_100m, double longest_m) {
  if (!per_100m) return count.max;
  return static_cast<int>(std::ceil(per_100m->max * longest_m / 100.0));
}

// `count` (an integer range) or `per_100m` (a density per 100 m of the start-goal distance).
void ReadCount(const Reader& r, const YAML::Node& map, const std::string& path, double longest_m,
               IntRange* count, std::optional<Range>* per_100m) {
  const bool has_count = map["count"].IsDefined(), has_density = map["per_100m"].IsDefined();
  if (has_count == has_density) {
    r.Fail(Reader::Join(path, "count"), has_count ? "give count or per_100m, not both"
                                                  : "missing (or give per_100m, a density)");
  }
  if (has_count) {
    *count = ReadIntRange(r, map, path, "count", 0);
    RequireAtMost(r, Reader::Join(path, "count"), count->max, kMaxLayoutObstacles);
    return;
  }
  *per_100m = ReadRange(r, map, path, "per_100m", Bound::kNonNegative);
  RequireAtMost(r, Reader::Join(path, "per_100m"), MostCount(*count, *per_100m, longest_m),
                kMaxLayoutObstacles);
}

// `area` and `mission`; returns the longest start-goal distance a layout can have.
double ReadAreaAndMission(const Reader& r, const YAML::Node& node, LayoutSpec* spec,
                          const Eigen::Vector3d& bounds_min, const Eigen::Vector3d& bounds_max,
                          double min_altitude) {
  Eigen::Vector3d largest = bounds_max - bounds_min, smallest = largest;
  if (node["area"].IsDefined()) {
    const std::string apath = "layout.area";
    const YAML::Node a = node["area"];
    r.RequireMap(a, apath);
    r.CheckKeys(a, apath, {"size_min", "size_max"});
    AreaSpec area{ReadBoxRange(r, a, apath, "size", Bound::kPositive)};
    if ((area.size_m.max.array() > largest.array() + 1e-9).any()) {
      r.Fail(apath + ".size_max", "must fit in the file's bounds (size " +
                                      RangeText(largest.x(), largest.y()) + " x " +
                                      FormatNumber(largest.z()) + " m)");
    }
    if (area.size_m.min.z() <= min_altitude - bounds_min.z()) {
      r.Fail(apath + ".size_min",
             "must reach above min_altitude, got height " + FormatNumber(area.size_m.min.z()));
    }
    largest = area.size_m.max;
    smallest = area.size_m.min;
    spec->area = area;
  }
  if (node["mission"].IsDefined()) {
    const std::string mpath = "layout.mission";
    if (spec->start || spec->goal) {
      r.Fail(mpath, "draws start and goal itself: remove layout.start and layout.goal");
    }
    const YAML::Node m = node["mission"];
    r.RequireMap(m, mpath);
    r.CheckKeys(m, mpath, {"distance", "altitude", "margin"});
    MissionSpec mission;
    mission.distance_m = ReadRange(r, m, mpath, "distance", Bound::kPositive);
    mission.altitude_m = ReadRange(r, m, mpath, "altitude", Bound::kAny);
    mission.margin_m = r.NumberOr(m, mpath, "margin", mission.margin_m);
    if (!(mission.margin_m >= 0)) {
      r.Fail(mpath + ".margin", "must be >= 0, got " + FormatNumber(mission.margin_m));
    }
    if (mission.altitude_m.min < min_altitude) {
      r.Fail(mpath + ".altitude", "must be >= min_altitude (" + FormatNumber(min_altitude) +
                                      "), got " + FormatNumber(mission.altitude_m.min));
    }
    // The smallest area must hold a mission of the shortest distance.
    const double ceiling = bounds_min.z() + smallest.z() - mission.margin_m;
    const double width_x = smallest.x() - 2 * mission.margin_m;
    const double width_y = smallest.y() - 2 * mission.margin_m;
    if (width_x <= 0 || width_y <= 0 || ceiling < mission.altitude_m.min) {
      r.Fail(mpath + ".margin", "leaves no room for start and goal in the smallest area");
    }
    const double low = mission.altitude_m.min, high = std::min(mission.altitude_m.max, ceiling);
    const double reach =
        std::sqrt(width_x * width_x + width_y * width_y + (high - low) * (high - low));
    if (mission.distance_m.min > reach) {
      r.Fail(mpath + ".distance", "the shortest distance (" + FormatNumber(mission.distance_m.min) +
                                      " m) does not fit in the smallest area (" +
                                      FormatNumber(reach) + " m across: " + FormatNumber(width_x) +
                                      " x " + FormatNumber(width_y) + " x " +
                                      FormatNumber(high - low) + " m inside the margins)");
    }
    spec->mission = mission;
    return std::min(mission.distance_m.max, largest.norm());
  }
  return largest.norm();
}

// `layout.dynamic.groups`.
GroupSpec ReadGroups(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.RequireMap(node, path);
  r.CheckKeys(node, path, {"probability", "size", "spacing"});
  GroupSpec g;
  g.probability = r.Number(node, path, "probability");
  if (!(g.probability >= 0 && g.probability <= 1)) {
    r.Fail(path + ".probability", "must be in [0, 1], got " + FormatNumber(g.probability));
  }
  g.size = ReadIntRange(r, node, path, "size", 2);
  RequireAtMost(r, path + ".size", g.size.max, kMaxLayoutObstacles);
  g.spacing_m = ReadRange(r, node, path, "spacing", Bound::kPositive);
  return g;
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
              {"seed", "episodes_per_layout", "max_attempts", "start", "goal", "area", "mission",
               "map", "corridor", "static", "dynamic", "constraints"});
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
  // The longest start-goal distance a layout can have (for the density counts' bounds).
  const double longest_m = ReadAreaAndMission(r, node, &spec, bounds_min, bounds_max, min_altitude);
  int max_static = fixed_static;
  if (node["map"].IsDefined()) {
    if (!spec.mission) {
      r.Fail("layout.map", "draws its missions anywhere in the map: give layout.mission too");
    }
    const Eigen::Vector3d largest = spec.area ? spec.area->size_m.max : bounds_max - bounds_min;
    const Eigen::Vector3d smallest = spec.area ? spec.area->size_m.min : bounds_max - bounds_min;
    const double largest_floor_ha = largest.x() * largest.y() / 1e4;
    spec.map = internal::ParseMap(r, node["map"], largest_floor_ha, smallest.z());
    max_static += internal::MostMapObstacles(*spec.map, largest_floor_ha);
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
      keys.insert("per_100m");
      ReadCount(r, k, kpath, longest_m, &kind.count, &kind.per_100m);
      if (k["rpy_min"].IsDefined() || k["rpy_max"].IsDefined()) {
        kind.rpy_deg = ReadBoxRange(r, k, kpath, "rpy", Bound::kAny);
      }
      if (k["z"].IsDefined()) kind.z_m = ReadRange(r, k, kpath, "z", Bound::kAny);
      r.CheckKeys(k, kpath, keys);
      max_static += MostCount(kind.count, kind.per_100m, longest_m);
      spec.static_kinds.push_back(kind);
    }
  }

  if (node["dynamic"].IsDefined()) {
    const std::string dpath = "layout.dynamic";
    const YAML::Node d = node["dynamic"];
    r.RequireMap(d, dpath);
    r.CheckKeys(d, dpath, {"count", "per_100m", "shapes", "trajectories", "groups"});
    if (d["groups"].IsDefined())
      spec.dynamic_groups = ReadGroups(r, d["groups"], dpath + ".groups");
    ReadCount(r, d, dpath, longest_m, &spec.dynamic_count, &spec.dynamic_per_100m);
    const int most_dynamic = MostCount(spec.dynamic_count, spec.dynamic_per_100m, longest_m);
    if (most_dynamic > 0) {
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
        r.Fail(dpath + ".shapes",
               "must list at least one shape (count allows " + std::to_string(most_dynamic) + ")");
      }
      const YAML::Node kinds = r.Required(d, dpath, "trajectories");
      r.RequireMap(kinds, dpath + ".trajectories");
      for (const auto& item : kinds) {
        const std::string name = r.Key(item.first, dpath + ".trajectories");
        spec.trajectories.push_back(
            ReadTrajectoryKind(r, item.second, dpath + ".trajectories." + name, name));
      }
      if (spec.trajectories.empty()) {
        r.Fail(dpath + ".trajectories", "must list at least one trajectory type (count allows " +
                                            std::to_string(most_dynamic) + ")");
      }
    }
  }

  if (node["constraints"].IsDefined()) {
    const std::string cpath = "layout.constraints";
    const YAML::Node c = node["constraints"];
    r.RequireMap(c, cpath);
    r.CheckKeys(c, cpath,
                {"cutting_static", "dynamic_line_distance", "endpoint_clearance", "safety_distance",
                 "uav_radius", "path_check", "descent", "samples_per_period"});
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
    if (c["descent"].IsDefined()) k.descent = r.Bool(c["descent"], cpath + ".descent");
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
