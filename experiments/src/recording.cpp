#include "uavnav/experiments/recording.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "uavnav/core/atomic_file.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::experiments {
namespace {

using geometry::ConfigError;
using Json = nlohmann::ordered_json;

constexpr double kInf = std::numeric_limits<double>::infinity();
// Samples of a moving obstacle's closed path, and the longest period sampled, seconds.
constexpr int kPathSamples = 64;
constexpr double kMaxSampledPeriodS = 120.0;

int64_t Milli(double x) { return static_cast<int64_t>(std::llround(1000.0 * x)); }
// Rounded to 1e-6 (quaternion entries).
double Micro(double x) { return std::round(1e6 * x) / 1e6; }

void AppendMilli(const Eigen::Vector3d& v, Json* array) {
  for (int k = 0; k < 3; ++k) array->push_back(Milli(v[k]));
}
Json MilliVector(const Eigen::Vector3d& v) {
  Json a = Json::array();
  AppendMilli(v, &a);
  return a;
}
Json MilliPath(const std::vector<Eigen::Vector3d>& path) {
  Json a = Json::array();
  for (const Eigen::Vector3d& p : path) AppendMilli(p, &a);
  return a;
}

Json ShapeSize(const geometry::Shape& s) {
  switch (s.type) {
    case geometry::ShapeType::kSphere:
      return Json::array({Milli(s.radius_m)});
    case geometry::ShapeType::kBox:
      return MilliVector(s.box_size_m);
    case geometry::ShapeType::kCylinder:
      return Json::array({Milli(s.radius_m), Milli(s.height_m)});
  }
  return Json::array();
}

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
  } else {
    r.Fail(path + ".shape", "expected sphere, box or cylinder, got '" + type + "'");
  }
  return s;
}

}  // namespace

Recording MakeRecording(const geometry::Scenario& scenario, const hybrid::EnvConfig& env,
                        const planning::Path& reference) {
  Recording rec;
  rec.scenario_name = scenario.name();
  rec.bounds_min_m = scenario.bounds_min();
  rec.bounds_max_m = scenario.bounds_max();
  rec.min_altitude_m = scenario.min_altitude();
  rec.start_m = scenario.start();
  rec.goal_m = scenario.goal();
  rec.uav_radius_m = env.uav_radius_m;
  rec.safety_distance_m = env.safety_distance_m;
  rec.success_radius_m = env.success_radius_m;
  rec.reference_path_m = reference;
  for (const geometry::Obstacle& o : scenario.obstacles()) {
    RecordedObstacle r;
    r.name = o.name;
    r.shape = o.shape;
    r.rotation = Eigen::Quaterniond(o.rotation).normalized();
    r.dynamic = o.dynamic;
    r.trajectory = geometry::ToString(o.trajectory.params().type);
    r.position_m = o.trajectory.Position(0.0);
    if (o.trajectory.is_dynamic()) {
      r.period_s = o.trajectory.period_s();
      const double span = std::min(r.period_s, kMaxSampledPeriodS);
      for (int k = 0; k < kPathSamples; ++k) {
        r.path_m.push_back(o.trajectory.Position(span * k / kPathSamples));
      }
    }
    rec.obstacles.push_back(std::move(r));
  }
  return rec;
}

void EpisodeRecorder::Begin(const hybrid::UavNavEnv& env, uint64_t seed) {
  episode_ = EpisodeRecording{};
  episode_.seed = seed;
  const auto& obstacles = env.scenario().obstacles();
  for (int i : env.world().active()) {
    if (obstacles[i].dynamic) episode_.moving_obstacles.push_back(i);
  }
  std::sort(episode_.moving_obstacles.begin(), episode_.moving_obstacles.end());
  episode_.steps.reserve(env.config().max_steps + 1);
  Append(env, nullptr);
}

void EpisodeRecorder::Record(const hybrid::UavNavEnv& env,
                             const hybrid::SupervisorDecision* decision) {
  Append(env, decision);
}

