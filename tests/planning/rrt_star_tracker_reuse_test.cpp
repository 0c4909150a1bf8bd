// RrtStarTracker's path reuse (issue 23): a path it keeps is clear of the frozen moving obstacles
// ahead, a shortcut is shorter and clear, a path it replans is clear of them all, and an obstacle
// moving onto the path makes it replan; checked step by step in closed loop with closed-form
// distances.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "planning_test_support.h"
#include "uavnav/planning/rrt_star_tracker.h"

namespace uavnav::planning {
namespace {

constexpr double kUavRadius = 0.3;

/** Distance from p to the segment a-b (closed form). */
double SegmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double u = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                                        : 0.0;
  return (a + u * ab - p).norm();
}

/** The moving obstacles as the tracker predicts them: frozen now, bounding radius + margin. */
std::vector<SphereObstacle> FrozenObstacles(const geometry::World& world, double margin_m) {
  std::vector<SphereObstacle> spheres;
  for (int i : world.active()) {
    const geometry::Obstacle& o = world.scenario().obstacles()[i];
    if (o.dynamic) spheres.push_back({world.ObstaclePosition(i), o.shape.BoundingRadius() + margin_m});
  }
  return spheres;
}

/** The polyline between arc lengths s0 and s1 of `path`. */
Path SubPath(const Path& path, double s0, double s1) {
  Path out{PathPointAt(path, s0)};
  double s = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    s += (path[i] - path[i - 1]).norm();
    if (s > s0 && s < s1) out.push_back(path[i]);
  }
  out.push_back(PathPointAt(path, s1));
  return out;
}

/** Smallest surface clearance of the UAV sphere along the polyline to one sphere (exact). */
double Clearance(const Path& path, const SphereObstacle& sphere) {
  double best = (path.front() - sphere.center).norm();
  for (size_t i = 1; i < path.size(); ++i) {
    best = std::min(best, SegmentDistance(path[i - 1], path[i], sphere.center));
  }
  return best - sphere.radius_m - kUavRadius;
}

// No static obstacles (so a replan never starts behind a cut corner); moving obstacles sweep
// across the straight line, orbit beside it and bob on it.
constexpr const char* kCrossingScene = R"(
name: crossing
bounds: {min: [0, 0, 0], max: [60, 30, 20]}
start: [4, 15, 6]
goal: [56, 15, 6]
dynamic_obstacles:
  - {name: sweeper_a, shape: sphere, radius: 1.5,
     trajectory: {type: line_wave, start: [16, 26, 6], end: [16, 4, 6], angular_speed: 0.25,
                  wave_amplitude: 0.0, wave_cycles: 1}}
  - {name: sweeper_b, shape: box, size: [2, 2, 2],
     trajectory: {type: line_wave, start: [30, 3, 7], end: [30, 27, 5], angular_speed: 0.2,
                  wave_amplitude: 0.5, wave_cycles: 2}}
  - {name: orbiter, shape: sphere, radius: 1.2,
     trajectory: {type: circular, center: [40, 17, 6], radius: 4.0, angular_speed: 0.3, plane: xy}}
  - {name: bobber, shape: cylinder, radius: 1.0, height: 2.0,
     trajectory: {type: vertical, center: [48, 15, 11], amplitude: 3.0, angular_speed: 0.4}}
)";

