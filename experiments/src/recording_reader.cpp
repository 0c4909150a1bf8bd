// Reading recordings: versions 1 and 2 of the JSON of docs/viewer.md, every key checked, errors
// naming the key path ("rec.json: episodes[0].p: expected 303 entries, got 300").
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "uavnav/experiments/recording.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/triangle_mesh.h"

namespace uavnav::experiments {
namespace {

using geometry::ConfigError;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Reads the JSON with key paths in its error messages: "<source>: <key>: <problem>".
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& problem) const {
    throw ConfigError(source_, key, problem);
  }
  const nlohmann::json& Get(const nlohmann::json& object, const std::string& name,
                            const std::string& path) const {
    const std::string key = path.empty() ? name : path + "." + name;
    if (!object.is_object()) Fail(path.empty() ? "(top level)" : path, "expected an object");
    const auto it = object.find(name);
    if (it == object.end()) Fail(key, "missing");
    return *it;
  }
  std::string String(const nlohmann::json& object, const std::string& name,
                     const std::string& path) const {
    const nlohmann::json& j = Get(object, name, path);
    if (!j.is_string()) Fail(Key(path, name), "expected a string, got " + Text(j));
    return j.get<std::string>();
  }
  int64_t Integer(const nlohmann::json& object, const std::string& name,
                  const std::string& path) const {
    const nlohmann::json& j = Get(object, name, path);
    if (!j.is_number_integer()) Fail(Key(path, name), "expected an integer, got " + Text(j));
    return j.get<int64_t>();
  }
  double Number(const nlohmann::json& object, const std::string& name,
                const std::string& path) const {
    const nlohmann::json& j = Get(object, name, path);
    if (!j.is_number()) Fail(Key(path, name), "expected a number, got " + Text(j));
    const double value = j.get<double>();
    // Beyond this, writing it again (in thousandths) would not give the same text.
    if (!(std::abs(value) <= kMaxMilli / 1000.0)) {
      Fail(Key(path, name), "out of range (|x| <= 1e12), got " + Text(j));
    }
    return value;
  }
  // An integer number of millimetres (milliseconds), in metres (seconds).
  double MilliValue(const nlohmann::json& object, const std::string& name,
                    const std::string& path) const {
    const int64_t value = Integer(object, name, path);
    if (!InMilliRange(value)) {
      Fail(Key(path, name), "out of range (|x| <= 1e15), got " + std::to_string(value));
    }
    return value / 1000.0;
  }
  // Integers up to 1e15 survive the round trip through metres (value / 1000.0, then
  // llround(1000 * x)) exactly: the relative error of the two roundings stays below 0.5 / 1e15.
  static constexpr double kMaxMilli = 1e15;
  static bool InMilliRange(int64_t value) {
    return value >= -static_cast<int64_t>(kMaxMilli) && value <= static_cast<int64_t>(kMaxMilli);
  }
  bool Bool(const nlohmann::json& object, const std::string& name, const std::string& path) const {
    const nlohmann::json& j = Get(object, name, path);
    if (!j.is_boolean()) Fail(Key(path, name), "expected true or false, got " + Text(j));
    return j.get<bool>();
  }
  // An array of integers (nulls allowed when `null_value` is given: they read as it), of
  // exactly `size` entries when size >= 0 or of a multiple of `multiple`.
  std::vector<double> Milli(const nlohmann::json& object, const std::string& name,
                            const std::string& path, long long size, int multiple = 1,
                            const double* null_value = nullptr) const {
    const std::string key = Key(path, name);
    const nlohmann::json& j = Get(object, name, path);
    if (!j.is_array()) Fail(key, "expected an array, got " + Text(j));
    if (size >= 0 && static_cast<long long>(j.size()) != size) {
      Fail(key, "expected " + std::to_string(size) + " entries, got " + std::to_string(j.size()));
    }
    if (j.size() % multiple != 0) {
      Fail(key, "expected a multiple of " + std::to_string(multiple) + " entries, got " +
                    std::to_string(j.size()));
    }
    std::vector<double> out;
    out.reserve(j.size());
    for (size_t k = 0; k < j.size(); ++k) {
      if (null_value && j[k].is_null()) {
        out.push_back(*null_value);
      } else if (j[k].is_number_integer() && InMilliRange(j[k].get<int64_t>())) {
        out.push_back(j[k].get<int64_t>() / 1000.0);
      } else if (j[k].is_number_integer()) {
        Fail(key + "[" + std::to_string(k) + "]", "out of range (|x| <= 1e15), got " + Text(j[k]));
      } else {
        Fail(key + "[" + std::to_string(k) + "]", "expected an integer, got " + Text(j[k]));
      }
    }
    return out;
  }
  std::vector<int64_t> Codes(const nlohmann::json& object, const std::string& name,
                             const std::string& path, long long size, int64_t lo,
                             int64_t hi) const {
    const std::string key = Key(path, name);
    const nlohmann::json& j = Get(object, name, path);
    if (!j.is_array()) Fail(key, "expected an array, got " + Text(j));
    if (size >= 0 && static_cast<long long>(j.size()) != size) {
      Fail(key, "expected " + std::to_string(size) + " entries, got " + std::to_string(j.size()));
    }
    std::vector<int64_t> out;
    out.reserve(j.size());
    for (size_t k = 0; k < j.size(); ++k) {
      if (!j[k].is_number_integer() || j[k].get<int64_t>() < lo || j[k].get<int64_t>() > hi) {
        Fail(key + "[" + std::to_string(k) + "]", "expected an integer in [" + std::to_string(lo) +
                                                      ", " + std::to_string(hi) + "], got " +
                                                      Text(j[k]));
      }
      out.push_back(j[k].get<int64_t>());
    }
    return out;
  }
  Eigen::Vector3d Vector(const nlohmann::json& object, const std::string& name,
                         const std::string& path) const {
    const std::vector<double> v = Milli(object, name, path, 3);
    return Eigen::Vector3d(v[0], v[1], v[2]);
  }

