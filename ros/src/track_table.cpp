#include "uavnav/ros/track_table.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "uavnav/core/config_error.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/ros/input_checks.h"

namespace uavnav::ros {
namespace {

constexpr double kSizeResolutionM = 0.01;
constexpr double kRadToDeg = 180.0 / M_PI;

// v rounded up to the resolution (a value already on the grid stays).
double RoundUp(double v) { return std::ceil(v / kSizeResolutionM - 1e-6) * kSizeResolutionM; }

// Roll, pitch, yaw in degrees of R = Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Vector3d RpyDegrees(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw) * kRadToDeg;
}

bool SameShape(const geometry::Shape& a, const geometry::Shape& b, double tolerance) {
  if (a.type != b.type) return false;
  switch (a.type) {
    case geometry::ShapeType::kSphere:
      return std::abs(a.radius_m - b.radius_m) <= tolerance;
    case geometry::ShapeType::kBox:
      return (a.box_size_m - b.box_size_m).cwiseAbs().maxCoeff() <= tolerance;
    case geometry::ShapeType::kCylinder:
      return std::abs(a.radius_m - b.radius_m) <= tolerance &&
             std::abs(a.height_m - b.height_m) <= tolerance;
    case geometry::ShapeType::kMesh:
      return a.mesh == b.mesh;
    case geometry::ShapeType::kBoxSet:
      return a.boxes == b.boxes;
  }
  return false;
}

std::string Key(const ObstacleMarker& m) { return m.ns + "#" + std::to_string(m.id); }

YAML::Node Vector(const Eigen::Vector3d& v) {
  YAML::Node node(YAML::NodeType::Sequence);
  node.SetStyle(YAML::EmitterStyle::Flow);
  for (int i = 0; i < 3; ++i) node.push_back(v[i]);
  return node;
}

}  // namespace

TrackTable::TrackTable(std::shared_ptr<const geometry::Scenario> base, double uav_radius_m,
                       int max_slots)
    : base_(std::move(base)), uav_radius_m_(uav_radius_m), max_slots_(max_slots) {
  if (!base_) throw core::ConfigError("TrackTable", "base", "must not be null");
  if (!(uav_radius_m >= 0)) {
    throw core::ConfigError("TrackTable", "uav_radius",
                            "must be >= 0, got " + core::FormatNumber(uav_radius_m));
  }
  if (max_slots < 1) {
    throw core::ConfigError("TrackTable", "max_slots",
                            "must be >= 1, got " + std::to_string(max_slots));
  }
  const auto& obstacles = base_->obstacles();
  for (int i = 0; i < static_cast<int>(obstacles.size()); ++i) {
    if (obstacles[i].dynamic) named_.emplace(obstacles[i].name, i);
  }
  map_ = std::make_unique<geometry::World>(base_, uav_radius_m_);
}

int TrackTable::FindFreeSlot(const SlotShape& shape, const std::vector<bool>& used) const {
  const int base_count = static_cast<int>(base_->obstacles().size());
  for (int k = 0; k < static_cast<int>(extra_.size()); ++k) {
    if (used[base_count + k]) continue;
    if (SameShape(extra_[k].shape, shape.shape, 0.0) &&
        (extra_[k].rpy_deg - shape.rpy_deg).cwiseAbs().maxCoeff() <= 1e-9) {
      return base_count + k;
    }
  }
  return -1;
}

