// Per-episode difficulty (geometry/episode_difficulty.h) on hand-built scenes whose answers
// are known in closed form: chords of inflated spheres and cylinders, an inflated box's
// extent, overlapping intervals counted once, near-line counts on both sides of the
// threshold, the fastest active obstacle's speed, and the settings' errors.
#include "uavnav/geometry/episode_difficulty.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

// The mission: 80 m along x at y = 50, z = 10.
const std::string kHead = R"(
name: difficulty
bounds: {min: [0, 0, 0], max: [100, 100, 30]}
start: [10, 50, 10]
goal: [90, 50, 10]
)";

std::shared_ptr<const Scenario> Scene(const std::string& obstacles) {
  return std::make_shared<const Scenario>(Scenario::FromYaml(kHead + obstacles, "difficulty.yaml"));
}

EpisodeDifficulty Measure(const std::shared_ptr<const Scenario>& scene,
                          const DifficultySettings& settings = {}, double reference = 0.0) {
  World world(scene, settings.uav_radius_m);
  world.SetEpisode(AllObstaclesSample(*scene));
  return MeasureDifficulty(world, settings, reference);
}

// Half the chord a line at distance d cuts from a disc of radius r.
double HalfChord(double r, double d) { return std::sqrt(r * r - d * d); }

TEST_CASE("Blocked fraction: chords of inflated spheres and cylinders, a box's extent",
          "[difficulty]") {
  // Sphere r 3 at 2 m from the line: chord 2 sqrt(3.3^2 - 2^2). Box 4 m wide across the line:
  // 4 + 2 * 0.3. Cylinder r 1 at 0.5 m: 2 sqrt(1.3^2 - 0.5^2) = 2.4.
  const auto scene = Scene(R"(
static_obstacles:
  - {name: ball, shape: sphere, radius: 3, position: [30, 52, 10]}
  - {name: block, shape: box, size: [4, 4, 4], position: [60, 50, 10]}
  - {name: pole, shape: cylinder, radius: 1, height: 20, position: [75, 50.5, 10]}
  - {name: far, shape: sphere, radius: 2, position: [50, 80, 10]}
)");
  const double blocked = 2 * HalfChord(3.3, 2.0) + 4.6 + 2.4;
  const EpisodeDifficulty d = Measure(scene);
  CHECK(d.straight_line_m == Approx(80).epsilon(1e-15));
  CHECK(d.blocked_fraction == Approx(blocked / 80).epsilon(1e-9));
  CHECK(BlockedFraction(scene->obstacles(), scene->start(), scene->goal(), 0.3) ==
        Approx(blocked / 80).epsilon(1e-9));
  // Inflated by 0: the bare chords.
  CHECK(BlockedFraction(scene->obstacles(), scene->start(), scene->goal(), 0.0) ==
        Approx((2 * HalfChord(3.0, 2.0) + 4.0 + 2 * HalfChord(1.0, 0.5)) / 80).epsilon(1e-9));
  // A box turned 45 degrees about z: the line runs along its diagonal (4 sqrt(2) m) and leaves
  // it through two corners, past which the inflated (rounded) corner reaches 0.3 m further.
  const auto turned = Scene(R"(
static_obstacles:
  - {name: block, shape: box, size: [4, 4, 4], rpy: [0, 0, 45], position: [50, 50, 10]}
)");
  CHECK(Measure(turned).blocked_fraction == Approx((4 * std::sqrt(2.0) + 0.6) / 80).epsilon(1e-9));
}

TEST_CASE("Blocked fraction: overlapping obstacles count once, moving ones not at all",
          "[difficulty]") {
  // Two spheres on the line: inflated intervals [40 - 3.3, 40 + 3.3] and [44 - 2.3, 44 + 2.3]
  // overlap in [41.7, 43.3]; their union is 36.7 .. 46.3 = 9.6 m.
  const auto scene = Scene(R"(
static_obstacles:
  - {name: a, shape: sphere, radius: 3, position: [40, 50, 10]}
  - {name: b, shape: sphere, radius: 2, position: [44, 50, 10]}
dynamic_obstacles:
  - name: mover
    shape: sphere
    radius: 1.5
    trajectory: {type: circular, center: [70, 50, 10], radius: 1, angular_speed: 0.5}
)");
  CHECK(Measure(scene).blocked_fraction == Approx(9.6 / 80).epsilon(1e-9));
  // A segment that starts inside the inflated obstacle is blocked from its start.
  const std::vector<Obstacle>& o = scene->obstacles();
  CHECK(BlockedFraction(o, Eigen::Vector3d(40, 50, 10), Eigen::Vector3d(60, 50, 10), 0.3) ==
        Approx(6.3 / 20).epsilon(1e-9));
  CHECK(BlockedFraction(o, Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1), 0.3) == 0.0);
}