TEST_CASE("a kept path is clear ahead and a replanned one is clear of every frozen obstacle",
          "[planning]") {
  const auto scene = test::SceneFromYaml(kCrossingScene);
  RrtStarTrackerConfig config;
  // An envelope that can descend, so that every replan aims at the goal itself.
  config.limits.min_vertical_speed_mps = -0.75;
  config.initial_planner.monotone_altitude = config.replan_planner.monotone_altitude = false;
  // Every blocked Command replans, so that "kept" means "the check found it clear".
  config.min_replan_interval_s = 0.0;
  config.failed_replan_interval_s = 0.0;
  const double safety = config.replan_planner.safety_distance_m;
  // The tracker samples the path every 0.25 m; between two samples a sphere's clearance can dip
  // by h^2 / (8 R) with R >= 5 m here: under 2 mm.
  const double sampling_dip = 0.002;
  RrtStarTracker tracker(scene, config);
  geometry::World world(scene, kUavRadius);
  Eigen::Vector3d p = scene->start(), v = Eigen::Vector3d::Zero();
  tracker.Reset(p, scene->goal());
  int kept = 0, replanned = 0, clear_replans = 0, shortcuts = 0;
  bool reached = false;
  for (int k = 0; k < 800 && !reached; ++k) {
    const double t = 0.1 * k;
    world.SetTime(t);
    const std::vector<SphereObstacle> frozen = FrozenObstacles(world, config.dynamic_margin_m);
    const int replans_before = tracker.stats().replans;
    const int failed_before = tracker.stats().failed_replans;
    const int shortcuts_before = tracker.stats().shortcuts;
    const Path before = tracker.path();
    const double progress_before = tracker.progress_m();
    const Eigen::Vector3d command = tracker.Command(t, p, v, world);
    const Path& path = tracker.path();
    INFO("step " << k << ", UAV at " << p.transpose());
    auto clear_ahead = [&](double s) {
      const Path ahead = SubPath(path, s, std::min(PathLength(path), s + config.blocked_horizon_m));
      for (const SphereObstacle& sphere : frozen) {
        CHECK(Clearance(ahead, sphere) >= safety - sampling_dip);
      }
    };
    if (tracker.stats().shortcuts > shortcuts_before) {
      // A shortcut from the UAV onto a later point of a path: shorter than what was left, its
      // straight connection clear of every frozen obstacle, and the path after it clear ahead.
      REQUIRE(tracker.stats().replans == replans_before);
      ++shortcuts;
      REQUIRE(path.size() >= 2);
      CHECK(path.front() == p);
      CHECK(path.back() == scene->goal());
      CHECK(PathLength(path) < PathLength(before) - progress_before);
      for (const SphereObstacle& sphere : frozen) {
        CHECK(Clearance({path[0], path[1]}, sphere) >= safety);
      }
      clear_ahead((path[1] - path[0]).norm());
    } else if (tracker.stats().replans == replans_before) {
      // Kept: the path ahead keeps the safety distance from every frozen obstacle.
      REQUIRE(path == before);
      ++kept;
      clear_ahead(tracker.progress_m());
    } else if (tracker.stats().failed_replans == failed_before) {
      // Replanned: the whole new path keeps the safety distance from every frozen obstacle
      // except one whose inflated sphere covered an end point (the tracker shrinks that one).
      ++replanned;
      REQUIRE(path.front() == p);
      REQUIRE(path.back() == scene->goal());
      int checked = 0;
      for (const SphereObstacle& sphere : frozen) {
        const bool covers_end = (p - sphere.center).norm() - sphere.radius_m - kUavRadius <
                                    safety + 0.01 ||
                                (scene->goal() - sphere.center).norm() - sphere.radius_m -
                                        kUavRadius <
                                    safety + 0.01;
        if (covers_end) continue;
        ++checked;
        CHECK(Clearance(path, sphere) >= safety);
      }
      clear_replans += checked == static_cast<int>(frozen.size());
    }
    test::KinematicStep(command, 0.1, 4.0, *scene, &p, &v);
    reached = (p - scene->goal()).norm() < 1.0;
  }
  CHECK(reached);
  const RrtStarTrackerStats& stats = tracker.stats();
  INFO("kept " << kept << ", replanned " << replanned << ", shortcuts " << shortcuts);
  // The scene exercises every answer, not one of them only.
  CHECK(kept > 100);
  CHECK(shortcuts >= 1);
  CHECK(replanned >= 3);
  CHECK(clear_replans >= 1);
  CHECK(stats.replans == stats.blocked_replans);  // reuse: no periodic replans
}

TEST_CASE("a blocked path becomes the straight line to the goal when that is clear",
          "[planning]") {
  // A moving obstacle parked on the straight static path at x = 20: it blocks x in [14.7, 25.3]
  // (1.5 + 1 m inflated, + 0.3 m UAV, + 2.5 m safety).
  const auto scene = test::SceneFromYaml(R"(
name: parked
bounds: {min: [0, 0, 0], max: [40, 30, 15]}
start: [4, 10, 5]
goal: [36, 10, 5]
dynamic_obstacles:
  - {name: parked, shape: sphere, radius: 1.5, trajectory: {type: static, position: [20, 10, 5]}}
)");
  RrtStarTrackerConfig config;
  config.limits.min_vertical_speed_mps = -0.75;
  config.initial_planner.monotone_altitude = config.replan_planner.monotone_altitude = false;
  RrtStarTracker tracker(scene, config);
  geometry::World world(scene, kUavRadius);
  world.SetTime(1.0);
  const SphereObstacle parked = FrozenObstacles(world, config.dynamic_margin_m)[0];
  const double safety = config.replan_planner.safety_distance_m;
  // From (13, 10, 5) the line to the goal runs through the obstacle (0 m from its centre): a plan.
  tracker.Reset(scene->start(), scene->goal());
  const Eigen::Vector3d on_line(13, 10, 5);
  tracker.Command(1.0, on_line, Eigen::Vector3d::Zero(), world);
  CHECK(tracker.stats().blocked_replans == 1);
  CHECK(tracker.stats().direct_replans == 0);
  CHECK(tracker.path().size() > 2);
  CHECK(tracker.path().front() == on_line);
  CHECK(Clearance(tracker.path(), parked) >= safety);
  // From (13, 20, 5), pushed aside, the path ahead is still blocked but the line to the goal
  // passes 160 / sqrt(629) = 6.38 m from the centre, beyond the 5.3 m it blocks: that line.
  tracker.Reset(scene->start(), scene->goal());
  const Eigen::Vector3d aside(13, 20, 5);
  tracker.Command(1.0, aside, Eigen::Vector3d::Zero(), world);
  CHECK(tracker.stats().blocked_replans == 1);
  CHECK(tracker.stats().direct_replans == 1);
  CHECK(tracker.path() == Path{aside, scene->goal()});
  CHECK(Clearance(tracker.path(), parked) == Approx(160 / std::sqrt(629.0) - 2.5 - 0.3));
  CHECK(Clearance(tracker.path(), parked) >= safety);
}