MapChange TrackTable::Update(const ObstacleSnapshot& snapshot) {
  const auto& base_obstacles = base_->obstacles();
  const int base_count = static_cast<int>(base_obstacles.size());
  std::map<std::string, int> previous;
  for (const Track& t : tracks_) previous.emplace(t.key, t.obstacle);

  std::vector<const ObstacleMarker*> markers;
  for (const ObstacleMarker& m : snapshot.markers) {
    if (m.action == kMarkerAdd) markers.push_back(&m);
  }
  const int n = static_cast<int>(markers.size());
  std::vector<int> slot(n, -1);
  std::vector<SlotShape> shapes(n);
  std::vector<bool> used(base_count + extra_.size(), false);

  // 1. The map's own moving obstacles, by name and shape (their exact shape is the map's).
  for (int k = 0; k < n; ++k) {
    const ObstacleMarker& m = *markers[k];
    const auto found = named_.find(m.name);
    if (m.name.empty() || found == named_.end() || used[found->second]) continue;
    const geometry::Obstacle& o = base_obstacles[found->second];
    const Eigen::Matrix3d rotation = m.orientation.normalized().toRotationMatrix();
    if (SameShape(o.shape, MarkerShape(m), 1e-6) &&
        (rotation - o.rotation).cwiseAbs().maxCoeff() <= 1e-6) {
      slot[k] = found->second;
      used[found->second] = true;
    }
  }
  // 2. Unnamed: the slot the track had, else a free one of the same shape, else a new one.
  for (int k = 0; k < n; ++k) {
    if (slot[k] >= 0) continue;
    geometry::Shape shape = MarkerShape(*markers[k]);
    shape.radius_m = RoundUp(shape.radius_m);
    shape.height_m = RoundUp(shape.height_m);
    for (int i = 0; i < 3; ++i) shape.box_size_m[i] = RoundUp(shape.box_size_m[i]);
    shapes[k] = {shape, RpyDegrees(markers[k]->orientation)};
    const auto had = previous.find(Key(*markers[k]));
    if (had != previous.end() && had->second >= base_count && !used[had->second] &&
        had->second - base_count < static_cast<int>(extra_.size())) {
      const SlotShape& s = extra_[had->second - base_count];
      if (SameShape(s.shape, shapes[k].shape, 0.0) &&
          (s.rpy_deg - shapes[k].rpy_deg).cwiseAbs().maxCoeff() <= 1e-9) {
        slot[k] = had->second;
        used[slot[k]] = true;
      }
    }
  }
  MapChange change = MapChange::kNone;
  for (int k = 0; k < n; ++k) {
    if (slot[k] >= 0) continue;
    slot[k] = FindFreeSlot(shapes[k], used);
    if (slot[k] < 0) {
      extra_.push_back(shapes[k]);
      used.push_back(true);
      slot[k] = base_count + static_cast<int>(extra_.size()) - 1;
      change = MapChange::kGrown;
    } else {
      used[slot[k]] = true;
    }
  }
  if (static_cast<int>(extra_.size()) > max_slots_) {
    // Too many shapes seen: keep only those of this snapshot, in marker order.
    extra_.clear();
    for (int k = 0; k < n; ++k) {
      if (slot[k] < base_count) continue;
      extra_.push_back(shapes[k]);
      slot[k] = base_count + static_cast<int>(extra_.size()) - 1;
    }
    change = MapChange::kCompacted;
  }
  if (change != MapChange::kNone) Rebuild();

  tracks_.clear();
  for (int k = 0; k < n; ++k) {
    const ObstacleMarker& m = *markers[k];
    tracks_.push_back({slot[k], m.position, m.has_velocity ? m.velocity : Eigen::Vector3d::Zero(),
                       m.stamp_s, Key(m)});
  }
  std::sort(tracks_.begin(), tracks_.end(),
            [](const Track& a, const Track& b) { return a.obstacle < b.obstacle; });
  has_snapshot_ = true;
  stamp_s_ = SnapshotStamp(snapshot);
  return change;
}

void TrackTable::Rebuild() {
  if (extra_.empty()) {
    map_ = std::make_unique<geometry::World>(base_, uav_radius_m_);
    return;
  }
  // The base as YAML (exact: 17 digits) with the slots appended as moving obstacles parked far
  // outside the bounds (never posed there: only tracks place them).
  YAML::Node root = YAML::Load(geometry::ScenarioToYaml(*base_));
  YAML::Node dynamic = root["dynamic_obstacles"];
  const Eigen::Vector3d parked = base_->bounds_max() + Eigen::Vector3d::Constant(1000.0);
  for (size_t k = 0; k < extra_.size(); ++k) {
    const geometry::Shape& shape = extra_[k].shape;
    YAML::Node o;
    o["name"] = "uavnav_track_slot_" + std::to_string(k);
    o["shape"] = geometry::ToString(shape.type);
    if (shape.type == geometry::ShapeType::kBox) {
      o["size"] = Vector(shape.box_size_m);
    } else {
      o["radius"] = shape.radius_m;
    }
    if (shape.type == geometry::ShapeType::kCylinder) o["height"] = shape.height_m;
    if (!extra_[k].rpy_deg.isZero()) o["rpy"] = Vector(extra_[k].rpy_deg);
    YAML::Node trajectory;
    trajectory["type"] = "static";
    trajectory["position"] = Vector(parked + Eigen::Vector3d(10.0 * k, 0, 0));
    o["trajectory"] = trajectory;
    dynamic.push_back(o);
  }
  root["dynamic_obstacles"] = dynamic;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  auto scenario = std::make_shared<const geometry::Scenario>(
      geometry::Scenario::FromYaml(out.c_str(), base_->name() + " with tracked shapes"));
  map_ = std::make_unique<geometry::World>(std::move(scenario), uav_radius_m_);
}

void TrackTable::TracksAt(double t_s, std::vector<geometry::TrackedObstacle>* out) const {
  out->clear();
  for (const Track& t : tracks_) {
    const double ahead = t_s - t.stamp_s;
    out->push_back({t.obstacle, t.center + ahead * t.velocity, t.velocity, std::max(0.0, ahead)});
  }
}

}  // namespace uavnav::ros
