#include "uavnav/geometry/scenario.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "layout_parser.h"
#include "map_file_parser.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/world.h"
#include "yaml_reader.h"

namespace uavnav::geometry {
namespace {

using internal::Describe;
using internal::FormatNumber;
using internal::kDegToRad;
using internal::Reader;

Plane ParsePlane(const Reader& r, const YAML::Node& map, const std::string& path) {
  const YAML::Node node = map["plane"];
  if (!node.IsDefined()) return Plane::kXY;
  const std::string name = r.String(map, path, "plane");
  if (name == "xy") return Plane::kXY;
  if (name == "xz") return Plane::kXZ;
  if (name == "yz") return Plane::kYZ;
  r.Fail(Reader::Join(path, "plane"), "expected xy, xz or yz, got '" + name + "'");
}

TrajectoryParams ParseTrajectory(const Reader& r, const YAML::Node& node, const std::string& path) {
  r.RequireMap(node, path);
  const std::string type = r.String(node, path, "type");
  TrajectoryParams q;
  std::set<std::string> keys = {"type", "phase"};
  auto allow = [&keys](std::initializer_list<const char*> more) {
    for (const char* k : more) keys.insert(k);
  };
  auto angular_speed = [&] {
    const double w = r.Number(node, path, "angular_speed");
    if (w == 0) r.Fail(Reader::Join(path, "angular_speed"), "must be nonzero, got 0");
    return w;
  };
  if (type == "static") {
    q.type = TrajectoryType::kStatic;
    allow({"position"});
    q.center_m = r.Vector3(node, path, "position");
  } else if (type == "circular") {
    q.type = TrajectoryType::kCircular;
    allow({"center", "radius", "angular_speed", "plane"});
    q.center_m = r.Vector3(node, path, "center");
    q.radius_m = r.Positive(node, path, "radius");
    q.angular_speed_radps = angular_speed();
    q.plane = ParsePlane(r, node, path);
  } else if (type == "helix") {
    q.type = TrajectoryType::kHelix;
    allow({"center", "radius", "angular_speed", "vertical_amplitude", "vertical_cycles"});
    q.center_m = r.Vector3(node, path, "center");
    q.radius_m = r.Positive(node, path, "radius");
    q.angular_speed_radps = angular_speed();
    q.vertical_amplitude_m = r.Positive(node, path, "vertical_amplitude");
    q.vertical_cycles = r.PositiveIntegerOr(node, path, "vertical_cycles", 1);
  } else if (type == "lissajous") {
    q.type = TrajectoryType::kLissajous;
    allow({"center", "amplitude", "angular_speed", "multipliers", "axis_phase"});
    q.center_m = r.Vector3(node, path, "center");
    q.amplitude_m = r.Vector3(node, path, "amplitude");
    if ((q.amplitude_m.array() < 0).any() || q.amplitude_m.isZero()) {
      r.Fail(Reader::Join(path, "amplitude"), "must be >= 0 and not all zero");
    }
    q.angular_speed_radps = angular_speed();
    if (node["multipliers"].IsDefined()) {
      const std::string key = Reader::Join(path, "multipliers");
      const Eigen::Vector3d m = r.Vector<3>(node["multipliers"], key);
      for (int i = 0; i < 3; ++i) {
        if (m[i] != std::floor(m[i]) || m[i] < 1 || m[i] > 1000) {
          r.Fail(key + "[" + std::to_string(i) + "]",
                 "must be an integer >= 1, got " + FormatNumber(m[i]));
        }
        q.multipliers[i] = static_cast<int>(m[i]);
      }
    }
    if (node["axis_phase"].IsDefined()) {
      q.axis_phase_rad =
          kDegToRad * r.Vector<3>(node["axis_phase"], Reader::Join(path, "axis_phase"));
    }
  } else if (type == "asymmetric") {
    q.type = TrajectoryType::kAsymmetric;
    allow({"center", "semi_axes", "angular_speed", "asymmetry", "plane"});
    q.center_m = r.Vector3(node, path, "center");
    const std::string key = Reader::Join(path, "semi_axes");
    q.semi_axes_m = r.Vector<2>(r.Required(node, path, "semi_axes"), key);
    if ((q.semi_axes_m.array() <= 0).any()) r.Fail(key, "must be > 0");
    q.angular_speed_radps = angular_speed();
    q.asymmetry = r.Number(node, path, "asymmetry");
    if (q.asymmetry < 0 || q.asymmetry >= 1) {
      r.Fail(Reader::Join(path, "asymmetry"),
             "must be in [0, 1), got " + FormatNumber(q.asymmetry));
    }
    q.plane = ParsePlane(r, node, path);
  } else if (type == "line_wave") {
    q.type = TrajectoryType::kLineWave;
    allow({"start", "end", "angular_speed", "wave_amplitude", "wave_cycles"});
    q.segment_start_m = r.Vector3(node, path, "start");
    q.segment_end_m = r.Vector3(node, path, "end");
    if ((q.segment_end_m - q.segment_start_m).norm() < 1e-6) {
      r.Fail(Reader::Join(path, "end"), "must differ from start");
    }
    q.angular_speed_radps = angular_speed();
    q.wave_amplitude_m = r.NumberOr(node, path, "wave_amplitude", 0.0);
    if (q.wave_amplitude_m < 0) r.Fail(Reader::Join(path, "wave_amplitude"), "must be >= 0");
    q.wave_cycles = r.PositiveIntegerOr(node, path, "wave_cycles", 1);
  } else if (type == "vertical") {
    q.type = TrajectoryType::kVertical;
    allow({"center", "amplitude", "angular_speed"});
    q.center_m = r.Vector3(node, path, "center");
    q.vertical_amplitude_m = r.Positive(node, path, "amplitude");
    q.angular_speed_radps = angular_speed();
  } else {
    r.Fail(Reader::Join(path, "type"), "unknown trajectory type '" + type + "' (expected " +
                                           TrajectoryTypeNames().Joined() + ")");
  }
  r.CheckKeys(node, path, keys);
  q.phase_s = r.NumberOr(node, path, "phase", 0.0);
  return q;
}

Obstacle ParseObstacle(const Reader& r, const YAML::Node& node, const std::string& path,
                       bool dynamic) {
  r.RequireMap(node, path);
  Obstacle obstacle;
  obstacle.dynamic = dynamic;
  obstacle.name = r.String(node, path, "name");
  const std::string shape = r.String(node, path, "shape");
  std::set<std::string> keys = {"name", "shape", "rpy", dynamic ? "trajectory" : "position"};
  if (shape == "sphere") {
    obstacle.shape.type = ShapeType::kSphere;
    obstacle.shape.radius_m = r.Positive(node, path, "radius");
    keys.insert("radius");
  } else if (shape == "box") {
    obstacle.shape.type = ShapeType::kBox;
    const std::string key = Reader::Join(path, "size");
    obstacle.shape.box_size_m = r.Vector3(node, path, "size");
    for (int i = 0; i < 3; ++i) {
      if (obstacle.shape.box_size_m[i] <= 0) {
        r.Fail(key + "[" + std::to_string(i) + "]",
               "must be > 0, got " + FormatNumber(obstacle.shape.box_size_m[i]));
      }
    }
    keys.insert("size");
  } else if (shape == "cylinder") {
    obstacle.shape.type = ShapeType::kCylinder;
    obstacle.shape.radius_m = r.Positive(node, path, "radius");
    obstacle.shape.height_m = r.Positive(node, path, "height");
    keys.insert({"radius", "height"});
  } else {
    r.Fail(Reader::Join(path, "shape"),
           "unknown shape '" + shape + "' (expected " + ShapeTypeNames().List() + ")");
  }
  r.CheckKeys(node, path, keys);
  if (node["rpy"].IsDefined()) {
    obstacle.rpy_deg = r.Vector3(node, path, "rpy");
    const Eigen::Vector3d rpy = kDegToRad * obstacle.rpy_deg;
    obstacle.rotation = RotationFromRpy(rpy[0], rpy[1], rpy[2]);
  }
  if (dynamic) {
    obstacle.trajectory = Trajectory(
        ParseTrajectory(r, r.Required(node, path, "trajectory"), Reader::Join(path, "trajectory")));
  } else {
    TrajectoryParams q;
    q.center_m = r.Vector3(node, path, "position");
    obstacle.trajectory = Trajectory(q);
  }
  return obstacle;
}

}  // namespace

/** Builds a Scenario from a parsed YAML document (friend of Scenario). */
class ScenarioParser {
 public:
  static Scenario Parse(const YAML::Node& root, const std::string& source) {
    const Reader r(source);
    r.RequireMap(root, "");
    r.CheckKeys(root, "",
                {"name", "bounds", "min_altitude", "start", "goal", "static_obstacles",
                 "dynamic_obstacles", "maps", "episode", "layout"});
    Scenario s;
    s.source_ = source;
    s.name_ = root["name"].IsDefined() ? r.String(root, "", "name") : std::string("unnamed");
    if (root["bounds"].IsDefined()) {
      const YAML::Node b = root["bounds"];
      r.RequireMap(b, "bounds");
      r.CheckKeys(b, "bounds", {"min", "max"});
      s.bounds_min_ = r.Vector3(b, "bounds", "min");
      s.bounds_max_ = r.Vector3(b, "bounds", "max");
      for (int i = 0; i < 3; ++i) {
        if (s.bounds_max_[i] <= s.bounds_min_[i]) {
          r.Fail("bounds.max[" + std::to_string(i) + "]",
                 "must be > bounds.min, got " + FormatNumber(s.bounds_max_[i]));
        }
      }
    }
    s.min_altitude_ = r.NumberOr(root, "", "min_altitude", 0.5);
    if (s.min_altitude_ < s.bounds_min_.z() || s.min_altitude_ >= s.bounds_max_.z()) {
      r.Fail("min_altitude", "must be within the z bounds, got " + FormatNumber(s.min_altitude_));
    }
    s.start_ = r.Vector3(root, "", "start");
    s.goal_ = r.Vector3(root, "", "goal");

    std::set<std::string> names;
    for (const char* list : {"static_obstacles", "dynamic_obstacles"}) {
      const bool dynamic = std::string(list) == "dynamic_obstacles";
      const YAML::Node items = root[list];
      if (!items.IsDefined() || items.IsNull()) continue;
      if (!items.IsSequence()) r.Fail(list, "expected a list, got " + Describe(items));
      for (size_t k = 0; k < items.size(); ++k) {
        const std::string path = std::string(list) + "[" + std::to_string(k) + "]";
        Obstacle obstacle = ParseObstacle(r, items[k], path, dynamic);
        if (!names.insert(obstacle.name).second) {
          r.Fail(path + ".name", "duplicate obstacle name '" + obstacle.name + "'");
        }
        s.obstacles_.push_back(std::move(obstacle));
        if (!dynamic) ++s.num_static_;
      }
    }

    if (root["maps"].IsDefined()) {
      // Map files' obstacles are static: after the file's static primitives, before the moving.
      std::vector<Obstacle> loaded;
      for (ScenarioMapFile& map : internal::ParseMapFiles(r, root["maps"], source, &names, &loaded)) {
        map.first_obstacle += s.num_static_;
        s.map_files_.push_back(std::move(map));
      }
      s.obstacles_.insert(s.obstacles_.begin() + s.num_static_,
                          std::make_move_iterator(loaded.begin()),
                          std::make_move_iterator(loaded.end()));
      s.num_static_ += static_cast<int>(loaded.size());
    }

    if (root["layout"].IsDefined()) {
      s.layout_ = std::make_shared<const LayoutSpec>(
          internal::ParseLayout(r, root["layout"], s.num_static_, s.num_dynamic(), s.bounds_min_,
                                s.bounds_max_, s.min_altitude_));
      const LayoutSpec& spec = *s.layout_;
      if (spec.area && !spec.mission) {
        // Fixed start and goal (or their boxes) must lie in every area the layout can draw.
        const Eigen::Vector3d top = s.bounds_min_ + spec.area->size_m.min;
        const Eigen::Vector3d start = spec.start ? spec.start->max : s.start_;
        const Eigen::Vector3d goal = spec.goal ? spec.goal->max : s.goal_;
        if ((start.array() > top.array()).any() || (goal.array() > top.array()).any()) {
          r.Fail("layout.area.size_min",
                 "the smallest area must hold the start and the goal (or give layout.mission)");
        }
      }
    }
    // With a layout, the pool also holds at least the smallest generated count.
    const int pool_min = s.num_dynamic() + (s.layout_ ? s.layout_->dynamic_count.min : 0);

    if (root["episode"].IsDefined()) {
      const YAML::Node e = root["episode"];
      r.RequireMap(e, "episode");
      r.CheckKeys(e, "episode", {"dynamic_count", "random_phase"});
      if (e["dynamic_count"].IsDefined()) {
        const int n = r.Integer(e["dynamic_count"], "episode.dynamic_count");
        if (n < 0 || n > pool_min) {
          r.Fail("episode.dynamic_count",
                 "must be in [0, " + std::to_string(pool_min) + "], got " + std::to_string(n));
        }
        s.episode_.dynamic_count = n;
      }
      if (e["random_phase"].IsDefined()) {
        s.episode_.random_phase = r.Bool(e["random_phase"], "episode.random_phase");
      }
    }
    if (s.layout_ && s.layout_->dynamic_groups && s.episode_.random_phase) {
      r.Fail("episode.random_phase",
             "must be false with layout.dynamic.groups (a group's members share the phase the "
             "layout draws), got true");
    }
    CheckEndpoint(r, s, "start", s.start_);
    CheckEndpoint(r, s, "goal", s.goal_);
    return s;
  }