  static std::string Key(const std::string& path, const std::string& name) {
    return path.empty() ? name : path + "." + name;
  }
  static std::string Text(const nlohmann::json& j) {
    std::string s = j.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
  }

 private:
  std::string source_;
};

std::vector<Eigen::Vector3d> ToPoints(const std::vector<double>& flat) {
  std::vector<Eigen::Vector3d> points(flat.size() / 3);
  for (size_t k = 0; k < points.size(); ++k) {
    points[k] = Eigen::Vector3d(flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]);
  }
  return points;
}

hybrid::Outcome ParseOutcome(const Reader& r, const std::string& text, const std::string& key) {
  for (hybrid::Outcome o : {hybrid::Outcome::kRunning, hybrid::Outcome::kSuccess,
                            hybrid::Outcome::kCollision, hybrid::Outcome::kTimeout}) {
    if (ToString(o) == text) return o;
  }
  r.Fail(key, "expected success, collision, timeout or running, got '" + text + "'");
}

geometry::Shape ParseShape(const Reader& r, const nlohmann::json& o, const std::string& path) {
  geometry::Shape s;
  const std::string type = r.String(o, "shape", path);
  if (type == "sphere") {
    s.type = geometry::ShapeType::kSphere;
    s.radius_m = r.Milli(o, "size", path, 1)[0];
  } else if (type == "box") {
    s.type = geometry::ShapeType::kBox;
    s.box_size_m = r.Vector(o, "size", path);
  } else if (type == "cylinder") {
    s.type = geometry::ShapeType::kCylinder;
    const std::vector<double> size = r.Milli(o, "size", path, 2);
    s.radius_m = size[0];
    s.height_m = size[1];
  } else if (type == "mesh") {
    s.type = geometry::ShapeType::kMesh;
    auto mesh = std::make_shared<geometry::TriangleMesh>();
    mesh->vertices = ToPoints(r.Milli(o, "vertices", path, -1, 3));
    const long long n = static_cast<long long>(mesh->vertices.size());
    const std::vector<int64_t> indices =
        r.Codes(o, "triangles", path, -1, 0, std::max(0LL, n - 1));
    if (indices.size() % 3 != 0 || indices.empty() || n == 0) {
      r.Fail(path + ".triangles", "expected a non-empty multiple of 3 vertex indices");
    }
    for (size_t k = 0; k < indices.size(); k += 3) {
      mesh->triangles.emplace_back(static_cast<int>(indices[k]), static_cast<int>(indices[k + 1]),
                                   static_cast<int>(indices[k + 2]));
    }
    mesh->Finalize();
    s.mesh = std::move(mesh);
  } else if (type == "voxels") {
    s.type = geometry::ShapeType::kBoxSet;
    auto set = std::make_shared<geometry::BoxSet>();
    const std::vector<double> flat = r.Milli(o, "boxes", path, -1, 6);
    if (flat.empty()) r.Fail(path + ".boxes", "expected at least one box");
    for (size_t k = 0; k < flat.size(); k += 6) {
      const Eigen::Vector3d size(flat[k + 3], flat[k + 4], flat[k + 5]);
      if (!(size.array() > 0).all()) {
        r.Fail(path + ".boxes", "box " + std::to_string(k / 6) + ": edges must be > 0");
      }
      set->centers.emplace_back(flat[k], flat[k + 1], flat[k + 2]);
      set->halves.push_back(0.5 * size);
    }
    set->Finalize();
    s.boxes = std::move(set);
  } else {
    r.Fail(path + ".shape", "expected sphere, box, cylinder, mesh or voxels, got '" + type + "'");
  }
  return s;
}

