// Writing recordings: the JSON of docs/viewer.md, in integer millimetres and milliseconds.
#include <algorithm>
#include <cmath>
#include <map>

#include "uavnav/core/atomic_file.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/triangle_mesh.h"

namespace uavnav::experiments {
namespace {

using Json = nlohmann::ordered_json;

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
    case geometry::ShapeType::kMesh:
    case geometry::ShapeType::kBoxSet:
      return Json::array();  // its "vertices" and "triangles", or "boxes", instead
  }
  return Json::array();
}

// A scene's keys before its obstacles (the scenario's env radii go between them).
Json SceneHead(const RecordedScene& scene) {
  Json s;
  s["name"] = scene.name;
  s["bounds_min"] = MilliVector(scene.bounds_min_m);
  s["bounds_max"] = MilliVector(scene.bounds_max_m);
  s["min_altitude"] = Milli(scene.min_altitude_m);
  s["start"] = MilliVector(scene.start_m);
  s["goal"] = MilliVector(scene.goal_m);
  return s;
}

Json ObstaclesJson(const std::vector<RecordedObstacle>& obstacles) {
  Json out = Json::array();
  for (const RecordedObstacle& o : obstacles) {
    Json jo;
    jo["name"] = o.name;
    jo["shape"] = geometry::ToString(o.shape.type);
    jo["size"] = ShapeSize(o.shape);
    if (o.shape.type == geometry::ShapeType::kMesh && o.shape.mesh) {
      // A map file's mesh chunk: local vertices (millimetres, flat) and triangles (indices).
      Json vertices = Json::array();
      for (const Eigen::Vector3d& v : o.shape.mesh->vertices) AppendMilli(v, &vertices);
      Json triangles = Json::array();
      for (const Eigen::Vector3i& t : o.shape.mesh->triangles) {
        for (int k = 0; k < 3; ++k) triangles.push_back(t[k]);
      }
      jo["vertices"] = std::move(vertices);
      jo["triangles"] = std::move(triangles);
    }
    if (o.shape.type == geometry::ShapeType::kBoxSet && o.shape.boxes) {
      // An OctoMap's chunk: per box its centre and full edges, local frame (millimetres, flat).
      Json boxes = Json::array();
      for (size_t k = 0; k < o.shape.boxes->centers.size(); ++k) {
        AppendMilli(o.shape.boxes->centers[k], &boxes);
        AppendMilli(2.0 * o.shape.boxes->halves[k], &boxes);
      }
      jo["boxes"] = std::move(boxes);
    }
    jo["rotation"] = Json::array({Micro(o.rotation.w()), Micro(o.rotation.x()),
                                  Micro(o.rotation.y()), Micro(o.rotation.z())});
    jo["dynamic"] = o.dynamic;
    jo["trajectory"] = o.trajectory;
    jo["position"] = MilliVector(o.position_m);
    jo["period"] = Milli(o.period_s);
    jo["path"] = MilliPath(o.path_m);
    out.push_back(std::move(jo));
  }
  return out;
}

Json SceneJson(const RecordedScene& scene) {
  Json s = SceneHead(scene);
  s["obstacles"] = ObstaclesJson(scene.obstacles);
  return s;
}

// The distinct scenes of the episodes other than the recording's scenario, compared as written
// (millimetres), in order of first use; `index[i]` is episode i's entry, -1 for the scenario.
struct SceneTable {
  Json scenes = Json::array();
  std::vector<int> index;
};

SceneTable CollectScenes(const Recording& rec, const Json& scenario) {
  SceneTable table;
  const std::string own = scenario.dump();
  std::map<const RecordedScene*, int> seen;  // the same object again (a layout's seeds)
  std::map<std::string, int> by_text;
  for (const EpisodeRecording& e : rec.episodes) {
    int index = -1;
    if (e.scene) {
      const auto found = seen.find(e.scene.get());
      if (found != seen.end()) {
        index = found->second;
      } else {
        Json scene = SceneJson(*e.scene);
        std::string text = scene.dump();
        if (text != own) {
          const auto [at, added] = by_text.emplace(std::move(text), by_text.size());
          if (added) table.scenes.push_back(std::move(scene));
          index = at->second;
        }
        seen.emplace(e.scene.get(), index);
      }
    }
    table.index.push_back(index);
  }
  return table;
}

}  // namespace

nlohmann::ordered_json ToJson(const Recording& rec) {
  Json own = SceneJson(rec.scenario);
  const SceneTable table = CollectScenes(rec, own);
  // Version 2 only for what version 1 cannot hold.
  const bool version_two =
      !table.scenes.empty() ||
      std::any_of(rec.episodes.begin(), rec.episodes.end(),
                  [](const EpisodeRecording& e) { return !e.reference_path_m.empty(); });
  Json j;
  j["format"] = kRecordingFormat;
  j["version"] = version_two ? kRecordingVersion : kRecordingOldestVersion;
  if (!rec.uavnav_version.empty()) j["uavnav_version"] = rec.uavnav_version;
  j["units"] = {{"length", "mm"}, {"time", "ms"}, {"velocity", "mm/s"}};
  Json s = SceneHead(rec.scenario);
  s["uav_radius"] = Milli(rec.uav_radius_m);
  s["safety_distance"] = Milli(rec.safety_distance_m);
  s["success_radius"] = Milli(rec.success_radius_m);
  s["obstacles"] = std::move(own["obstacles"]);
  j["scenario"] = std::move(s);
  if (version_two) j["scenes"] = table.scenes;
  j["reference_path"] = MilliPath(rec.reference_path_m);
  Json maneuvers = Json::array(), triggers = Json::array();
  for (int k = 0; k < hybrid::kNumManeuvers; ++k)
    maneuvers.push_back(ToString(static_cast<hybrid::Maneuver>(k)));
  for (int k = 0; k < 5; ++k) triggers.push_back(ToString(static_cast<hybrid::Trigger>(k)));
  j["maneuvers"] = std::move(maneuvers);
  j["triggers"] = std::move(triggers);
  Json episodes = Json::array();
  for (size_t i = 0; i < rec.episodes.size(); ++i) {
    const EpisodeRecording& e = rec.episodes[i];
    Json je;
    je["method"] = e.method;
    je["seed"] = e.seed;
    if (version_two) {
      je["scene"] = table.index[i];
      je["reference_path"] = MilliPath(e.reference_path_m);
    }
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

void SaveRecording(const Recording& recording, const std::string& path) {
  core::WriteFileAtomically(path, ToJson(recording).dump() + "\n");
}

}  // namespace uavnav::experiments