 private:
  // Inside the bounds, above the altitude floor, and outside every obstacle (static, and
  // dynamic at t = 0 with the file's phase).
  static void CheckEndpoint(const Reader& r, const Scenario& s, const std::string& key,
                            const Eigen::Vector3d& p) {
    auto text = [&p] {
      return "[" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ", " + FormatNumber(p.z()) +
             "]";
    };
    if ((p.array() < s.bounds_min_.array()).any() || (p.array() > s.bounds_max_.array()).any()) {
      r.Fail(key, "outside the bounds, got " + text());
    }
    if (p.z() < s.min_altitude_) r.Fail(key, "below min_altitude, got " + text());
    for (const Obstacle& obstacle : s.obstacles_) {
      const Eigen::Vector3d center = obstacle.trajectory.Position(0.0);
      if (SignedDistanceToShape(obstacle, center, p, nullptr) <= 0) {
        r.Fail(key, "inside obstacle '" + obstacle.name + "', got " + text());
      }
    }
  }
};

Scenario Scenario::FromYaml(const std::string& yaml_text, const std::string& source) {
  return ScenarioParser::Parse(core::LoadYamlText(yaml_text, source), source);
}

Scenario Scenario::LoadFile(const std::string& path) {
  return FromYaml(core::ReadTextFile(path), path);
}

int Scenario::active_dynamic_count() const {
  return episode_.dynamic_count < 0 ? num_dynamic() : episode_.dynamic_count;
}

}  // namespace uavnav::geometry