TEST_CASE("the tracker replans when an obstacle moves onto its path", "[planning]") {
  // A sphere starts 11 m beside the straight path and slides onto it (a line_wave with no wave:
  // start -> end over pi / 0.3 = 10.5 s), reaching it ahead of the UAV, then slides back off.
  const auto scene = test::SceneFromYaml(R"(
name: intruder
bounds: {min: [0, 0, 0], max: [40, 30, 15]}
start: [4, 10, 5]
goal: [36, 10, 5]
dynamic_obstacles:
  - {name: intruder, shape: sphere, radius: 1.5,
     trajectory: {type: line_wave, start: [24, 21, 5], end: [24, 10, 5], angular_speed: 0.3,
                  wave_amplitude: 0.0, wave_cycles: 1}}
)");
  RrtStarTracker tracker(scene);
  const RrtStarTrackerConfig& config = tracker.config();
  geometry::World world(scene, kUavRadius);
  Eigen::Vector3d p = scene->start(), v = Eigen::Vector3d::Zero();
  tracker.Reset(p, scene->goal());
  const Path straight = tracker.path();
  REQUIRE(straight.size() == 2);  // nothing static in the way
  double first_replan_t = -1.0, min_clearance = 1e9;
  bool reached = false, returned = false;
  for (int k = 0; k < 600 && !reached; ++k) {
    const double t = 0.1 * k;
    world.SetTime(t);
    const std::vector<SphereObstacle> frozen = FrozenObstacles(world, config.dynamic_margin_m);
    const double s = tracker.progress_m();
    const Path ahead = SubPath(tracker.path(), s,
                               std::min(PathLength(tracker.path()), s + config.blocked_horizon_m));
    const bool blocked = Clearance(ahead, frozen[0]) < config.replan_planner.safety_distance_m;
    const Eigen::Vector3d command = tracker.Command(t, p, v, world);
    if (first_replan_t < 0 && tracker.stats().replans > 0) {
      first_replan_t = t;
      INFO("first replan at t = " << t << " s, UAV at " << p.transpose());
      // It replanned because the obstacle blocked the path ahead, and it flies around it now.
      CHECK(blocked);
      CHECK(tracker.stats().blocked_replans == 1);
      CHECK(tracker.path() != straight);
      CHECK(Clearance(tracker.path(), frozen[0]) >= config.replan_planner.safety_distance_m);
    }
    if (first_replan_t < 0) {
      // Until then it keeps the straight path, and the obstacle is not yet on it.
      CHECK(tracker.path() == straight);
      CHECK_FALSE(blocked);
    } else if (tracker.path().size() == 2 && tracker.path().back() == scene->goal()) {
      // Once the obstacle has slid back off the line, a shortcut drops the detour.
      returned = true;
    }
    test::KinematicStep(command, 0.1, 4.0, *scene, &p, &v);
    world.SetTime(t + 0.1);
    const Eigen::Vector3d c = world.ObstaclePosition(0);
    min_clearance = std::min(min_clearance, (p - c).norm() - 1.5 - kUavRadius);
    reached = (p - scene->goal()).norm() < 1.0;
  }
  // The obstacle reaches the line after the UAV has flown some seconds: a kept path first.
  CHECK(first_replan_t > 2.0);
  CHECK(returned);
  CHECK(tracker.stats().shortcuts >= 1);
  CHECK(reached);
  CHECK(min_clearance >= 2.0);
  CHECK(tracker.stats().failed_replans == 0);
}

}  // namespace
}  // namespace uavnav::planning
