#include "message_conversion.h"

#include <cmath>
#include <cstdio>

#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/triangle_mesh.h"
#include "uavnav/hybrid/safety_supervisor.h"

namespace uavnav::ros {
namespace {

Eigen::Vector3d Vector(const geometry_msgs::Point& p) { return {p.x, p.y, p.z}; }
Eigen::Vector3d Vector(const geometry_msgs::Vector3& v) { return {v.x, v.y, v.z}; }
Eigen::Quaterniond Quaternion(const geometry_msgs::Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

geometry_msgs::Quaternion QuaternionOf(const Eigen::Quaterniond& q) {
  geometry_msgs::Quaternion m;
  m.w = q.w();
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  return m;
}

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

diagnostic_msgs::KeyValue Pair(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}

}  // namespace

geometry_msgs::Point ToPoint(const Eigen::Vector3d& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

OdometryInput FromMessage(const nav_msgs::Odometry& m) {
  OdometryInput o;
  o.stamp_s = m.header.stamp.toSec();
  o.frame_id = m.header.frame_id;
  o.child_frame_id = m.child_frame_id;
  o.position = Vector(m.pose.pose.position);
  o.orientation = Quaternion(m.pose.pose.orientation);
  o.linear_velocity = Vector(m.twist.twist.linear);
  return o;
}

ObstacleSnapshot FromMessage(const visualization_msgs::MarkerArray& message, double receipt_s) {
  ObstacleSnapshot snapshot;
  snapshot.receipt_s = receipt_s;
  snapshot.markers.reserve(message.markers.size());
  for (const visualization_msgs::Marker& m : message.markers) {
    ObstacleMarker o;
    o.stamp_s = m.header.stamp.toSec();
    o.frame_id = m.header.frame_id;
    o.ns = m.ns;
    o.id = m.id;
    o.type = m.type;
    o.action = m.action;
    o.position = Vector(m.pose.position);
    o.orientation = Quaternion(m.pose.orientation);
    o.scale = Vector(m.scale);
    o.has_velocity = !m.points.empty();
    if (o.has_velocity) o.velocity = Vector(m.points[0]);
    o.name = m.text;
    snapshot.markers.push_back(std::move(o));
  }
  return snapshot;
}

GoalInput FromMessage(const geometry_msgs::PoseStamped& m) {
  GoalInput g;
  g.stamp_s = m.header.stamp.toSec();
  g.frame_id = m.header.frame_id;
  g.position = Vector(m.pose.position);
  g.orientation = Quaternion(m.pose.orientation);
  return g;
}

nav_msgs::Odometry ToMessage(const OdometryInput& o, const ::ros::Time& stamp) {
  nav_msgs::Odometry m;
  m.header.stamp = stamp;
  m.header.frame_id = o.frame_id;
  m.child_frame_id = o.child_frame_id;
  m.pose.pose.position = ToPoint(o.position);
  m.pose.pose.orientation = QuaternionOf(o.orientation);
  m.twist.twist.linear.x = o.linear_velocity.x();
  m.twist.twist.linear.y = o.linear_velocity.y();
  m.twist.twist.linear.z = o.linear_velocity.z();
  return m;
}

visualization_msgs::MarkerArray ToMessage(const ObstacleSnapshot& snapshot,
                                          const ::ros::Time& stamp) {
  visualization_msgs::MarkerArray message;
  const double reference = snapshot.receipt_s;
  for (const ObstacleMarker& o : snapshot.markers) {
    visualization_msgs::Marker m;
    // Markers measured earlier than the snapshot (a track's age) keep that offset.
    const double behind = reference - o.stamp_s;
    m.header.stamp = behind > 0 ? stamp - ::ros::Duration(behind) : stamp;
    m.header.frame_id = o.frame_id;
    m.ns = o.ns;
    m.id = o.id;
    m.type = o.type;
    m.action = o.action;
    m.pose.position = ToPoint(o.position);
    m.pose.orientation = QuaternionOf(o.orientation);
    m.scale.x = o.scale.x();
    m.scale.y = o.scale.y();
    m.scale.z = o.scale.z();
    m.color.r = 1.0f;
    m.color.g = 0.45f;
    m.color.b = 0.1f;
    m.color.a = 0.8f;
    if (o.has_velocity) m.points.push_back(ToPoint(o.velocity));
    m.text = o.name;
    message.markers.push_back(std::move(m));
  }
  return message;
}

geometry_msgs::PoseStamped ToMessage(const GoalInput& g, const ::ros::Time& stamp) {
  geometry_msgs::PoseStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = g.frame_id;
  m.pose.position = ToPoint(g.position);
  m.pose.orientation = QuaternionOf(g.orientation);
  return m;
}

geometry_msgs::TwistStamped CommandMessage(const NavigationCommand& command,
                                           const std::string& frame, const ::ros::Time& stamp) {
  geometry_msgs::TwistStamped m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.twist.linear.x = command.velocity_mps.x();
  m.twist.linear.y = command.velocity_mps.y();
  m.twist.linear.z = command.velocity_mps.z();
  return m;
}

diagnostic_msgs::DiagnosticArray StatusMessage(const NavigationCommand& c, const ::ros::Time& stamp,
                                               int mission, long refused,
                                               const std::string& last_refusal, double decide_us,
                                               double in_node_us, double input_age_us) {
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = stamp;
  diagnostic_msgs::DiagnosticStatus s;
  const bool warn = c.mode == NavigationMode::kEmergency || c.mode == NavigationMode::kHolding;
  s.level = c.decision.fallback ? diagnostic_msgs::DiagnosticStatus::ERROR
            : warn              ? diagnostic_msgs::DiagnosticStatus::WARN
                                : diagnostic_msgs::DiagnosticStatus::OK;
  s.name = "uavnav_node";
  s.hardware_id = "uavnav";
  s.message = ToString(c.mode) + (c.reason.empty() ? "" : ": " + c.reason);
  const bool supervising = c.decision.supervising();
  s.values = {
      Pair("mode", ToString(c.mode)),
      Pair("reason", c.reason),
      Pair("limits", c.emergency_limits ? "emergency" : "policy"),
      Pair("velocity_command", Number(c.velocity_mps.x()) + " " + Number(c.velocity_mps.y()) + " " +
                                   Number(c.velocity_mps.z())),
      Pair("clearance_m", Number(c.clearance_m)),
      Pair("goal_distance_m", Number(c.goal_distance_m)),
      Pair("trigger", hybrid::ToString(c.decision.trigger)),
      Pair("maneuver", supervising ? hybrid::ToString(c.decision.maneuver) : "none"),
      Pair("fallback", c.decision.fallback ? "true" : "false"),
      Pair("tracks", std::to_string(c.tracks)),
      Pair("proposed", c.proposed ? "true" : "false"),
      Pair("mission", std::to_string(mission)),
      Pair("refused", std::to_string(refused)),
      Pair("last_refusal", last_refusal),
      Pair("decide_us", Number(decide_us)),
      Pair("in_node_us", Number(in_node_us)),
      Pair("input_age_us", Number(input_age_us))};
  array.status.push_back(std::move(s));
  return array;
}

std::string StatusValue(const diagnostic_msgs::DiagnosticArray& status, const std::string& key) {
  if (status.status.empty()) return "";
  for (const diagnostic_msgs::KeyValue& kv : status.status[0].values) {
    if (kv.key == key) return kv.value;
  }
  return "";
}

void AppendStaticMarkers(const geometry::Scenario& map, const std::string& frame,
                         const ::ros::Time& stamp, visualization_msgs::MarkerArray* out) {
  for (int i = 0; i < map.num_static(); ++i) {
    const geometry::Obstacle& o = map.obstacles()[i];
    visualization_msgs::Marker m;
    m.header.stamp = stamp;
    m.header.frame_id = frame;
    m.ns = "map";
    m.id = i;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.position = ToPoint(o.trajectory.Position(0.0));
    m.pose.orientation = QuaternionOf(Eigen::Quaterniond(o.rotation));
    switch (o.shape.type) {
      case geometry::ShapeType::kSphere:
        m.type = visualization_msgs::Marker::SPHERE;
        m.scale.x = m.scale.y = m.scale.z = 2.0 * o.shape.radius_m;
        break;
      case geometry::ShapeType::kBox:
        m.type = visualization_msgs::Marker::CUBE;
        m.scale.x = o.shape.box_size_m.x();
        m.scale.y = o.shape.box_size_m.y();
        m.scale.z = o.shape.box_size_m.z();
        break;
      case geometry::ShapeType::kCylinder:
        m.type = visualization_msgs::Marker::CYLINDER;
        m.scale.x = m.scale.y = 2.0 * o.shape.radius_m;
        m.scale.z = o.shape.height_m;
        break;
      case geometry::ShapeType::kMesh:
        // A map file's mesh chunk: its triangles, local frame (the pose above places them).
        m.type = visualization_msgs::Marker::TRIANGLE_LIST;
        m.scale.x = m.scale.y = m.scale.z = 1.0;
        if (o.shape.mesh) {
          for (const Eigen::Vector3i& t : o.shape.mesh->triangles) {
            for (int k = 0; k < 3; ++k) m.points.push_back(ToPoint(o.shape.mesh->vertices[t[k]]));
          }
        }
        break;
      case geometry::ShapeType::kBoxSet:
        // An OctoMap chunk's boxes: their faces as triangles, local frame.
        m.type = visualization_msgs::Marker::TRIANGLE_LIST;
        m.scale.x = m.scale.y = m.scale.z = 1.0;
        if (o.shape.boxes) {
          static const int kFaces[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},
                                            {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},
                                            {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
          const geometry::BoxSet& set = *o.shape.boxes;
          for (size_t b = 0; b < set.centers.size(); ++b) {
            for (const auto& f : kFaces) {
              for (int k : f) {
                const Eigen::Vector3d corner(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
                m.points.push_back(ToPoint(set.centers[b] + set.halves[b].cwiseProduct(corner)));
              }
            }
          }
        }
        break;
    }
    m.color.r = m.color.g = m.color.b = 0.6f;
    m.color.a = 1.0f;
    out->markers.push_back(std::move(m));
  }
}

}  // namespace uavnav::ros