TEST_CASE("Obstacles per 100 m count what comes within near_line_m, on both sides of it",
          "[difficulty]") {
  // Static spheres of radius 1: surfaces 4.9 m (counts) and 5.1 m (does not) from the line.
  // Moving spheres of radius 1 on circles of radius 2: closest centre 5.9 m (surface 4.9,
  // counts) and 6.1 m (surface 5.1, does not).
  const auto scene = Scene(R"(
static_obstacles:
  - {name: in, shape: sphere, radius: 1, position: [30, 55.9, 10]}
  - {name: out, shape: sphere, radius: 1, position: [40, 56.1, 10]}
  - {name: below, shape: box, size: [2, 2, 2], position: [50, 50, 3.9]}
dynamic_obstacles:
  - name: circling_in
    shape: sphere
    radius: 1
    trajectory: {type: circular, center: [60, 57.9, 10], radius: 2, angular_speed: 0.5}
  - name: circling_out
    shape: sphere
    radius: 1
    trajectory: {type: circular, center: [70, 41.9, 10], radius: 2, angular_speed: 0.5}
)");
  // "below": its top face is at 4.9, 5.1 m under the line: out. Counted: in, circling_in.
  const EpisodeDifficulty d = Measure(scene);
  CHECK(d.obstacles_per_100m == Approx(100.0 * 2 / 80).epsilon(1e-12));
  DifficultySettings wide;
  wide.near_line_m = 5.2;
  CHECK(Measure(scene, wide).obstacles_per_100m == Approx(100.0 * 5 / 80).epsilon(1e-12));
  DifficultySettings none;
  none.near_line_m = 0.0;
  CHECK(Measure(scene, none).obstacles_per_100m == 0.0);
}

TEST_CASE("Speed over the UAV's: the fastest active moving obstacle", "[difficulty]") {
  // Peak speeds r * omega: 1.0 and 2.4 m/s; the 2.4 m/s one is left out of some episodes.
  const auto scene = Scene(R"(
dynamic_obstacles:
  - name: slow
    shape: sphere
    radius: 1
    trajectory: {type: circular, center: [30, 60, 10], radius: 2, angular_speed: 0.5}
  - name: fast
    shape: sphere
    radius: 1
    trajectory: {type: circular, center: [60, 40, 10], radius: 2, angular_speed: -1.2}
)");
  CHECK(Measure(scene).speed_over_uav == Approx(2.4 / 1.5).epsilon(1e-9));
  DifficultySettings faster_uav;
  faster_uav.uav_speed_limit_mps = 2.4;
  CHECK(Measure(scene, faster_uav).speed_over_uav == Approx(1.0).epsilon(1e-9));
  World world(scene, 0.3);
  EpisodeSample only_slow = AllObstaclesSample(*scene);
  only_slow.active_dynamic = {0};
  world.SetEpisode(only_slow);
  CHECK(MeasureDifficulty(world, {}).speed_over_uav == Approx(1.0 / 1.5).epsilon(1e-9));
  // The episode's speed scale (a disturbance) is the speed flown.
  world.SetObstacleSpeedScale(2.0);
  CHECK(MeasureDifficulty(world, {}).speed_over_uav == Approx(2.0 / 1.5).epsilon(1e-9));
  // No moving obstacle: 0.
  CHECK(Measure(Scene("")).speed_over_uav == 0.0);
}

TEST_CASE("Reference over straight: the reference's length over the segment's, or NaN",
          "[difficulty]") {
  CHECK(ReferenceOverStraight(100.0, 80.0) == 1.25);
  CHECK(std::isnan(ReferenceOverStraight(0.0, 80.0)));
  CHECK(std::isnan(ReferenceOverStraight(-1.0, 80.0)));
  CHECK(std::isnan(ReferenceOverStraight(NAN, 80.0)));
  CHECK(std::isnan(ReferenceOverStraight(100.0, 0.0)));
  CHECK(Measure(Scene(""), {}, 96.0).reference_over_straight == 1.2);
  CHECK(std::isnan(Measure(Scene("")).reference_over_straight));
}

TEST_CASE("Difficulty settings out of range are keyed errors", "[difficulty][errors]") {
  const auto scene = Scene("");
  World world(scene, 0.3);
  DifficultySettings s;
  s.uav_radius_m = 0;
  REQUIRE_THROWS_WITH(MeasureDifficulty(world, s), "difficulty: uav_radius_m: must be > 0, got 0");
  s = {};
  s.uav_speed_limit_mps = -1.5;
  REQUIRE_THROWS_WITH(MeasureDifficulty(world, s),
                      "difficulty: uav_speed_limit_mps: must be > 0, got -1.5");
  s = {};
  s.near_line_m = NAN;
  REQUIRE_THROWS_WITH(MeasureDifficulty(world, s),
                      "difficulty: near_line_m: must be >= 0, got nan");
  s = {};
  s.samples_per_period = 8;
  REQUIRE_THROWS_WITH(MeasureDifficulty(world, s),
                      "difficulty: samples_per_period: must be >= 16, got 8");
}

}  // namespace
}  // namespace uavnav::geometry
