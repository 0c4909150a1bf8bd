// ReferencePlanner against closed-form clearances: path end points, clearance every 0.05 m,
// length, infeasible problems, time limits, repeatability, config errors.
#include "uavnav/planning/reference_planner.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "planning_test_support.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

using test::SceneFromYaml;

constexpr double kUavRadius = 0.3;

// The properties every solved path must have, checked with closed-form distances.
void CheckSolvedPath(const PlanResult& result, const geometry::Scenario& scene,
                     const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                     double safety_distance, bool static_only = true) {
  INFO("planner " << ToString(result.planner) << ", status " << ToString(result.status));
  REQUIRE(result.status == PlanStatus::kSolved);
  REQUIRE(result.waypoints.size() >= 2);
  CHECK(result.waypoints.front() == start);
  CHECK(result.waypoints.back() == goal);
  CHECK(result.length_m == Approx(PathLength(result.waypoints)));
  CHECK(result.length_m >= (goal - start).norm() - 1e-9);
  double min_clearance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : SamplePath(result.waypoints, 0.05)) {
    min_clearance = std::min(min_clearance, test::TrueStaticClearance(scene, p, kUavRadius));
    CHECK((p.array() >= scene.bounds_min().array()).all());
    CHECK((p.array() <= scene.bounds_max().array()).all());
    CHECK(p.z() >= scene.min_altitude());
  }
  CHECK(min_clearance >= safety_distance);
  // The reported clearance also counts the query's extra spheres.
  if (static_only) {
    CHECK(result.min_clearance_m == Approx(min_clearance).margin(1e-6));
  } else {
    CHECK(result.min_clearance_m <= min_clearance + 1e-9);
    CHECK(result.min_clearance_m >= safety_distance);
  }
}

PlannerConfig FastConfig(PlannerType type, double time_s = 0.3) {
  PlannerConfig config;
  config.planner = type;
  config.time_limit_s = time_s;
  return config;
}

TEST_CASE("every planner returns a valid path around the pillar", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  for (PlannerType type : {PlannerType::kRrtStar, PlannerType::kInformedRrtStar,
                           PlannerType::kPrmStar, PlannerType::kBitStar}) {
    const ReferencePlanner planner(scene, FastConfig(type));
    const PlanResult result = planner.Plan();
    CheckSolvedPath(result, *scene, scene->start(), scene->goal(), 2.0);
    // The pillar forces a detour: clearly longer than the straight line.
    CHECK(result.length_m > (scene->goal() - scene->start()).norm() + 0.5);
    CHECK(result.iterations > 0);
  }
}

TEST_CASE("the paper test scenario has a valid reference path", "[planning]") {
  const auto scene = std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(UAVNAV_SOURCE_DIR "/configs/scenarios/paper_test.yaml"));
  const ReferencePlanner planner(scene, FastConfig(PlannerType::kRrtStar, 0.5));
  const PlanResult result = planner.Plan();
  CheckSolvedPath(result, *scene, scene->start(), scene->goal(), 2.0);
  CHECK(std::isfinite(result.first_solution_time_s));
  CHECK(result.first_solution_time_s <= result.planning_time_s);
}

TEST_CASE("a larger safety distance is kept", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  PlannerConfig config = FastConfig(PlannerType::kRrtStar);
  config.safety_distance_m = 3.0;
  const PlanResult result = ReferencePlanner(scene, config).Plan();
  CheckSolvedPath(result, *scene, scene->start(), scene->goal(), 3.0);
}

TEST_CASE("extra spheres are avoided like static obstacles", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  const ReferencePlanner planner(scene, FastConfig(PlannerType::kRrtStar));
  PlanQuery query;
  query.start = {4, 10, 5};
  query.goal = {14, 10, 5};
  const SphereObstacle blocker{{9, 10, 5}, 1.5};
  query.extra_obstacles = {blocker};
  const PlanResult result = planner.Plan(query);
  CheckSolvedPath(result, *scene, query.start, query.goal, 2.0, false);
  double min_to_blocker = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : SamplePath(result.waypoints, 0.05)) {
    min_to_blocker = std::min(min_to_blocker, (p - blocker.center).norm() - 1.5 - kUavRadius);
  }
  CHECK(min_to_blocker >= 2.0);
  CHECK(result.min_clearance_m <= min_to_blocker + 1e-9);
}

