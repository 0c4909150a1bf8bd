// A bag-derived flight log as a recording: steps, tracks, status, outcome, and a round trip
// through the recording's JSON.
#include "uavnav/ros/flight_log.h"

#include <catch2/catch.hpp>
#include <memory>
#include <string>

#include "uavnav/experiments/recording.h"

namespace uavnav::ros {
namespace {

std::shared_ptr<const geometry::Scenario> Scene() {
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: scene\nbounds: {min: [0, 0, 0], max: [40, 40, 20]}\nstart: [5, 5, 5]\ngoal: [35, 5, "
      "5]\n"
      "static_obstacles:\n  - {name: post, shape: cylinder, radius: 1, height: 20, position: [20, "
      "15, 10]}\n"
      "dynamic_obstacles:\n  - {name: ball, shape: sphere, radius: 1, trajectory: {type: circular,"
      " center: [20, 5, 9], radius: 2, angular_speed: 0.5}}\n",
      "scene"));
}

ObstacleMarker Ball(double stamp, const Eigen::Vector3d& c, const std::string& name, int id) {
  ObstacleMarker m;
  m.stamp_s = stamp;
  m.frame_id = "map";
  m.ns = "t";
  m.id = id;
  m.scale = {2, 2, 2};
  m.position = c;
  m.has_velocity = true;
  m.velocity = {0, 1, 0};
  m.name = name;
  return m;
}

FlightLog Log(double last_x) {
  FlightLog log;
  for (int k = 0; k < 4; ++k) {
    OdometryInput o;
    o.stamp_s = 50.0 + 0.1 * k;
    o.frame_id = "map";
    o.child_frame_id = "base_link";
    o.position = {5 + (last_x - 5) * k / 3.0, 5, 5};
    o.linear_velocity = {1, 0, 0};
    log.odometry.push_back(o);
  }
  // Snapshots at 50.0 (the named ball only) and 50.2 (also an unnamed box-sized sphere).
  ObstacleSnapshot a, b;
  a.markers = {Ball(50.0, {20, 5, 5}, "ball", 1)};
  b.markers = {Ball(50.2, {20, 5.2, 5}, "ball", 1), Ball(50.2, {10, 10, 5}, "", 2)};
  b.markers[1].scale = {1, 1, 1};
  log.obstacles = {a, b};
  StatusSample flown, s;
  flown.stamp_s = 50.0;
  s.stamp_s = 50.1;
  s.trigger = hybrid::Trigger::kClearance;
  s.maneuver = hybrid::Maneuver::kClimb;
  log.status = {flown, s};
  log.goal = Eigen::Vector3d(35, 5, 5);
  return log;
}

TEST_CASE("flight log: one step per odometry, tracks where last seen, status per stamp") {
  hybrid::EnvConfig env;
  const experiments::Recording rec =
      FlightLogToRecording(Log(34.5), Scene(), env, FrameNames{}, "ros", 7);
  REQUIRE(rec.episodes.size() == 1);
  const experiments::EpisodeRecording& e = rec.episodes[0];
  CHECK(e.method == "ros");
  CHECK(e.seed == 7);
  CHECK(e.outcome == hybrid::Outcome::kSuccess);  // 0.5 m from the goal at the end
  REQUIRE(e.steps.size() == 4);
  CHECK(e.steps[1].time_s == Approx(0.1));
  CHECK(e.steps[1].trigger == hybrid::Trigger::kClearance);
  CHECK(e.steps[1].maneuver == hybrid::Maneuver::kClimb);
  CHECK(e.steps[2].trigger == hybrid::Trigger::kNone);
  // The ball (index 1) and one slot for the unnamed sphere (index 2).
  REQUIRE(e.moving_obstacles == std::vector<int>{1, 2});
  CHECK(rec.scenario.obstacles.size() == 3);
  CHECK(rec.scenario.obstacles[2].trajectory == "tracked");
  CHECK(rec.scenario.obstacles[2].shape.radius_m == Approx(0.5));
  // Step 1 (50.1): the ball moved on at 1 m/s from 50.0; the unnamed one not seen yet: drawn
  // where it was first seen.
  CHECK(e.steps[1].obstacle_positions_m[0].isApprox(Eigen::Vector3d(20, 5.1, 5), 1e-12));
  CHECK(e.steps[1].obstacle_positions_m[1] == Eigen::Vector3d(10, 10, 5));
  CHECK(e.steps[3].obstacle_positions_m[0].isApprox(Eigen::Vector3d(20, 5.3, 5), 1e-12));
  // Clearance at step 0 (x = 5): the ball at (20, 5, 5): 15 - 1 - 0.3.
  CHECK(e.steps[0].clearance_m == Approx(13.7));
  CHECK(rec.scenario.start_m == Eigen::Vector3d(5, 5, 5));
  // Through the JSON and back.
  const experiments::Recording back =
      experiments::RecordingFromJson(experiments::ToJson(rec), "rec.json");
  CHECK(back.episodes[0].steps.size() == 4);
  CHECK(back.episodes[0].moving_obstacles == e.moving_obstacles);
}

TEST_CASE("flight log: the recording starts at the first decision the node flew") {
  hybrid::EnvConfig env;
  FlightLog log = Log(34.5);
  log.status[0].flying = false;  // waiting at 50.0: the flight starts at 50.1
  const experiments::EpisodeRecording e =
      FlightLogToRecording(log, Scene(), env, FrameNames{}, "ros", 7).episodes[0];
  REQUIRE(e.steps.size() == 3);
  CHECK(e.steps[0].time_s == 0);
  CHECK(e.steps[0].trigger == hybrid::Trigger::kClearance);
  CHECK(e.steps[0].position_m.x() == Approx(5 + 29.5 / 3));
}

TEST_CASE("flight log: outcomes without the simulator's, and bad logs refused") {
  hybrid::EnvConfig env;
  CHECK(FlightLogToRecording(Log(30), Scene(), env, FrameNames{}, "ros", 0).episodes[0].outcome ==
        hybrid::Outcome::kTimeout);
  FlightLog hit = Log(19.0);  // ends inside the ball: contact
  CHECK(FlightLogToRecording(hit, Scene(), env, FrameNames{}, "ros", 0).episodes[0].outcome ==
        hybrid::Outcome::kCollision);
  hit.outcome = hybrid::Outcome::kTimeout;
  CHECK(FlightLogToRecording(hit, Scene(), env, FrameNames{}, "ros", 0).episodes[0].outcome ==
        hybrid::Outcome::kTimeout);
  REQUIRE_THROWS_WITH(FlightLogToRecording(FlightLog{}, Scene(), env, FrameNames{}, "ros", 0),
                      "flight log: odometry: has no message");
  FlightLog bad = Log(30);
  bad.odometry[2].frame_id = "odom";
  REQUIRE_THROWS_WITH(FlightLogToRecording(bad, Scene(), env, FrameNames{}, "ros", 0),
                      "flight log: odometry[2]: odometry frame 'odom' is not the map frame 'map'");
}

}  // namespace
}  // namespace uavnav::ros
