#include "uavnav/ros/input_checks.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "uavnav/core/config_error.h"

namespace uavnav::ros {
namespace {

bool Finite(const Eigen::Quaterniond& q) { return q.coeffs().allFinite(); }

bool UnitQuaternion(const Eigen::Quaterniond& q) { return std::abs(q.norm() - 1.0) <= 1e-3; }

std::string Vec(const Eigen::Vector3d& v) {
  return "(" + core::FormatNumber(v.x()) + ", " + core::FormatNumber(v.y()) + ", " +
         core::FormatNumber(v.z()) + ")";
}

std::string Quoted(const std::string& text) {
  return "'" + core::EscapeControlCharacters(text) + "'";
}

std::string MarkerProblem(const ObstacleMarker& m, const FrameNames& frames) {
  if (!std::isfinite(m.stamp_s) || !m.position.allFinite() || !Finite(m.orientation) ||
      !m.scale.allFinite() || !m.velocity.allFinite()) {
    return "has a NaN or Inf entry";
  }
  if (m.frame_id != frames.map) {
    return "frame " + Quoted(m.frame_id) + " is not the map frame " + Quoted(frames.map);
  }
  if (m.stamp_s <= 0) return "has no stamp";
  if (m.type != kMarkerSphere && m.type != kMarkerCube && m.type != kMarkerCylinder) {
    return "type " + std::to_string(m.type) + " is not SPHERE (2), CUBE (1) or CYLINDER (3)";
  }
  if ((m.scale.array() <= 0).any()) return "scale " + Vec(m.scale) + " must be > 0";
  if (!UnitQuaternion(m.orientation)) return "orientation is not a unit quaternion";
  return "";
}

}  // namespace

std::string OdometryProblem(const OdometryInput& o, const FrameNames& frames) {
  if (!std::isfinite(o.stamp_s) || !o.position.allFinite() || !Finite(o.orientation) ||
      !o.linear_velocity.allFinite()) {
    return "odometry has a NaN or Inf entry";
  }
  if (o.stamp_s <= 0) return "odometry has no stamp";
  if (o.frame_id != frames.map) {
    return "odometry frame " + Quoted(o.frame_id) + " is not the map frame " + Quoted(frames.map);
  }
  if (o.child_frame_id != frames.base && o.child_frame_id != frames.map) {
    return "odometry child frame " + Quoted(o.child_frame_id) + " is neither the base frame " +
           Quoted(frames.base) + " nor the map frame";
  }
  if (!UnitQuaternion(o.orientation)) return "odometry orientation is not a unit quaternion";
  return "";
}

Eigen::Vector3d MapVelocity(const OdometryInput& o, const FrameNames& frames) {
  if (o.child_frame_id == frames.map) return o.linear_velocity;
  return o.orientation.normalized() * o.linear_velocity;
}

std::string GoalProblem(const GoalInput& goal, const FrameNames& frames, const geometry::World& map,
                        const hybrid::FlightVolume& volume) {
  if (!std::isfinite(goal.stamp_s) || !goal.position.allFinite() || !Finite(goal.orientation)) {
    return "goal has a NaN or Inf entry";
  }
  if (goal.frame_id != frames.map) {
    return "goal frame " + Quoted(goal.frame_id) + " is not the map frame " + Quoted(frames.map);
  }
  const Eigen::Vector3d& p = goal.position;
  if ((p.array() < volume.min.array()).any() || (p.array() > volume.max.array()).any()) {
    return "goal " + Vec(p) + " is outside the map's flight volume " + Vec(volume.min) + " - " +
           Vec(volume.max);
  }
  const auto& obstacles = map.scenario().obstacles();
  for (int i : map.active()) {
    if (obstacles[i].dynamic) continue;
    const double clearance = map.ClearanceTo(i, p).distance_m;
    if (clearance <= 0) {
      return "goal " + Vec(p) + " is inside static obstacle " + Quoted(obstacles[i].name) +
             " (clearance " + core::FormatNumber(clearance) + " m)";
    }
  }
  return "";
}

std::string SnapshotProblem(const ObstacleSnapshot& snapshot, const FrameNames& frames) {
  std::set<std::pair<std::string, int>> seen;
  for (size_t k = 0; k < snapshot.markers.size(); ++k) {
    const ObstacleMarker& m = snapshot.markers[k];
    const std::string where = "markers[" + std::to_string(k) + "]: ";
    if (m.action == kMarkerDeleteAll && k == 0) {
      if (!std::isfinite(m.stamp_s)) return where + "has a NaN or Inf stamp";
      if (m.frame_id != frames.map) {
        return where + "frame " + Quoted(m.frame_id) + " is not the map frame " +
               Quoted(frames.map);
      }
      continue;
    }
    if (m.action != kMarkerAdd) {
      return where + "action " + std::to_string(m.action) +
             " is not ADD (0) (DELETEALL (3) may only open the array)";
    }
    if (std::string problem = MarkerProblem(m, frames); !problem.empty()) return where + problem;
    if (!seen.emplace(m.ns, m.id).second) {
      return where + "ns " + Quoted(m.ns) + " id " + std::to_string(m.id) + " appears twice";
    }
  }
  return "";
}

double SnapshotStamp(const ObstacleSnapshot& snapshot) {
  const auto& markers = snapshot.markers;
  if (!markers.empty() && markers[0].action == kMarkerDeleteAll && markers[0].stamp_s > 0) {
    return markers[0].stamp_s;
  }
  double newest = 0.0;
  for (const ObstacleMarker& m : markers) {
    if (m.action == kMarkerAdd) newest = std::max(newest, m.stamp_s);
  }
  return newest > 0 ? newest : snapshot.receipt_s;
}

geometry::Shape MarkerShape(const ObstacleMarker& m) {
  geometry::Shape shape;
  if (m.type == kMarkerCube) {
    shape.type = geometry::ShapeType::kBox;
    shape.box_size_m = m.scale;
  } else if (m.type == kMarkerCylinder) {
    shape.type = geometry::ShapeType::kCylinder;
    shape.radius_m = 0.5 * std::max(m.scale.x(), m.scale.y());
    shape.height_m = m.scale.z();
  } else {
    shape.type = geometry::ShapeType::kSphere;
    shape.radius_m = 0.5 * m.scale.maxCoeff();
  }
  return shape;
}

}  // namespace uavnav::ros
