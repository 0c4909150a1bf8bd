// The navigation node's message checks: each refusal's exact reason, the accepted cases from
// both sides of every limit, and the twist's frame.
#include "uavnav/ros/input_checks.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/perceived_state.h"

namespace uavnav::ros {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

OdometryInput GoodOdometry() {
  OdometryInput o;
  o.stamp_s = 12.5;
  o.frame_id = "map";
  o.child_frame_id = "base_link";
  o.position = {10, 10, 5};
  o.linear_velocity = {1, 0, 0};
  return o;
}

ObstacleMarker GoodMarker(int id) {
  ObstacleMarker m;
  m.stamp_s = 12.5;
  m.frame_id = "map";
  m.ns = "tracker";
  m.id = id;
  m.type = kMarkerSphere;
  m.scale = {2, 2, 2};
  m.position = {20, 20, 5};
  m.has_velocity = true;
  m.velocity = {0.5, 0, 0};
  return m;
}

// A 40 x 40 x 20 m area with one static sphere of radius 3 at (20, 20, 10).
std::shared_ptr<const geometry::Scenario> Area() {
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: area\nbounds: {min: [0, 0, 0], max: [40, 40, 20]}\nmin_altitude: 0.5\n"
      "start: [5, 5, 5]\ngoal: [35, 35, 5]\n"
      "static_obstacles:\n  - {name: ball, shape: sphere, radius: 3, position: [20, 20, 10]}\n",
      "area"));
}

TEST_CASE("odometry: accepted when finite, stamped, in the known frames, unit orientation") {
  const FrameNames frames;
  CHECK(OdometryProblem(GoodOdometry(), frames).empty());
  OdometryInput twist_in_map = GoodOdometry();
  twist_in_map.child_frame_id = "map";
  CHECK(OdometryProblem(twist_in_map, frames).empty());
  OdometryInput almost_unit = GoodOdometry();
  almost_unit.orientation = Eigen::Quaterniond(1.0009, 0, 0, 0);
  CHECK(OdometryProblem(almost_unit, frames).empty());
}

TEST_CASE("odometry: every refusal names its reason") {
  const FrameNames frames;
  OdometryInput o = GoodOdometry();
  o.position.y() = kNaN;
  CHECK(OdometryProblem(o, frames) == "odometry has a NaN or Inf entry");
  o = GoodOdometry();
  o.linear_velocity.z() = kInf;
  CHECK(OdometryProblem(o, frames) == "odometry has a NaN or Inf entry");
  o = GoodOdometry();
  o.orientation.x() = kNaN;
  CHECK(OdometryProblem(o, frames) == "odometry has a NaN or Inf entry");
  o = GoodOdometry();
  o.stamp_s = 0;
  CHECK(OdometryProblem(o, frames) == "odometry has no stamp");
  o = GoodOdometry();
  o.frame_id = "odom";
  CHECK(OdometryProblem(o, frames) == "odometry frame 'odom' is not the map frame 'map'");
  o = GoodOdometry();
  o.child_frame_id = "camera";
  CHECK(OdometryProblem(o, frames) ==
        "odometry child frame 'camera' is neither the base frame 'base_link' nor the map frame");
  o = GoodOdometry();
  o.orientation = Eigen::Quaterniond(1.0011, 0, 0, 0);
  CHECK(OdometryProblem(o, frames) == "odometry orientation is not a unit quaternion");
}

TEST_CASE("odometry: a twist in the base frame is turned into the map frame by the orientation") {
  const FrameNames frames;
  OdometryInput o = GoodOdometry();
  // Yawed by +90 degrees: the body's +x is the map's +y.
  o.orientation = Eigen::Quaterniond(std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4));
  o.linear_velocity = {2, 0, 0.5};
  const Eigen::Vector3d v = MapVelocity(o, frames);
  CHECK(v.x() == Approx(0).margin(1e-12));
  CHECK(v.y() == Approx(2).margin(1e-12));
  CHECK(v.z() == Approx(0.5).margin(1e-12));
  o.child_frame_id = "map";
  CHECK(MapVelocity(o, frames) == o.linear_velocity);
}