TEST_CASE("monotone-altitude paths never descend", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  PlannerConfig config = FastConfig(PlannerType::kRrtStar);
  config.monotone_altitude = true;
  const PlanResult result = ReferencePlanner(scene, config).Plan();
  CheckSolvedPath(result, *scene, scene->start(), scene->goal(), 2.0);
  for (size_t i = 1; i < result.waypoints.size(); ++i) {
    CHECK(result.waypoints[i].z() >= result.waypoints[i - 1].z() - 1e-9);
  }
  // A goal below the start cannot be reached without descending.
  PlanQuery down;
  down.start = {4, 10, 7};
  down.goal = {36, 10, 5};
  CHECK(ReferencePlanner(scene, config).Plan(down).status == PlanStatus::kInvalidGoal);
}

TEST_CASE("infeasible problems return their status within the time limit", "[planning]") {
  SECTION("goal enclosed in a cage") {
    const auto scene = SceneFromYaml(test::kCagedGoalScene);
    for (PlannerType type : {PlannerType::kRrtStar, PlannerType::kPrmStar}) {
      const PlanResult result = ReferencePlanner(scene, FastConfig(type, 0.3)).Plan();
      INFO(ToString(type) << ": " << ToString(result.status));
      CHECK((result.status == PlanStatus::kApproximate || result.status == PlanStatus::kNoPath));
      // Ended by the 0.3 s clock (no iteration limit is set): a bound that only catches a
      // planner running on, not a slow machine.
      CHECK(result.planning_time_s < 0.3 + 10.0);
      if (result.status == PlanStatus::kApproximate) {
        REQUIRE(!result.waypoints.empty());
        CHECK(result.waypoints.front() == scene->start());
        CHECK((result.waypoints.back() - scene->goal()).norm() > 4.0);  // outside the cage
      }
    }
  }
  SECTION("end points inside or too near an obstacle, or out of bounds") {
    const auto scene = SceneFromYaml(test::kPillarScene);
    const ReferencePlanner planner(scene, FastConfig(PlannerType::kRrtStar, 0.3));
    PlanQuery query;
    query.start = scene->start();
    query.goal = {20, 10, 7};  // the pillar's centre
    PlanResult result = planner.Plan(query);
    CHECK(result.status == PlanStatus::kInvalidGoal);
    CHECK(result.waypoints.empty());
    CHECK(result.iterations == 0);  // refused before planning
    query.goal = {20, 14.5, 7};  // 1.5 m from the pillar's surface: inside the safety distance
    CHECK(planner.Plan(query).status == PlanStatus::kInvalidGoal);
    query.goal = {36, 10, 0.2};  // below the altitude floor
    CHECK(planner.Plan(query).status == PlanStatus::kInvalidGoal);
    query.goal = scene->goal();
    query.start = {20, 6.5, 7};  // 0.2 m from the pillar, at the UAV's radius inside it
    CHECK(planner.Plan(query).status == PlanStatus::kInvalidStart);
    query.start = {4, 10, std::nan("")};
    CHECK(planner.Plan(query).status == PlanStatus::kInvalidStart);
  }
}

TEST_CASE("the time limit is respected", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  for (double limit : {0.05, 0.4}) {
    PlannerConfig config = FastConfig(PlannerType::kRrtStar, limit);
    config.max_iterations = 0;  // no iteration limit: only the clock can end the run
    const PlanResult result = ReferencePlanner(scene, config).Plan();
    // RRT* keeps improving until the limit: it uses most of it, then stops (the upper bound
    // only catches a planner running on; a loaded machine stretches simplification, so
    // wall-clock bounds near the limit failed under load).
    CHECK(result.solved());
    CHECK(result.planning_time_s >= 0.9 * limit);
    CHECK(result.planning_time_s < limit + 10.0);
  }
}

TEST_CASE("the same seed gives the same path when runs end on iterations", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  for (PlannerType type : {PlannerType::kRrtStar, PlannerType::kInformedRrtStar}) {
    PlannerConfig config = FastConfig(type, 30.0);
    config.max_iterations = 1500;
    config.seed = 7;
    const PlanResult a = ReferencePlanner(scene, config).Plan();
    const PlanResult b = ReferencePlanner(scene, config).Plan();
    config.seed = 8;
    const PlanResult c = ReferencePlanner(scene, config).Plan();
    INFO(ToString(type));
    REQUIRE(a.solved());
    REQUIRE(b.solved());
    REQUIRE(c.solved());
    CHECK(a.iterations == b.iterations);
    if (type == PlannerType::kRrtStar) {
      CHECK(a.waypoints == b.waypoints);
      CHECK(a.waypoints != c.waypoints);
    }
  }
}

