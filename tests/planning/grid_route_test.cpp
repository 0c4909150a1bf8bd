// GridRoutePlanner against closed-form clearances: end points, the least clearance every 0.05 m
// along the route, length against the straight line, the preferred clearance's effect, a goal
// with no way in, the climbing-only envelope, repeatability, config errors.
#include "uavnav/planning/grid_route.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "planning_test_support.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

using test::SceneFromYaml;

// The least closed-form clearance every 0.05 m along a route, and its checks.
double CheckRoute(const GridRoute& route, const geometry::Scenario& scene,
                  const Eigen::Vector3d& start, const Eigen::Vector3d& goal, double required) {
  REQUIRE(route.found());
  REQUIRE(route.waypoints.size() >= 2);
  CHECK(route.waypoints.front() == start);
  CHECK(route.waypoints.back() == goal);
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : SamplePath(route.waypoints, 0.05)) {
    least = std::min(least, test::TrueStaticClearance(scene, p, 0.3));
    CHECK((p.array() >= scene.bounds_min().array() - 1e-9).all());
    CHECK((p.array() <= scene.bounds_max().array() + 1e-9).all());
    CHECK(p.z() >= scene.min_altitude() - 1e-9);
  }
  CHECK(least >= required - 1e-9);
  return least;
}

TEST_CASE("A grid route around the pillar keeps the safety distance by the closed form",
          "[planning][grid_route]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  GridRouteConfig config;
  config.safety_distance_m = 2.0;
  config.preferred_clearance_m = 3.0;
  const GridRoute route = GridRoutePlanner(scene, config).Plan(scene->start(), scene->goal());
  CheckRoute(route, *scene, scene->start(), scene->goal(), 2.0);
  const double straight = (scene->goal() - scene->start()).norm();
  // Around the pillar (radius 3 + 0.3 + 2 off its axis): longer than the straight line, and
  // within a lattice's detour of the shortest way round.
  CHECK(PathLength(route.waypoints) > straight + 1.0);
  CHECK(PathLength(route.waypoints) < 1.3 * straight);
  CHECK(route.expansions > 0);
  CHECK(route.clearance_queries > 0);
}

TEST_CASE("In open space the grid route is the straight line and asks few clearances",
          "[planning][grid_route]") {
  const auto scene = SceneFromYaml(R"(
name: open
bounds: {min: [0, 0, 0], max: [400, 400, 30]}
start: [10, 10, 5]
goal: [390, 300, 15]
static_obstacles:
  - {name: far, shape: sphere, radius: 1.0, position: [390, 10, 5]}
)");
  const GridRoute route =
      GridRoutePlanner(scene, GridRouteConfig{}).Plan(scene->start(), scene->goal());
  CheckRoute(route, *scene, scene->start(), scene->goal(), 2.5);
  const double straight = (scene->goal() - scene->start()).norm();
  // A 26-connected lattice's path is a few per cent longer than the line it follows.
  CHECK(PathLength(route.waypoints) < 1.08 * straight);
  // Far from the one obstacle every cell is cleared by a neighbour's bound: a query per
  // thousands of cells expanded (every lattice path of the box between start and goal costs the
  // same here, and the search opens much of it), fewer than one per 5 m of the way.
  CHECK(route.clearance_queries < route.expansions / 1000);
  CHECK(route.clearance_queries < straight / 5);
}

TEST_CASE("The lattice heuristic expands fewer cells than the straight distance",
          "[planning][grid_route]") {
  // A wall across the way with one gap off the line: both heuristics are admissible, both find
  // the way through the gap; the straight distance underrates every lattice path and opens more.
  const auto scene = SceneFromYaml(R"(
name: gap
bounds: {min: [0, 0, 0], max: [120, 80, 20]}
start: [10, 20, 5]
goal: [110, 60, 8]
static_obstacles:
  - {name: left, shape: box, size: [1, 50, 20], position: [60, 25, 10]}
  - {name: right, shape: box, size: [1, 22, 20], position: [60, 69, 10]}
)");
  GridRouteConfig straight_config;
  straight_config.straight_heuristic = true;
  const GridRoute lattice =
      GridRoutePlanner(scene, GridRouteConfig{}).Plan(scene->start(), scene->goal());
  const GridRoute straight =
      GridRoutePlanner(scene, straight_config).Plan(scene->start(), scene->goal());
  CheckRoute(lattice, *scene, scene->start(), scene->goal(), 2.5);
  CheckRoute(straight, *scene, scene->start(), scene->goal(), 2.5);
  CHECK(lattice.expansions < straight.expansions / 2);
  // Both through the gap (y 50-58 at x = 60).
  for (const GridRoute* route : {&lattice, &straight}) {
    const Path& w = route->waypoints;
    for (size_t i = 1; i < w.size(); ++i) {
      if ((w[i - 1].x() - 60) * (w[i].x() - 60) > 0) continue;
      const double t = (60 - w[i - 1].x()) / (w[i].x() - w[i - 1].x());
      const double y = w[i - 1].y() + t * (w[i].y() - w[i - 1].y());
      CHECK(y > 50);
      CHECK(y < 58);
    }
  }
}

