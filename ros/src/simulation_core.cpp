#include "uavnav/ros/simulation_core.h"

#include <utility>

namespace uavnav::ros {

hybrid::EnvConfig PhysicsStepConfig(hybrid::EnvConfig env) {
  env.max_steps *= env.action_repeat;
  env.action_repeat = 1;
  return env;
}

SimulationCore::SimulationCore(std::shared_ptr<const geometry::Scenario> scenario,
                               const hybrid::EnvConfig& env)
    : env_(std::move(scenario), PhysicsStepConfig(env)) {}

void SimulationCore::Reset(uint64_t seed) { env_.Reset(seed); }

void SimulationCore::Step(const Eigen::Vector3d& velocity_mps, bool emergency_limits) {
  env_.StepVelocityCommand(velocity_mps,
                           emergency_limits ? env_.emergency_limits() : env_.policy_limits());
}

OdometryInput SimulationCore::Odometry(const FrameNames& frames, double stamp_s) const {
  const hybrid::PerceivedState& seen = env_.perception();
  OdometryInput odometry;
  odometry.stamp_s = stamp_s;
  odometry.frame_id = frames.map;
  odometry.child_frame_id = frames.base;
  odometry.position = seen.position;
  odometry.linear_velocity = seen.velocity;
  return odometry;
}

ObstacleSnapshot SimulationCore::Obstacles(const FrameNames& frames, double stamp_s) const {
  const hybrid::PerceivedState& seen = env_.perception();
  const auto& obstacles = env_.scenario().obstacles();
  ObstacleSnapshot snapshot;
  snapshot.receipt_s = stamp_s;
  ObstacleMarker open;
  open.stamp_s = stamp_s;
  open.frame_id = frames.map;
  open.ns = "uavnav_sim";
  open.action = kMarkerDeleteAll;
  snapshot.markers.push_back(open);
  for (const geometry::TrackedObstacle& t : seen.tracks) {
    const geometry::Obstacle& o = obstacles[t.obstacle];
    ObstacleMarker m;
    m.stamp_s = stamp_s - t.age_s;
    m.frame_id = frames.map;
    m.ns = "uavnav_sim";
    m.id = t.obstacle;
    m.name = o.name;
    switch (o.shape.type) {
      case geometry::ShapeType::kSphere:
        m.type = kMarkerSphere;
        m.scale = Eigen::Vector3d::Constant(2.0 * o.shape.radius_m);
        break;
      case geometry::ShapeType::kBox:
        m.type = kMarkerCube;
        m.scale = o.shape.box_size_m;
        break;
      case geometry::ShapeType::kCylinder:
        m.type = kMarkerCylinder;
        m.scale = Eigen::Vector3d(2.0 * o.shape.radius_m, 2.0 * o.shape.radius_m, o.shape.height_m);
        break;
      case geometry::ShapeType::kMesh:  // map files are static: never a track; its box
      case geometry::ShapeType::kBoxSet:
        m.type = kMarkerCube;
        m.scale = 2.0 * o.shape.WorldHalfExtents(Eigen::Matrix3d::Identity());
        break;
    }
    m.position = t.center;
    m.orientation = Eigen::Quaterniond(o.rotation);
    m.has_velocity = true;
    m.velocity = t.velocity;
    snapshot.markers.push_back(m);
  }
  return snapshot;
}

GoalInput SimulationCore::Goal(const FrameNames& frames, double stamp_s) const {
  GoalInput goal;
  goal.stamp_s = stamp_s;
  goal.frame_id = frames.map;
  goal.position = env_.goal();
  return goal;
}

}  // namespace uavnav::ros