TEST_CASE("goal: refused outside the flight volume, below the floor or inside a static obstacle") {
  const auto area = Area();
  const geometry::World map(area, 0.3);
  const hybrid::FlightContext context = hybrid::FlightContext::For(hybrid::EnvConfig{}, *area);
  const FrameNames frames;
  GoalInput goal;
  goal.frame_id = "map";
  goal.position = {35, 35, 5};
  CHECK(GoalProblem(goal, frames, map, context.volume).empty());
  goal.position = {41, 35, 5};
  CHECK(GoalProblem(goal, frames, map, context.volume) ==
        "goal (41, 35, 5) is outside the map's flight volume (0, 0, 0.5) - (40, 40, 20)");
  goal.position = {35, 35, 0.4};
  CHECK(GoalProblem(goal, frames, map, context.volume) ==
        "goal (35, 35, 0.4) is outside the map's flight volume (0, 0, 0.5) - (40, 40, 20)");
  // The UAV sphere (0.3 m) at 3.2 m from the centre overlaps the 3 m ball; at 3.4 m it does not.
  goal.position = {23.2, 20, 10};
  CHECK(GoalProblem(goal, frames, map, context.volume)
            .rfind("goal (23.2, 20, 10) is inside static obstacle 'ball' (clearance -0.1", 0) == 0);
  goal.position = {23.4, 20, 10};
  CHECK(GoalProblem(goal, frames, map, context.volume).empty());
  goal.position = {35, 35, 5};
  goal.orientation.w() = kNaN;
  CHECK(GoalProblem(goal, frames, map, context.volume) == "goal has a NaN or Inf entry");
  goal.orientation.w() = 1;
  goal.frame_id = "world";
  CHECK(GoalProblem(goal, frames, map, context.volume) ==
        "goal frame 'world' is not the map frame 'map'");
}

TEST_CASE("obstacles: a snapshot is refused as a whole for any bad marker") {
  const FrameNames frames;
  ObstacleSnapshot s;
  ObstacleMarker open = GoodMarker(0);
  open.action = kMarkerDeleteAll;
  s.markers = {open, GoodMarker(1), GoodMarker(2)};
  CHECK(SnapshotProblem(s, frames).empty());
  CHECK(SnapshotProblem(ObstacleSnapshot{}, frames).empty());

  ObstacleSnapshot bad = s;
  bad.markers[2].velocity.x() = kNaN;
  CHECK(SnapshotProblem(bad, frames) == "markers[2]: has a NaN or Inf entry");
  bad = s;
  bad.markers[1].type = 0;  // ARROW
  CHECK(SnapshotProblem(bad, frames) ==
        "markers[1]: type 0 is not SPHERE (2), CUBE (1) or CYLINDER (3)");
  bad = s;
  bad.markers[1].scale.z() = 0;
  CHECK(SnapshotProblem(bad, frames) == "markers[1]: scale (2, 2, 0) must be > 0");
  bad = s;
  bad.markers[2].id = 1;
  CHECK(SnapshotProblem(bad, frames) == "markers[2]: ns 'tracker' id 1 appears twice");
  bad = s;
  bad.markers[1].frame_id = "odom";
  CHECK(SnapshotProblem(bad, frames) == "markers[1]: frame 'odom' is not the map frame 'map'");
  bad = s;
  bad.markers[2].action = kMarkerDeleteAll;
  CHECK(SnapshotProblem(bad, frames) ==
        "markers[2]: action 3 is not ADD (0) (DELETEALL (3) may only open the array)");
  bad = s;
  bad.markers[1].stamp_s = 0;
  CHECK(SnapshotProblem(bad, frames) == "markers[1]: has no stamp");
  bad = s;
  bad.markers[1].orientation = Eigen::Quaterniond(0.5, 0, 0, 0);
  CHECK(SnapshotProblem(bad, frames) == "markers[1]: orientation is not a unit quaternion");
}

TEST_CASE("obstacles: the snapshot's time and the markers' shapes") {
  ObstacleSnapshot s;
  s.receipt_s = 99;
  CHECK(SnapshotStamp(s) == 99);
  ObstacleMarker a = GoodMarker(1), b = GoodMarker(2);
  a.stamp_s = 10;
  b.stamp_s = 11;
  s.markers = {a, b};
  CHECK(SnapshotStamp(s) == 11);
  ObstacleMarker open = GoodMarker(0);
  open.action = kMarkerDeleteAll;
  open.stamp_s = 10.5;
  s.markers.insert(s.markers.begin(), open);
  CHECK(SnapshotStamp(s) == 10.5);

  ObstacleMarker m = GoodMarker(0);
  m.scale = {2, 3, 2.5};
  CHECK(MarkerShape(m).type == geometry::ShapeType::kSphere);
  CHECK(MarkerShape(m).radius_m == 1.5);
  m.type = kMarkerCylinder;
  CHECK(MarkerShape(m).type == geometry::ShapeType::kCylinder);
  CHECK(MarkerShape(m).radius_m == 1.5);
  CHECK(MarkerShape(m).height_m == 2.5);
  m.type = kMarkerCube;
  CHECK(MarkerShape(m).type == geometry::ShapeType::kBox);
  CHECK(MarkerShape(m).box_size_m == Eigen::Vector3d(2, 3, 2.5));
}

}  // namespace
}  // namespace uavnav::ros
