// PotentialField in closed loop with DESIGN §3 kinematics, and its config errors.
#include "uavnav/planning/potential_field.h"

#include <catch2/catch.hpp>

#include "planning_test_support.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

using test::SceneFromYaml;

// A single sphere centred on the straight start-goal line, at the start's altitude.
const char* kSphereOnLine = R"(
name: sphere_on_line
bounds: {min: [0, 0, 0], max: [40, 20, 15]}
start: [4, 10, 5]
goal: [36, 10, 5]
static_obstacles:
  - {name: ball, shape: sphere, radius: 2.0, position: [20, 10, 5]}
)";

TEST_CASE("the potential field steers around a sphere on the straight line", "[planning]") {
  const auto scene = SceneFromYaml(kSphereOnLine);
  PotentialField field;
  const test::Flight flight = test::Fly(field, scene);
  CHECK(flight.reached);
  CHECK(flight.min_clearance_m >= 2.0);
  CHECK(flight.max_command_error <= 1e-12);
  // It went around: somewhere beside the sphere it was off the line by more than the sphere's
  // radius plus the UAV's radius plus the safety distance.
  double max_offset = 0.0;
  for (const Eigen::Vector3d& p : flight.trajectory) {
    if (std::abs(p.x() - 20.0) < 0.5) {
      max_offset = std::max(max_offset, std::hypot(p.y() - 10.0, p.z() - 5.0));
    }
  }
  CHECK(max_offset >= 2.0 + 0.3 + 2.0);
}

TEST_CASE("the potential field reaches the goal in a static scene without violations",
          "[planning]") {
  const auto scene = SceneFromYaml(test::kSlalomScene);
  PotentialField field;
  const test::Flight flight = test::Fly(field, scene);
  CHECK(flight.reached);
  CHECK(flight.min_clearance_m >= 2.0);
  CHECK(flight.max_command_error <= 1e-12);
  INFO("steps " << flight.steps << ", min clearance " << flight.min_clearance_m);
  CHECK(flight.steps < 400);
}

TEST_CASE("the potential field keeps the safety distance in a narrow gap", "[planning]") {
  // The field takes the gap between the pillar and the ball, barely wider than twice the safety
  // distance at that altitude: the closing limits slow it to a crawl but are never crossed.
  const auto scene = SceneFromYaml(test::kPillarScene);
  PotentialField field;
  const test::Flight flight = test::Fly(field, scene);
  CHECK(flight.reached);
  CHECK(flight.min_clearance_m >= 2.0);
  CHECK(flight.max_command_error <= 1e-12);
}

TEST_CASE("the potential field never commands a descent", "[planning]") {
  // The goal lies below the start: the field holds altitude and flies over it.
  const auto scene = SceneFromYaml(R"(
bounds: {min: [0, 0, 0], max: [40, 20, 15]}
start: [4, 10, 8]
goal: [30, 10, 5]
)");
  PotentialField field;
  field.Reset(scene->start(), scene->goal());
  geometry::World world(scene, 0.3);
  const Eigen::Vector3d command =
      field.Command(0.0, scene->start(), Eigen::Vector3d::Zero(), world);
  CHECK(command.z() == 0.0);
  CHECK(command.x() == Approx(1.5));
  CHECK(field.Command(0.0, Eigen::Vector3d(std::nan(""), 0, 0), Eigen::Vector3d::Zero(), world)
            .isZero());
}

TEST_CASE("bad potential field configs are refused", "[planning]") {
  PotentialFieldConfig config;
  config.influence_distance_m = 0;
  REQUIRE_THROWS_WITH(PotentialField(config),
                      "PotentialFieldConfig: influence_distance_m: must be > 0, got 0");
  config = PotentialFieldConfig{};
  config.limits.max_horizontal_speed_mps = -1;
  REQUIRE_THROWS_WITH(PotentialField(config),
                      "PotentialFieldConfig: limits.max_horizontal_speed_mps: must be > 0, got -1");
}

}  // namespace
}  // namespace uavnav::planning