void EpisodeRecorder::Append(const hybrid::UavNavEnv& env,
                             const hybrid::SupervisorDecision* decision) {
  RecordedStep s;
  s.time_s = env.time();
  s.position_m = env.position();
  s.velocity_mps = env.velocity();
  s.clearance_m = env.min_clearance();
  if (decision && decision->supervising()) {
    s.trigger = decision->trigger;
    s.maneuver = decision->maneuver;
  }
  s.obstacle_positions_m.reserve(episode_.moving_obstacles.size());
  for (int i : episode_.moving_obstacles)
    s.obstacle_positions_m.push_back(env.world().ObstaclePosition(i));
  episode_.steps.push_back(std::move(s));
}

EpisodeRecording EpisodeRecorder::Finish(const hybrid::UavNavEnv& env) {
  episode_.outcome = env.episode_info().outcome;
  episode_.episode_return = env.episode_info().episode_return;
  EpisodeRecording out = std::move(episode_);
  episode_ = EpisodeRecording{};
  return out;
}

nlohmann::ordered_json ToJson(const Recording& rec) {
  Json j;
  j["format"] = kRecordingFormat;
  j["version"] = rec.version;
  j["units"] = {{"length", "mm"}, {"time", "ms"}, {"velocity", "mm/s"}};
  Json s;
  s["name"] = rec.scenario_name;
  s["bounds_min"] = MilliVector(rec.bounds_min_m);
  s["bounds_max"] = MilliVector(rec.bounds_max_m);
  s["min_altitude"] = Milli(rec.min_altitude_m);
  s["start"] = MilliVector(rec.start_m);
  s["goal"] = MilliVector(rec.goal_m);
  s["uav_radius"] = Milli(rec.uav_radius_m);
  s["safety_distance"] = Milli(rec.safety_distance_m);
  s["success_radius"] = Milli(rec.success_radius_m);
  Json obstacles = Json::array();
  for (const RecordedObstacle& o : rec.obstacles) {
    Json jo;
    jo["name"] = o.name;
    jo["shape"] = geometry::ToString(o.shape.type);
    jo["size"] = ShapeSize(o.shape);
    jo["rotation"] = Json::array({Micro(o.rotation.w()), Micro(o.rotation.x()),
                                  Micro(o.rotation.y()), Micro(o.rotation.z())});
    jo["dynamic"] = o.dynamic;
    jo["trajectory"] = o.trajectory;
    jo["position"] = MilliVector(o.position_m);
    jo["period"] = Milli(o.period_s);
    jo["path"] = MilliPath(o.path_m);
    obstacles.push_back(std::move(jo));
  }
  s["obstacles"] = std::move(obstacles);
  j["scenario"] = std::move(s);
  j["reference_path"] = MilliPath(rec.reference_path_m);
  Json maneuvers = Json::array(), triggers = Json::array();
  for (int k = 0; k < hybrid::kNumManeuvers; ++k)
    maneuvers.push_back(ToString(static_cast<hybrid::Maneuver>(k)));
  for (int k = 0; k < 5; ++k) triggers.push_back(ToString(static_cast<hybrid::Trigger>(k)));
  j["maneuvers"] = std::move(maneuvers);
  j["triggers"] = std::move(triggers);
  Json episodes = Json::array();
  for (const EpisodeRecording& e : rec.episodes) {
    Json je;
    je["method"] = e.method;
    je["seed"] = e.seed;
    je["outcome"] = ToString(e.outcome);
    je["return"] = std::round(1000.0 * e.episode_return) / 1000.0;
    je["steps"] = static_cast<int64_t>(e.steps.size()) - 1;
    je["moving_obstacles"] = e.moving_obstacles;
    Json t = Json::array(), p = Json::array(), v = Json::array(), c = Json::array();
    Json trigger = Json::array(), maneuver = Json::array(), op = Json::array();
    for (const RecordedStep& st : e.steps) {
      t.push_back(Milli(st.time_s));
      AppendMilli(st.position_m, &p);
      AppendMilli(st.velocity_mps, &v);
      c.push_back(std::isfinite(st.clearance_m) ? Json(Milli(st.clearance_m)) : Json(nullptr));
      trigger.push_back(static_cast<int>(st.trigger));
      maneuver.push_back(st.trigger == hybrid::Trigger::kNone ? -1 : static_cast<int>(st.maneuver));
      for (const Eigen::Vector3d& q : st.obstacle_positions_m) AppendMilli(q, &op);
    }
    je["t"] = std::move(t);
    je["p"] = std::move(p);
    je["v"] = std::move(v);
    je["c"] = std::move(c);
    je["trigger"] = std::move(trigger);
    je["maneuver"] = std::move(maneuver);
    je["obstacles"] = std::move(op);
    episodes.push_back(std::move(je));
  }
  j["episodes"] = std::move(episodes);
  return j;
}

