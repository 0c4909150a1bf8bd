// The simulator node's core: one physics step per command at the limits asked for, and messages
// that carry exactly what its UAV perceives.
#include "uavnav/ros/simulation_core.h"

#include <catch2/catch.hpp>
#include <memory>
#include <string>

#include "uavnav/ros/input_checks.h"

namespace uavnav::ros {
namespace {

std::shared_ptr<const geometry::Scenario> PaperTest() {
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(
      std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml"));
}

TEST_CASE("simulation: one physics step per env step, the same time budget") {
  hybrid::EnvConfig env;
  env.action_repeat = 5;
  env.max_steps = 500;
  const hybrid::EnvConfig physics = PhysicsStepConfig(env);
  CHECK(physics.action_repeat == 1);
  CHECK(physics.max_steps == 2500);
}

TEST_CASE("simulation: commands fly at the policy's or the emergency acceleration") {
  hybrid::EnvConfig env;  // max_accel 4, emergency_accel 8, dt 0.1
  SimulationCore sim(PaperTest(), env);
  sim.Reset(3);
  sim.Step({2.0, 0, 0}, false);
  CHECK(sim.env().velocity().x() == Approx(0.4));
  CHECK(sim.time_s() == Approx(0.1));
  sim.Step({-2.0, 0, 0}, true);
  CHECK(sim.env().velocity().x() == Approx(-0.4));
  CHECK(sim.info().steps == 2);
  REQUIRE_THROWS_AS(sim.Step({NAN, 0, 0}, false), std::invalid_argument);
}

TEST_CASE("simulation: odometry, obstacles and goal are the perceived state, and pass the checks") {
  hybrid::EnvConfig env;
  SimulationCore sim(PaperTest(), env);
  sim.Reset(5);
  sim.Step({1.0, 0.5, 0.2}, false);
  const FrameNames frames;
  const OdometryInput odometry = sim.Odometry(frames, 1000.1);
  CHECK(OdometryProblem(odometry, frames).empty());
  const hybrid::PerceivedState& seen = sim.env().perception();
  CHECK(odometry.position == seen.position);
  CHECK(MapVelocity(odometry, frames) == seen.velocity);
  const ObstacleSnapshot snapshot = sim.Obstacles(frames, 1000.1);
  CHECK(SnapshotProblem(snapshot, frames).empty());
  CHECK(SnapshotStamp(snapshot) == 1000.1);
  REQUIRE(snapshot.markers.size() == seen.tracks.size() + 1);
  CHECK(seen.tracks.size() == 7);  // paper_test: 7 of the 8 moving obstacles per episode
  for (size_t k = 0; k < seen.tracks.size(); ++k) {
    const ObstacleMarker& m = snapshot.markers[k + 1];
    const geometry::Obstacle& o = sim.env().scenario().obstacles()[seen.tracks[k].obstacle];
    CHECK(m.name == o.name);
    CHECK(m.position == seen.tracks[k].center);
    CHECK(m.velocity == seen.tracks[k].velocity);
    CHECK(MarkerShape(m).radius_m == o.shape.radius_m);
  }
  CHECK(sim.Goal(frames, 0).position == sim.env().goal());
}

}  // namespace
}  // namespace uavnav::ros