// The keys every scene has (a scenario's env radii are read beside them); `path` is "scenario"
// or "scenes[k]".
RecordedScene ParseScene(const Reader& r, const nlohmann::json& s, const std::string& path) {
  RecordedScene scene;
  scene.name = r.String(s, "name", path);
  scene.bounds_min_m = r.Vector(s, "bounds_min", path);
  scene.bounds_max_m = r.Vector(s, "bounds_max", path);
  scene.min_altitude_m = r.MilliValue(s, "min_altitude", path);
  scene.start_m = r.Vector(s, "start", path);
  scene.goal_m = r.Vector(s, "goal", path);
  const nlohmann::json& obstacles = r.Get(s, "obstacles", path);
  if (!obstacles.is_array()) r.Fail(path + ".obstacles", "expected an array");
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const std::string key = path + ".obstacles[" + std::to_string(k) + "]";
    const nlohmann::json& o = obstacles[k];
    RecordedObstacle ro;
    ro.name = r.String(o, "name", key);
    ro.shape = ParseShape(r, o, key);
    const nlohmann::json& q = r.Get(o, "rotation", key);
    if (!q.is_array() || q.size() != 4 ||
        !std::all_of(q.begin(), q.end(), [](const nlohmann::json& x) { return x.is_number(); })) {
      r.Fail(key + ".rotation", "expected [w, x, y, z], got " + Reader::Text(q));
    }
    ro.rotation = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                     q[3].get<double>());
    ro.dynamic = r.Bool(o, "dynamic", key);
    ro.trajectory = r.String(o, "trajectory", key);
    ro.position_m = r.Vector(o, "position", key);
    ro.period_s = r.MilliValue(o, "period", key);
    ro.path_m = ToPoints(r.Milli(o, "path", key, -1, 3));
    scene.obstacles.push_back(std::move(ro));
  }
  return scene;
}

}  // namespace

