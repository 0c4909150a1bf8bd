// RrtStarTracker in closed loop with DESIGN §3 kinematics.
#include "uavnav/planning/rrt_star_tracker.h"

#include <catch2/catch.hpp>

#include "planning_test_support.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

using test::SceneFromYaml;

TEST_CASE("the tracker reaches the goal in static scenes without violations", "[planning]") {
  for (const bool reuse : {true, false}) {
    for (const char* yaml : {test::kPillarScene, test::kSlalomScene}) {
      const auto scene = SceneFromYaml(yaml);
      RrtStarTrackerConfig config;
      config.reuse_path = reuse;
      RrtStarTracker tracker(scene, config);
      const test::Flight flight = test::Fly(tracker, scene);
      INFO(scene->name() << (reuse ? " reusing" : " replanning") << ": steps " << flight.steps
                         << ", min clearance " << flight.min_clearance_m);
      CHECK(flight.reached);
      CHECK(flight.min_clearance_m >= 2.0);
      CHECK(flight.max_command_error <= 1e-12);
      const RrtStarTrackerStats& stats = tracker.stats();
      CHECK(stats.initial_plan_solved);
      CHECK(stats.blocked_replans == 0);
      CHECK(stats.steps == flight.steps);
      if (reuse) {
        // Nothing ever blocks the static plan: no planner runs after Reset.
        CHECK(stats.replans == 0);
        CHECK(stats.replan_iterations == 0);
      } else {
        // At least one replan a second, none of them because of moving obstacles.
        CHECK(stats.replans >= static_cast<int>(0.1 * flight.steps / 1.0) - 1);
      }
    }
  }
}

TEST_CASE("the tracker caches the static plan across episodes", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  RrtStarTracker tracker(scene);
  tracker.Reset(scene->start(), scene->goal());
  const Path first = tracker.static_path();
  tracker.Reset(scene->start(), scene->goal());
  CHECK(tracker.static_path() == first);
  CHECK(tracker.path() == first);
  CHECK(first.front() == scene->start());
  CHECK(first.back() == scene->goal());
}

TEST_CASE("the tracker replans around a moving obstacle parked on its path", "[planning]") {
  // No static obstacles, so the static plan is the straight line; a slowly bobbing sphere sits
  // on it halfway.
  const auto scene = SceneFromYaml(R"(
name: parked
bounds: {min: [0, 0, 0], max: [40, 20, 15]}
start: [4, 10, 5]
goal: [36, 10, 5]
dynamic_obstacles:
  - name: bobber
    shape: sphere
    radius: 1.5
    trajectory: {type: vertical, center: [20, 10, 5], amplitude: 0.2, angular_speed: 0.1}
)");
  auto fly = [&](RrtStarTracker& tracker, double* min_clearance) {
    geometry::World world(scene, 0.3);
    Eigen::Vector3d p = scene->start(), v = Eigen::Vector3d::Zero();
    tracker.Reset(p, scene->goal());
    CHECK(tracker.path().size() == 2);
    *min_clearance = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 500; ++k) {
      const double t = 0.1 * k;
      world.SetTime(t);
      const Eigen::Vector3d command = tracker.Command(t, p, v, world);
      test::KinematicStep(command, 0.1, 4.0, *scene, &p, &v);
      world.SetTime(t + 0.1);
      *min_clearance = std::min(*min_clearance, world.MinClearance(p));
      if ((p - scene->goal()).norm() < 1.0) return true;
    }
    return false;
  };
  double min_clearance = 0.0;
  SECTION("periodic replans see it") {
    RrtStarTrackerConfig config;
    config.reuse_path = false;
    RrtStarTracker tracker(scene, config);
    CHECK(fly(tracker, &min_clearance));
    CHECK(min_clearance >= 2.0);
    CHECK(tracker.stats().failed_replans == 0);
  }
  SECTION("without periodic replans, the blocked path triggers one") {
    RrtStarTrackerConfig config;
    config.reuse_path = false;
    config.replan_period_s = 1000.0;
    RrtStarTracker tracker(scene, config);
    CHECK(fly(tracker, &min_clearance));
    CHECK(min_clearance >= 2.0);
    CHECK(tracker.stats().blocked_replans >= 1);
    CHECK(tracker.stats().replans == tracker.stats().blocked_replans);
    CHECK(tracker.stats().failed_replans == 0);
  }
  SECTION("reusing the path, the blocked path triggers one") {
    RrtStarTracker tracker(scene);
    CHECK(fly(tracker, &min_clearance));
    CHECK(min_clearance >= 2.0);
    CHECK(tracker.stats().blocked_replans >= 1);
    CHECK(tracker.stats().replans == tracker.stats().blocked_replans);
    CHECK(tracker.stats().failed_replans == 0);
  }
}

TEST_CASE("a replan that finds nothing ends on its iteration budget, not the clock",
          "[planning]") {
  // A full-width, full-height wall between start and goal: no path exists, so the search runs
  // until a limit. It must be the iteration count (repeatable on any machine load), with the
  // clock far away.
  const auto scene = SceneFromYaml(R"(
name: walled
bounds: {min: [0, 0, 0], max: [40, 20, 15]}
start: [4, 10, 5]
goal: [36, 10, 5]
static_obstacles:
  - {name: wall, shape: box, size: [2, 20, 15], position: [20, 10, 7.5], rpy: [0, 0, 0]}
)");
  REQUIRE(DefaultTrackerReplanner().max_iterations > 0);
  PlannerConfig config = DefaultTrackerReplanner();
  config.max_iterations = 3000;  // the default's clock guard, a budget small enough for a test
  PlanQuery query;
  query.start = scene->start();
  query.goal = scene->goal();
  const PlanResult result = ReferencePlanner(scene, config).Plan(query);
  CHECK_FALSE(result.solved());
  // The termination condition counts each evaluation and stops on the first one past the budget.
  CHECK(result.iterations == config.max_iterations + 1);
}

TEST_CASE("bad tracker configs are refused with the nested field", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  RrtStarTrackerConfig config;
  config.replan_planner.time_limit_s = 0;
  REQUIRE_THROWS_WITH(RrtStarTracker(scene, config),
                      "RrtStarTrackerConfig: replan_planner.time_limit_s: must be > 0, got 0");
  config = RrtStarTrackerConfig{};
  config.lookahead_m = -1;
  REQUIRE_THROWS_WITH(RrtStarTracker(scene, config),
                      "RrtStarTrackerConfig: lookahead_m: must be > 0, got -1");
  REQUIRE_THROWS_AS(RrtStarTracker(nullptr), geometry::ConfigError);
}

}  // namespace
}  // namespace uavnav::planning

namespace uavnav::planning {
namespace {

TEST_CASE("a copied tracker flies on from the same state", "[planning]") {
  const auto scene = test::SceneFromYaml(test::kPillarScene);
  RrtStarTracker tracker(scene);
  tracker.Reset(scene->start(), scene->goal());
  geometry::World world(scene, 0.3);
  const Eigen::Vector3d p = scene->start() + Eigen::Vector3d(0.5, 0, 0);
  RrtStarTracker copy = tracker;
  CHECK(copy.static_path() == tracker.static_path());
  // Before the first periodic replan neither plans, so both follow the same path.
  CHECK(copy.Command(0.1, p, Eigen::Vector3d::Zero(), world) ==
        tracker.Command(0.1, p, Eigen::Vector3d::Zero(), world));
  CHECK(copy.stats().steps == 1);
}

}  // namespace
}  // namespace uavnav::planning