Recording RecordingFromJson(const nlohmann::json& j, const std::string& source) {
  const Reader r(source);
  if (!j.is_object()) r.Fail("(top level)", "expected an object, got " + Reader::Text(j));
  if (r.String(j, "format", "") != kRecordingFormat) {
    r.Fail("format",
           "expected '" + std::string(kRecordingFormat) + "', got " + Reader::Text(j["format"]));
  }
  Recording rec;
  const int64_t version = r.Integer(j, "version", "");
  if (version != kRecordingVersion) {
    r.Fail("version", "this build reads version " + std::to_string(kRecordingVersion) + ", got " +
                          std::to_string(version));
  }
  rec.version = kRecordingVersion;
  const nlohmann::json& s = r.Get(j, "scenario", "");
  rec.scenario_name = r.String(s, "name", "scenario");
  rec.bounds_min_m = r.Vector(s, "bounds_min", "scenario");
  rec.bounds_max_m = r.Vector(s, "bounds_max", "scenario");
  rec.min_altitude_m = r.MilliValue(s, "min_altitude", "scenario");
  rec.start_m = r.Vector(s, "start", "scenario");
  rec.goal_m = r.Vector(s, "goal", "scenario");
  rec.uav_radius_m = r.MilliValue(s, "uav_radius", "scenario");
  rec.safety_distance_m = r.MilliValue(s, "safety_distance", "scenario");
  rec.success_radius_m = r.MilliValue(s, "success_radius", "scenario");
  const nlohmann::json& obstacles = r.Get(s, "obstacles", "scenario");
  if (!obstacles.is_array()) r.Fail("scenario.obstacles", "expected an array");
  for (size_t k = 0; k < obstacles.size(); ++k) {
    const std::string path = "scenario.obstacles[" + std::to_string(k) + "]";
    const nlohmann::json& o = obstacles[k];
    RecordedObstacle ro;
    ro.name = r.String(o, "name", path);
    ro.shape = ParseShape(r, o, path);
    const nlohmann::json& q = r.Get(o, "rotation", path);
    if (!q.is_array() || q.size() != 4 ||
        !std::all_of(q.begin(), q.end(), [](const nlohmann::json& x) { return x.is_number(); })) {
      r.Fail(path + ".rotation", "expected [w, x, y, z], got " + Reader::Text(q));
    }
    ro.rotation = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                     q[3].get<double>());
    ro.dynamic = r.Bool(o, "dynamic", path);
    ro.trajectory = r.String(o, "trajectory", path);
    ro.position_m = r.Vector(o, "position", path);
    ro.period_s = r.MilliValue(o, "period", path);
    ro.path_m = ToPoints(r.Milli(o, "path", path, -1, 3));
    rec.obstacles.push_back(std::move(ro));
  }
  rec.reference_path_m = ToPoints(r.Milli(j, "reference_path", "", -1, 3));
  const nlohmann::json& episodes = r.Get(j, "episodes", "");
  if (!episodes.is_array()) r.Fail("episodes", "expected an array, got " + Reader::Text(episodes));
  const long long num_obstacles = static_cast<long long>(rec.obstacles.size());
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

void SaveRecording(const Recording& recording, const std::string& path) {
  core::WriteFileAtomically(path, ToJson(recording).dump() + "\n");
}

}  // namespace uavnav::experiments