TEST_CASE("iterations_after_first_solution stops soon after the first solution", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  PlannerConfig config = FastConfig(PlannerType::kRrtStar, 5.0);
  config.iterations_after_first_solution = 100;
  const PlanResult result = ReferencePlanner(scene, config).Plan();
  CHECK(result.solved());
  CHECK(result.planning_time_s < config.time_limit_s);  // ended on iterations, not the clock
  CHECK(std::isfinite(result.first_solution_time_s));
}

TEST_CASE("frozen dynamic obstacles from the config are avoided", "[planning]") {
  const auto scene = SceneFromYaml(std::string(test::kPillarScene) + R"(
dynamic_obstacles:
  - name: mover
    shape: sphere
    radius: 1.0
    trajectory: {type: circular, center: [12, 10, 6], radius: 2, angular_speed: 0.5}
)");
  PlannerConfig config = FastConfig(PlannerType::kRrtStar);
  config.include_dynamic_obstacles = true;
  config.dynamic_time_s = 0.0;  // at t = 0 the mover is at (14, 10, 6)
  config.dynamic_margin_m = 0.5;
  const ReferencePlanner planner(scene, config);
  const PlanResult result = planner.Plan();
  CheckSolvedPath(result, *scene, scene->start(), scene->goal(), 2.0, false);
  for (const Eigen::Vector3d& p : SamplePath(result.waypoints, 0.05)) {
    CHECK((p - Eigen::Vector3d(14, 10, 6)).norm() - 1.5 - kUavRadius >= 2.0);
  }
  CHECK_FALSE(planner.IsValid({14, 10, 9}));
  CHECK(planner.Clearance({14, 10, 10}) == Approx(4.0 - 1.5 - kUavRadius));
}

TEST_CASE("bad configs are refused with the field and value", "[planning]") {
  const auto scene = SceneFromYaml(test::kPillarScene);
  PlannerConfig config;
  config.time_limit_s = -1;
  REQUIRE_THROWS_WITH(ReferencePlanner(scene, config),
                      "PlannerConfig: time_limit_s: must be > 0, got -1");
  config = PlannerConfig{};
  config.validity_resolution_m = 0.5;
  REQUIRE_THROWS_WITH(config.Validate(),
                      "PlannerConfig: validity_resolution_m: must be in (0, 0.1], got 0.5");
  config = PlannerConfig{};
  config.goal_bias = std::nan("");
  REQUIRE_THROWS_WITH(config.Validate(), "PlannerConfig: goal_bias: must be in [0, 1], got nan");
  config = PlannerConfig{};
  config.safety_distance_m = -2;
  REQUIRE_THROWS_AS(config.Validate(), geometry::ConfigError);
  config = PlannerConfig{};
  config.iterations_after_first_solution = -2;
  REQUIRE_THROWS_AS(config.Validate(), geometry::ConfigError);
  REQUIRE_THROWS_WITH(ParsePlannerType("rrt", "cli", "--planner"),
                      "cli: --planner: must be one of rrtstar, informed_rrtstar, prmstar, "
                      "bitstar, got 'rrt'");
  CHECK(ParsePlannerType("informed_rrtstar") == PlannerType::kInformedRrtStar);
  REQUIRE_THROWS_AS(ReferencePlanner(nullptr, PlannerConfig{}), geometry::ConfigError);
}

TEST_CASE("path utilities", "[planning]") {
  const Path path = {{0, 0, 0}, {3, 0, 0}, {3, 4, 0}};
  CHECK(PathLength(path) == Approx(7.0));
  CHECK(PathPointAt(path, -1).isApprox(Eigen::Vector3d(0, 0, 0)));
  CHECK(PathPointAt(path, 5).isApprox(Eigen::Vector3d(3, 2, 0)));
  CHECK(PathPointAt(path, 99).isApprox(Eigen::Vector3d(3, 4, 0)));
  CHECK(ProjectOntoPath(path, {1, 1, 0}, 0, 10) == Approx(1.0));
  CHECK(ProjectOntoPath(path, {4, 3, 0}, 0, 10) == Approx(6.0));
  CHECK(ProjectOntoPath(path, {1, 1, 0}, 2, 10) == Approx(2.0));  // window starts at 2
  const Path samples = SamplePath(path, 0.5);
  CHECK(samples.size() == 1 + 6 + 8);
  CHECK(samples.back() == path.back());
}

}  // namespace
}  // namespace uavnav::planning