TEST_CASE("A larger clearance weight keeps the route farther from the obstacles",
          "[planning][grid_route]") {
  // A pillar just off the straight line: the shortest route grazes it at the safety distance.
  const auto scene = SceneFromYaml(R"(
name: graze
bounds: {min: [0, 0, 0], max: [60, 40, 15]}
start: [5, 20, 5]
goal: [55, 20, 5]
static_obstacles:
  - {name: pillar, shape: cylinder, radius: 2.0, height: 15, position: [30, 15.5, 7.5]}
)");
  GridRouteConfig shortest;
  shortest.safety_distance_m = 2.0;
  shortest.preferred_clearance_m = 6.0;
  shortest.clearance_weight = 0.0;
  GridRouteConfig wide = shortest;
  wide.clearance_weight = 8.0;
  const auto s = scene->start(), g = scene->goal();
  const double near = CheckRoute(GridRoutePlanner(scene, shortest).Plan(s, g), *scene, s, g, 2.0);
  const double far = CheckRoute(GridRoutePlanner(scene, wide).Plan(s, g), *scene, s, g, 2.0);
  CHECK(near < 3.0);
  CHECK(far > near + 1.5);
}

TEST_CASE("A goal with no way in has no grid route; the same plan twice is the same route",
          "[planning][grid_route]") {
  const auto caged = SceneFromYaml(test::kCagedGoalScene);
  GridRouteConfig config;
  config.safety_distance_m = 2.0;
  config.preferred_clearance_m = 2.0;
  const GridRoute none = GridRoutePlanner(caged, config).Plan(caged->start(), caged->goal());
  CHECK_FALSE(none.found());
  CHECK(none.expansions > 0);

  const auto scene = SceneFromYaml(test::kSlalomScene);
  const GridRoutePlanner planner(scene, config);
  const GridRoute a = planner.Plan(scene->start(), scene->goal());
  const GridRoute b = planner.Plan(scene->start(), scene->goal());
  CheckRoute(a, *scene, scene->start(), scene->goal(), 2.0);
  REQUIRE(a.waypoints.size() == b.waypoints.size());
  for (size_t i = 0; i < a.waypoints.size(); ++i) CHECK(a.waypoints[i] == b.waypoints[i]);
  CHECK(a.expansions == b.expansions);
}

TEST_CASE("Climbing only: the grid route never descends, and a lower goal has none",
          "[planning][grid_route]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  GridRouteConfig config;
  config.safety_distance_m = 2.0;
  config.monotone_altitude = true;
  const GridRoutePlanner planner(scene, config);
  const GridRoute up = planner.Plan(scene->start(), scene->goal());
  CheckRoute(up, *scene, scene->start(), scene->goal(), 2.0);
  for (size_t i = 1; i < up.waypoints.size(); ++i) {
    CHECK(up.waypoints[i].z() >= up.waypoints[i - 1].z() - 1e-9);
  }
  CHECK_FALSE(planner.Plan(scene->goal(), scene->start()).found());
}

TEST_CASE("A start nearer than the safety distance leaves at its own clearance",
          "[planning][grid_route]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  const Eigen::Vector3d start(20, 5.8, 5);  // 4.2 m from the pillar's axis: 0.9 m of clearance
  const double own = test::TrueStaticClearance(*scene, start, 0.3);
  REQUIRE(own < 2.0);
  GridRouteConfig config;
  config.safety_distance_m = 2.0;
  const GridRoute route = GridRoutePlanner(scene, config).Plan(start, scene->goal());
  CheckRoute(route, *scene, start, scene->goal(), own - 1e-6);
}

TEST_CASE("WithConfig plans as a planner built with that config", "[planning][grid_route]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  const GridRoutePlanner planner(scene, GridRouteConfig{});
  GridRouteConfig nearer;
  nearer.safety_distance_m = 2.0;
  for (GridRouteConfig config : {nearer, GridRouteConfig{}}) {
    const GridRoute shared = planner.WithConfig(config).Plan(scene->start(), scene->goal());
    const GridRoute fresh = GridRoutePlanner(scene, config).Plan(scene->start(), scene->goal());
    REQUIRE(shared.waypoints.size() == fresh.waypoints.size());
    for (size_t i = 0; i < fresh.waypoints.size(); ++i)
      CHECK(shared.waypoints[i] == fresh.waypoints[i]);
    CHECK(shared.expansions == fresh.expansions);
  }
  GridRouteConfig wider;
  wider.uav_radius_m = 0.5;  // another World
  CHECK(planner.WithConfig(wider).Plan(scene->start(), scene->goal()).found());
  GridRouteConfig bad;
  bad.resolution_m = 0;
  CHECK_THROWS_WITH(planner.WithConfig(bad), Catch::Contains("resolution_m"));
}

TEST_CASE("GridRouteConfig errors name the field", "[planning][grid_route]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  const auto bad = [&](auto edit, const char* field) {
    GridRouteConfig config;
    edit(config);
    CHECK_THROWS_WITH(GridRoutePlanner(scene, config), Catch::Contains(field));
  };
  bad([](GridRouteConfig& c) { c.resolution_m = 0; }, "resolution_m");
  bad([](GridRouteConfig& c) { c.safety_distance_m = -1; }, "safety_distance_m");
  bad([](GridRouteConfig& c) { c.preferred_clearance_m = 1.0; }, "preferred_clearance_m");
  bad([](GridRouteConfig& c) { c.clearance_weight = NAN; }, "clearance_weight");
  bad([](GridRouteConfig& c) { c.heuristic_weight = 0.5; }, "heuristic_weight");
  bad([](GridRouteConfig& c) { c.max_expansions = 0; }, "max_expansions");
  CHECK_THROWS_WITH(GridRoutePlanner(nullptr, GridRouteConfig{}), Catch::Contains("scenario"));
}

}  // namespace
}  // namespace uavnav::planning
