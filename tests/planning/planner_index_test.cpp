// The planners with the spatial index against the same planners without it
// (geometry::SetSpatialIndexDefault(false) while they are built: every static obstacle and every
// sphere checked): on a large random map, the same RRT* paths (waypoints, lengths, iteration
// counts and minimum clearances, bit for bit, with and without moving obstacles as extra
// spheres), the same validity, clearance and path answers at random points, and the RRT*
// tracker's commands over whole scripted flights.
#include <catch2/catch.hpp>
#include <memory>
#include <vector>

#include "planning_test_support.h"
#include "same_bits.h"
#include "uavnav/core/random.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/random_map.h"
#include "uavnav/planning/reference_planner.h"
#include "uavnav/planning/rrt_star_tracker.h"

namespace uavnav::planning {
namespace {

using testing::SameBits;

// Builds with the index default set to `on`, and puts the default back.
template <class T, class... Args>
T BuildWithIndex(bool on, Args&&... args) {
  const bool before = geometry::SpatialIndexDefault();
  geometry::SetSpatialIndexDefault(on);
  T built(std::forward<Args>(args)...);
  geometry::SetSpatialIndexDefault(before);
  return built;
}

std::shared_ptr<const geometry::Scenario> Town() {
  geometry::RandomMapSpec spec;
  spec.num_static = 1200;
  spec.num_moving = 120;
  spec.side_m = 300.0;
  spec.mission_m = 120.0;
  spec.seed = 41;
  return geometry::RandomMapScenario(spec);
}

// The moving obstacles at time t as spheres (as the tracker sees them).
std::vector<SphereObstacle> MovingSpheres(const std::shared_ptr<const geometry::Scenario>& s,
                                          double t) {
  geometry::World world(s, 0.3);
  world.SetEpisode(geometry::SampleEpisode(*s, 3));
  world.SetTime(t);
  return DynamicObstaclesAsSpheres(world, 0.5);
}

PlannerConfig CountedConfig() {
  PlannerConfig config;  // iteration counts, not the clock: both runs do the same work
  config.max_iterations = 4000;
  config.iterations_after_first_solution = 300;
  config.time_limit_s = 60.0;
  return config;
}

bool SamePlan(const PlanResult& a, const PlanResult& b) {
  if (a.status != b.status || a.iterations != b.iterations ||
      a.waypoints.size() != b.waypoints.size() || !SameBits(a.length_m, b.length_m) ||
      !SameBits(a.min_clearance_m, b.min_clearance_m)) {
    return false;
  }
  for (size_t k = 0; k < a.waypoints.size(); ++k) {
    if (!testing::SameVector(a.waypoints[k], b.waypoints[k])) return false;
  }
  return true;
}

TEST_CASE("RRT* plans the same paths with and without the index", "[planning][index]") {
  const auto town = Town();
  const auto indexed = BuildWithIndex<ReferencePlanner>(true, town, CountedConfig());
  const auto unindexed = BuildWithIndex<ReferencePlanner>(false, town, CountedConfig());
  const std::vector<SphereObstacle> spheres = MovingSpheres(town, 17.0);
  REQUIRE(spheres.size() == 120);
  int solved = 0;
  for (uint32_t offset = 0; offset < 3; ++offset) {
    PlanQuery query;
    query.start = town->start();
    query.goal = town->goal();
    query.seed_offset = offset;
    if (offset == 2) query.extra_obstacles = spheres;
    const PlanResult a = indexed.Plan(query);
    const PlanResult b = unindexed.Plan(query);
    CHECK(SamePlan(a, b));
    solved += a.solved();
    if (a.solved()) {
      CHECK(indexed.PathValid(a.waypoints, query.extra_obstacles));
      CHECK(SameBits(indexed.PathClearance(a.waypoints, query.extra_obstacles),
                     unindexed.PathClearance(a.waypoints, query.extra_obstacles)));
    }
  }
  CHECK(solved >= 2);
}

TEST_CASE("Validity, clearance and path checks answer alike with and without the index",
          "[planning][index]") {
  const auto town = Town();
  const auto indexed = BuildWithIndex<ReferencePlanner>(true, town, PlannerConfig{});
  const auto unindexed = BuildWithIndex<ReferencePlanner>(false, town, PlannerConfig{});
  const std::vector<SphereObstacle> spheres = MovingSpheres(town, 5.0);
  core::Rng rng(4102);
  int valid = 0, invalid = 0;
  for (int trial = 0; trial < 400; ++trial) {
    // Near the mission, where obstacles are dense around the points.
    const Eigen::Vector3d p = town->start() + rng.Uniform() * (town->goal() - town->start()) +
                              Eigen::Vector3d(rng.Uniform(-30, 30), rng.Uniform(-30, 30),
                                              rng.Uniform(-6, 10));
    const Eigen::Vector3d q = p + Eigen::Vector3d(rng.Uniform(-8, 8), rng.Uniform(-8, 8),
                                                  rng.Uniform(-3, 3));
    for (const std::vector<SphereObstacle>& extra : {std::vector<SphereObstacle>{}, spheres}) {
      CHECK(SameBits(indexed.Clearance(p, extra), unindexed.Clearance(p, extra)));
      const bool ok = indexed.IsValid(p, extra);
      CHECK(ok == unindexed.IsValid(p, extra));
      (ok ? valid : invalid)++;
      CHECK(indexed.PathValid({p, q}, extra) == unindexed.PathValid({p, q}, extra));
      CHECK(SameBits(indexed.PathClearance({p, q}, extra, 0.2),
                     unindexed.PathClearance({p, q}, extra, 0.2)));
    }
  }
  CHECK(valid > 50);
  CHECK(invalid > 50);
}

TEST_CASE("The RRT* tracker commands the same flights with and without the index",
          "[planning][index][tracker]") {
  // The tracker flies a shorter mission of the town (DESIGN §3 kinematics), replanning around
  // the moving obstacles; every command is compared bit for bit.
  geometry::RandomMapSpec spec;
  spec.num_static = 300;
  spec.num_moving = 60;
  spec.side_m = 150.0;
  spec.mission_m = 60.0;
  spec.seed = 42;
  const auto map = geometry::RandomMapScenario(spec);
  RrtStarTrackerConfig config;
  config.initial_planner.max_iterations = 20000;
  config.replan_planner.max_iterations = 4000;
  auto fast = BuildWithIndex<RrtStarTracker>(true, map, config);
  auto slow = BuildWithIndex<RrtStarTracker>(false, map, config);
  geometry::World world(map, 0.3);
  world.SetEpisode(geometry::SampleEpisode(*map, 5));
  geometry::World world_slow = world;
  world_slow.set_indexed(false);
  fast.Reset(map->start(), map->goal());
  slow.Reset(map->start(), map->goal());
  Eigen::Vector3d p = map->start(), v = Eigen::Vector3d::Zero();
  int commands = 0;
  for (int step = 0; step < 600 && (p - map->goal()).norm() > 1.0; ++step) {
    const double t = 0.1 * step;
    world.SetTime(t);
    world_slow.SetTime(t);
    const Eigen::Vector3d a = fast.Command(t, p, v, world);
    const Eigen::Vector3d b = slow.Command(t, p, v, world_slow);
    REQUIRE(testing::SameVector(a, b));
    test::KinematicStep(a, 0.1, 4.0, *map, &p, &v);
    ++commands;
  }
  CHECK(commands > 100);
  CHECK(fast.stats().replans == slow.stats().replans);
  CHECK(fast.stats().replan_iterations > 0);  // RRT* ran around moving obstacles
  CHECK(fast.stats().replan_iterations == slow.stats().replan_iterations);
}

}  // namespace
}  // namespace uavnav::planning
