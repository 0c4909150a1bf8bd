// ScenarioToYaml: a fixed scenario written back as YAML that loads to the same obstacles.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {
namespace {

using core::kDegToRad;
constexpr double kInf = std::numeric_limits<double>::infinity();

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
             ", multipliers: " + Vec(q.multipliers.cast<double>()) +
             ", axis_phase: " + Vec(phase_deg);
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
  // A map file's obstacles are written as its `maps:` entry (absolute path), not one by one:
  // they load back the same, after the static primitives.
  std::vector<char> from_map(s.num_static(), 0);
  for (const ScenarioMapFile& m : s.map_files()) {
    for (int i = m.first_obstacle; i < m.first_obstacle + m.summary.obstacles; ++i) from_map[i] = 1;
  }
  const int primitives =
      s.num_static() - static_cast<int>(std::count(from_map.begin(), from_map.end(), 1));
  out += "static_obstacles:";
  out += primitives == 0 ? " []\n" : "\n";
  for (int i = 0; i < s.num_static(); ++i) {
    if (from_map[i]) continue;
    const Obstacle& o = s.obstacles()[i];
    out += "  - {name: " + core::YamlScalar(o.name) + ", " + ShapeFields(o) +
           ", position: " + Vec(o.trajectory.params().center_m) + "}\n";
  }
  if (!s.map_files().empty()) {
    out += "maps:\n";
    for (const ScenarioMapFile& m : s.map_files()) {
      const MapFileSpec& spec = m.spec;
      out += "  - {file: " +
             core::YamlScalar(std::filesystem::absolute(spec.path).lexically_normal().string()) +
             ", name: " + core::YamlScalar(spec.name) + ", position: " + Vec(spec.position_m) +
             ", rpy: " + Vec(spec.rpy_deg) + ", scale: " + Vec(spec.scale);
      if (m.summary.kind == MapFileKind::kOctomap) {
        out += ", occupancy_threshold: " + Num(spec.occupancy_threshold) +
               ", max_boxes_per_chunk: " + std::to_string(spec.max_boxes_per_chunk) +
               ", drop_isolated_voxels: " + (spec.drop_isolated_voxels ? "true" : "false");
      } else {
        out += ", max_triangles_per_chunk: " + std::to_string(spec.max_triangles_per_chunk);
      }
      out += "}\n";
    }
  }
  out += "dynamic_obstacles:";
  out += s.num_dynamic() == 0 ? " []\n" : "\n";
  for (int j = 0; j < s.num_dynamic(); ++j) {
    const Obstacle& o = s.obstacles()[s.dynamic_index(j)];
    out += "  - {name: " + core::YamlScalar(o.name) + ", " + ShapeFields(o) +
           ",\n     trajectory: {" + TrajectoryFields(o.trajectory.params()) + "}}\n";
  }
  out += "episode:\n";
  if (s.episode().dynamic_count >= 0) {
    out += "  dynamic_count: " + std::to_string(s.episode().dynamic_count) + "\n";
  }
  out += std::string("  random_phase: ") + (s.episode().random_phase ? "true" : "false") + "\n";
  return out;
}

}  // namespace uavnav::geometry