Recording RecordingFromJson(const nlohmann::json& j, const std::string& source) {
  const Reader r(source);
  if (!j.is_object()) r.Fail("(top level)", "expected an object, got " + Reader::Text(j));
  if (r.String(j, "format", "") != kRecordingFormat) {
    r.Fail("format",
           "expected '" + std::string(kRecordingFormat) + "', got " + Reader::Text(j["format"]));
  }
  Recording rec;
  const int64_t version = r.Integer(j, "version", "");
  if (version < kRecordingOldestVersion || version > kRecordingVersion) {
    r.Fail("version", "this build reads versions " + std::to_string(kRecordingOldestVersion) +
                          " to " + std::to_string(kRecordingVersion) + ", got " +
                          std::to_string(version));
  }
  rec.version = static_cast<int>(version);
  if (j.contains("uavnav_version")) rec.uavnav_version = r.String(j, "uavnav_version", "");
  const nlohmann::json& s = r.Get(j, "scenario", "");
  rec.scenario = ParseScene(r, s, "scenario");
  rec.uav_radius_m = r.MilliValue(s, "uav_radius", "scenario");
  rec.safety_distance_m = r.MilliValue(s, "safety_distance", "scenario");
  rec.success_radius_m = r.MilliValue(s, "success_radius", "scenario");
  // Version 2: the episodes' own scenes (version 1 has none: every episode flew the scenario).
  std::vector<std::shared_ptr<const RecordedScene>> scenes;
  if (version >= 2) {
    const nlohmann::json& list = r.Get(j, "scenes", "");
    if (!list.is_array()) r.Fail("scenes", "expected an array, got " + Reader::Text(list));
    for (size_t k = 0; k < list.size(); ++k) {
      scenes.push_back(std::make_shared<const RecordedScene>(
          ParseScene(r, list[k], "scenes[" + std::to_string(k) + "]")));
    }
  }
  rec.reference_path_m = ToPoints(r.Milli(j, "reference_path", "", -1, 3));
  const nlohmann::json& episodes = r.Get(j, "episodes", "");
  if (!episodes.is_array()) r.Fail("episodes", "expected an array, got " + Reader::Text(episodes));
  for (size_t k = 0; k < episodes.size(); ++k) {
    const std::string path = "episodes[" + std::to_string(k) + "]";
    const nlohmann::json& e = episodes[k];
    EpisodeRecording er;
    er.method = r.String(e, "method", path);
    const int64_t seed = r.Integer(e, "seed", path);
    er.seed = static_cast<uint64_t>(seed);
    er.outcome = ParseOutcome(r, r.String(e, "outcome", path), path + ".outcome");
    er.episode_return = r.Number(e, "return", path);
    const int64_t steps = r.Integer(e, "steps", path);
    if (steps < 0) r.Fail(path + ".steps", "must be >= 0, got " + std::to_string(steps));
    // Bounds n = steps + 1 and the array sizes 3 * m * n below (no overflow).
    if (steps > 1000000000) {
      r.Fail(path + ".steps", "must be <= 1000000000, got " + std::to_string(steps));
    }
    const long long n = steps + 1;
    if (version >= 2) {
      const int64_t scene = r.Integer(e, "scene", path);
      const int64_t last = static_cast<int64_t>(scenes.size()) - 1;
      if (scene < -1 || scene > last) {
        r.Fail(path + ".scene", "expected an integer in [-1, " + std::to_string(last) +
                                    "] (-1: the scenario), got " + std::to_string(scene));
      }
      if (scene >= 0) er.scene = scenes[scene];
      er.reference_path_m = ToPoints(r.Milli(e, "reference_path", path, -1, 3));
    }
    const RecordedScene& flown = er.scene ? *er.scene : rec.scenario;
    const long long num_obstacles = static_cast<long long>(flown.obstacles.size());
    for (int64_t i : r.Codes(e, "moving_obstacles", path, -1, 0, num_obstacles - 1)) {
      er.moving_obstacles.push_back(static_cast<int>(i));
    }
    const long long m = static_cast<long long>(er.moving_obstacles.size());
    const std::vector<double> t = r.Milli(e, "t", path, n);
    const std::vector<double> p = r.Milli(e, "p", path, 3 * n);
    const std::vector<double> v = r.Milli(e, "v", path, 3 * n);
    const std::vector<double> c = r.Milli(e, "c", path, n, 1, &kInf);
    const std::vector<int64_t> trigger = r.Codes(e, "trigger", path, n, 0, 4);
    const std::vector<int64_t> maneuver =
        r.Codes(e, "maneuver", path, n, -1, hybrid::kNumManeuvers - 1);
    const std::vector<double> op = r.Milli(e, "obstacles", path, 3 * m * n);
    er.steps.resize(n);
    for (long long i = 0; i < n; ++i) {
      RecordedStep& st = er.steps[i];
      st.time_s = t[i];
      st.position_m = Eigen::Vector3d(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      st.velocity_mps = Eigen::Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      st.clearance_m = c[i];
      st.trigger = static_cast<hybrid::Trigger>(trigger[i]);
      if ((trigger[i] == 0) != (maneuver[i] < 0)) {
        r.Fail(path + ".maneuver[" + std::to_string(i) + "]",
               "must be -1 exactly when trigger is 0, got " + std::to_string(maneuver[i]) +
                   " with trigger " + std::to_string(trigger[i]));
      }
      if (maneuver[i] >= 0) st.maneuver = static_cast<hybrid::Maneuver>(maneuver[i]);
      for (long long b = 0; b < m; ++b) {
        const size_t at = static_cast<size_t>(3 * (i * m + b));
        st.obstacle_positions_m.emplace_back(op[at], op[at + 1], op[at + 2]);
      }
    }
    rec.episodes.push_back(std::move(er));
  }
  return rec;
}

Recording LoadRecording(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    // Syntax errors and numbers past the double range (out_of_range.406, "6e500"); drop the
    // library's "[json.exception.parse_error.101] " prefix.
    std::string what = e.what();
    const size_t at = what.find("] ");
    if (at != std::string::npos) what = what.substr(at + 2);
    throw ConfigError(path, "", "not a JSON recording: " + what);
  }
  return RecordingFromJson(j, path);
}

}  // namespace uavnav::experiments
