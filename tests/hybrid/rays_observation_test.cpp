// The `rays` observation of UavNavEnv: its layout and values in constructed scenes whose answer
// is worked out by hand in the comments, its config key and errors, and the checkpoint round
// trip (the observation type and ray_range recorded and applied).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <string>

#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

using Eigen::Vector3d;
using geometry::Scenario;

constexpr double kPi = 3.14159265358979323846;
constexpr int kRays0 = 27;  // first ray entry

std::shared_ptr<const Scenario> Scene(const std::string& start, const std::string& obstacles) {
  const std::string text =
      "name: rays\nbounds: {min: [0, 0, 0], max: [60, 60, 30]}\nmin_altitude: 0.5\n"
      "start: " + start + "\ngoal: [10, 30, 10]\n" + obstacles;
  return std::make_shared<const Scenario>(Scenario::FromYaml(text, "rays"));
}

// A box wall whose near face is the plane x = 35 (y ∈ [10, 50], z ∈ [1, 29]), a static sphere
// 3 m from the UAV in +y, and two moving obstacles: b on a circle in the yz plane (at t = 0 at
// (30, 24, 10), velocity (0, 0, 1)), and e bobbing far away in −x.
const std::string kWallScene =
    "static_obstacles:\n"
    "  - {name: wall, shape: box, size: [2, 40, 28], position: [36, 30, 15]}\n"
    "  - {name: ball, shape: sphere, radius: 1, position: [30, 34, 10]}\n"
    "dynamic_obstacles:\n"
    "  - {name: b, shape: sphere, radius: 1, trajectory: {type: circular, center: [30, 22, 10], "
    "radius: 2, angular_speed: 0.5, plane: yz}}\n"
    "  - {name: e, shape: box, size: [2, 2, 2], trajectory: {type: vertical, center: [20, 30, "
    "10], amplitude: 2, angular_speed: 0.25}}\n";

EnvConfig Rays(double ray_range = 15.0) {
  EnvConfig config;
  config.observation = ObservationType::kRays;
  config.ray_range_m = ray_range;
  return config;
}

policy::Action A(float x, float y, float z) {
  policy::Action a(3);
  a << x, y, z;
  return a;
}

TEST_CASE("rays: 61 dims; the ray directions are unit, in the documented order", "[env][obs][rays]") {
  UavNavEnv env(Scene("[30, 30, 10]", kWallScene), Rays());
  CHECK(env.observation_dim() == 61);
  CHECK(UavNavEnv::kRayCount == 34);
  const auto& d = UavNavEnv::RayDirections();
  REQUIRE(d.size() == 34);
  for (const Vector3d& u : d) CHECK(u.norm() == Approx(1.0).margin(1e-15));
  const double c35 = std::cos(35 * kPi / 180), s35 = std::sin(35 * kPi / 180);
  CHECK((d[0] - Vector3d(1, 0, 0)).norm() < 1e-15);                       // azimuth 0
  CHECK((d[4] - Vector3d(0, 1, 0)).norm() < 1e-15);                       // azimuth 90°
  CHECK((d[1] - Vector3d(std::cos(kPi / 8), std::sin(kPi / 8), 0)).norm() < 1e-15);
  CHECK((d[16] - Vector3d(c35, 0, s35)).norm() < 1e-15);                  // +35°, azimuth 0
  CHECK((d[18] - Vector3d(0, c35, s35)).norm() < 1e-15);                  // +35°, azimuth 90°
  CHECK((d[24] - Vector3d(c35, 0, -s35)).norm() < 1e-15);                 // −35°, azimuth 0
  CHECK((d[28] - Vector3d(-c35, 0, -s35)).norm() < 1e-15);                // −35°, azimuth 180°
  CHECK(d[32] == Vector3d(0, 0, 1));
  CHECK(d[33] == Vector3d(0, 0, -1));
  // The other observations keep their sizes.
  EnvConfig paper;
  CHECK(UavNavEnv(Scene("[30, 30, 10]", kWallScene), paper).observation_dim() == 15);
  paper.observation = ObservationType::kExtended27;
  CHECK(UavNavEnv(Scene("[30, 30, 10]", kWallScene), paper).observation_dim() == 27);
}

TEST_CASE("rays: a wall 5 m ahead, the floor, the bounds and a static sphere", "[env][obs][rays]") {
  UavNavEnv env(Scene("[30, 30, 10]", kWallScene), Rays());
  const policy::Observation o = env.Reset(1);
  REQUIRE(o.size() == 61);
  const auto ray = [&](int j) { return o[kRays0 + j]; };
  const double c35 = std::cos(35 * kPi / 180);
  // +x: the wall's face at x = 35.
  CHECK(ray(0) == Approx(5.0 / 15).margin(1e-6));
  // 22.5°: the same face at 5 / cos 22.5° (y = 30 + 5 tan 22.5° = 32.1, on the wall).
  CHECK(ray(1) == Approx(5.0 / std::cos(kPi / 8) / 15).margin(1e-6));
  // ±35° at azimuth 0: the face at 5 / cos 35° (z = 10 ± 3.5, on the wall).
  CHECK(ray(16) == Approx(5.0 / c35 / 15).margin(1e-6));
  CHECK(ray(24) == Approx(5.0 / c35 / 15).margin(1e-6));
  // +y: the static sphere's near pole at y = 33.
  CHECK(ray(4) == Approx(3.0 / 15).margin(1e-6));
  // −x: the bounds at x = 0 are 30 m away, and the moving box e at x = 20 is not seen.
  CHECK(ray(8) == 1.0f);
  // −y: the moving sphere b at y ∈ [23, 25] is not seen either (the bounds: 30 m).
  CHECK(ray(12) == 1.0f);
  // Up: the ceiling at 20 m, beyond the 15 m reach; down: the floor at min_altitude, 9.5 m.
  CHECK(ray(32) == 1.0f);
  CHECK(ray(33) == Approx(9.5 / 15).margin(1e-6));
  for (int i = 0; i < 61; ++i) CHECK(std::abs(o[i]) <= 1.0f);

  // After a = (1, 0, −1): v = (0.4, 0, 0), x = 30.04: the wall is 4.96 m ahead.
  const policy::Observation o1 = env.Step(A(1, 0, -1)).observation;
  CHECK(o1[kRays0 + 0] == Approx(4.96 / 15).margin(1e-6));
  CHECK(o1[kRays0 + 33] == Approx(9.5 / 15).margin(1e-6));
}

TEST_CASE("rays: ray_range scales and clips the ranges", "[env][obs][rays]") {
  UavNavEnv env(Scene("[30, 30, 10]", kWallScene), Rays(25.0));
  const policy::Observation o = env.Reset(1);
  CHECK(o[kRays0 + 0] == Approx(5.0 / 25).margin(1e-6));
  CHECK(o[kRays0 + 32] == Approx(20.0 / 25).margin(1e-6));  // the ceiling, now within reach
  CHECK(o[kRays0 + 33] == Approx(9.5 / 25).margin(1e-6));
  CHECK(o[kRays0 + 8] == 1.0f);  // x = 0 at 30 m
  UavNavEnv short_range(Scene("[30, 30, 10]", kWallScene), Rays(4.0));
  CHECK(short_range.Reset(1)[kRays0 + 0] == 1.0f);  // the wall beyond 4 m
}

TEST_CASE("rays: in a corner the walls and the floor, whichever comes first", "[env][obs][rays]") {
  UavNavEnv env(Scene("[3, 57, 2]", ""), Rays());
  const policy::Observation o = env.Reset(1);
  const double c35 = std::cos(35 * kPi / 180), s35 = std::sin(35 * kPi / 180);
  CHECK(o[kRays0 + 8] == Approx(3.0 / 15).margin(1e-6));   // −x: x = 0
  CHECK(o[kRays0 + 4] == Approx(3.0 / 15).margin(1e-6));   // +y: y = 60
  // 135° (toward −x, +y): x = 0 at 3/cos 45°, y = 60 at the same distance.
  CHECK(o[kRays0 + 6] == Approx(3.0 * std::sqrt(2.0) / 15).margin(1e-6));
  CHECK(o[kRays0 + 33] == Approx(1.5 / 15).margin(1e-6));  // down: z − min_altitude
  // −35° toward −x: the wall at 3 / cos 35° = 3.66 m, the floor first at 1.5 / sin 35° = 2.62 m.
  CHECK(o[kRays0 + 28] == Approx(1.5 / s35 / 15).margin(1e-6));
  // +35° toward −x: the wall (the ceiling is 28 m up).
  CHECK(o[kRays0 + 20] == Approx(3.0 / c35 / 15).margin(1e-6));
  // No moving obstacle: the block reads "beyond range" and zero relative velocity.
  for (int i = 6; i < 15; ++i) CHECK(o[i] == 1.0f);
  for (int i = 18; i < 27; ++i) CHECK(o[i] == 0.0f);
}

TEST_CASE("rays: the obstacle block holds the nearest MOVING obstacles", "[env][obs][rays]") {
  UavNavEnv env(Scene("[30, 30, 10]", kWallScene), Rays());
  const policy::Observation o = env.Reset(1);
  // Position, velocity and goal vector as in extended27: p / (60, 60, 30), v = 0,
  // (goal − p) / 60 = (−20, 0, 0) / 60.
  CHECK(o[0] == Approx(0.5).margin(1e-6));
  CHECK(o[2] == Approx(10.0 / 30).margin(1e-6));
  for (int i = 3; i < 6; ++i) CHECK(o[i] == 0.0f);
  CHECK(o[15] == Approx(-1.0 / 3).margin(1e-6));
  CHECK(o[16] == 0.0f);
  // The ball (clearance 2.7 m) is nearer than every moving one, but only moving ones are here:
  // b first (its surface point (30, 25, 10): (0, −5, 0) / 10), then e (its face x = 21 at
  // t = 0: (−9, 0, 0) / 10), and a missing third slot.
  CHECK(o[6] == Approx(0.0).margin(1e-6));
  CHECK(o[7] == Approx(-0.5).margin(1e-6));
  CHECK(o[8] == Approx(0.0).margin(1e-6));
  CHECK(o[9] == Approx(-0.9).margin(1e-6));
  CHECK(o[10] == Approx(0.0).margin(1e-6));
  CHECK(o[11] == Approx(0.0).margin(1e-6));
  for (int i = 12; i < 15; ++i) CHECK(o[i] == 1.0f);
  // Relative velocities / 1.5: b (0, 0, 1), e (0, 0, A ω cos 0) = (0, 0, 0.5); third missing.
  const float expected[9] = {0, 0, 1.0f / 1.5f, 0, 0, 0.5f / 1.5f, 0, 0, 0};
  for (int i = 0; i < 9; ++i) {
    INFO("component " << 18 + i);
    CHECK(o[18 + i] == Approx(expected[i]).margin(1e-6));
  }
  // The env's own nearest list (for the reward and the supervisor) still has the ball first.
  CHECK(env.nearest_clearances()[0].distance_m == Approx(2.7).margin(1e-9));
}

TEST_CASE("rays read the env's world: equal to World ray casts over a whole episode",
          "[env][obs][rays]") {
  auto scenario = std::make_shared<const Scenario>(
      Scenario::LoadFile(std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml"));
  UavNavEnv env(scenario, Rays());
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const auto& directions = UavNavEnv::RayDirections();
  int checked = 0, hits = 0;
  for (uint64_t seed = 0; seed < 2; ++seed) {
    policy::Observation o = env.Reset(seed);
    for (int step = 0; step < 200 && env.running(); ++step) {
      REQUIRE(o.size() == 61);
      for (int i = 0; i < 61; ++i) REQUIRE(std::abs(o[i]) <= 1.0f);
      for (int j = 0; j < UavNavEnv::kRayCount; ++j) {
        const double obstacles = geometry::RayCast(env.world(), env.position(), directions[j],
                                                   15.0, geometry::RayTargets::kStatic);
        const double walls = geometry::RayCastBoxInterior(
            env.flight_volume().min, env.flight_volume().max, env.position(), directions[j], 15.0);
        CHECK(o[kRays0 + j] == static_cast<float>(std::min(obstacles, walls) / 15.0));
        if (obstacles < 15.0) ++hits;
        ++checked;
      }
      // The nearest list of the reward and the supervisor is World::NearestK's, as for the
      // other observations (one clearance pass serves both lists here).
      geometry::ObstacleClearance nearest[UavNavEnv::kNearestObstacles];
      const int n = env.world().NearestK(env.position(), UavNavEnv::kNearestObstacles, nearest);
      REQUIRE(env.num_nearest() == n);
      for (int k = 0; k < n; ++k) {
        CHECK(env.nearest_clearances()[k].obstacle == nearest[k].obstacle);
        CHECK(env.nearest_clearances()[k].distance_m == nearest[k].distance_m);
      }
      o = env.Step(A(u(rng), u(rng), u(rng))).observation;
    }
  }
  CHECK(checked > 1000);
  CHECK(hits > 0);
}

TEST_CASE("rays: the config key and its errors", "[env_config][rays]") {
  const EnvConfig c = EnvConfigFromYaml("observation: rays\nray_range: 20\n", "t.yaml");
  CHECK(c.observation == ObservationType::kRays);
  CHECK(c.ray_range_m == 20.0);
  CHECK(EnvConfig{}.ray_range_m == 15.0);
  CHECK(ToString(ObservationType::kRays) == "rays");
  CHECK(ParseObservationType("rays") == ObservationType::kRays);
  // The shipped env file: hybrid_extended27.yaml with the rays observation.
  const std::string env_dir = std::string(UAVNAV_SOURCE_DIR) + "/configs/env/";
  const EnvConfig shipped = LoadEnvConfig(env_dir + "hybrid_rays.yaml");
  const EnvConfig expected = LoadEnvConfig(env_dir + "hybrid_extended27.yaml");
  CHECK(shipped.observation == ObservationType::kRays);
  CHECK(shipped.ray_range_m == 15.0);
  CHECK(shipped.goal_reward == expected.goal_reward);
  CHECK(shipped.dt == expected.dt);
  CHECK(shipped.profile == expected.profile);
  CHECK_THROWS_WITH(EnvConfigFromYaml("observation: ray\n", "t.yaml"),
                    "t.yaml: observation: must be one of paper15, extended27, rays, egocentric, egocentric_world, got 'ray'");
  CHECK_THROWS_WITH(ParseObservationType("Rays"),
                    "observation must be one of paper15, extended27, rays, egocentric, egocentric_world, got 'Rays'");
  CHECK_THROWS_WITH(EnvConfigFromYaml("ray_range: 0\n", "t.yaml"),
                    "t.yaml: ray_range: must be > 0, got 0");
  CHECK_THROWS_WITH(EnvConfigFromYaml("ray_range: .inf\n", "t.yaml"),
                    "t.yaml: ray_range: must be finite, got .inf");
  CHECK_THROWS_WITH(EnvConfigFromYaml("ray_range: far\n", "t.yaml"),
                    "t.yaml: ray_range: expected a number, got 'far'");
}

TEST_CASE("rays: checkpoint metadata records the observation and ray_range", "[training][rays]") {
  const policy::Metadata metadata = EnvMetadata(Rays(20.0), "paper_train");
  CHECK(metadata.at("env.observation") == "rays");
  CHECK(metadata.at("env.ray_range") == "20");
  const EnvConfig applied = ApplyEnvMetadata(EnvConfig{}, metadata);
  CHECK(applied.observation == ObservationType::kRays);
  CHECK(applied.ray_range_m == 20.0);
  // The other observations do not use ray_range and do not record it (their checkpoints are
  // unchanged); applying such metadata keeps the caller's ray_range.
  EnvConfig extended;
  extended.observation = ObservationType::kExtended27;
  const policy::Metadata old = EnvMetadata(extended, "paper_train");
  CHECK(old.count("env.ray_range") == 0);
  CHECK(ApplyEnvMetadata(Rays(7.0), old).ray_range_m == 7.0);
  CHECK(ApplyEnvMetadata(Rays(7.0), old).observation == ObservationType::kExtended27);

  policy::Metadata broken = metadata;
  broken["env.ray_range"] = "-1";
  CHECK_THROWS_WITH(ApplyEnvMetadata(EnvConfig{}, broken),
                    "checkpoint metadata: env.ray_range: must be > 0, got -1");
  broken["env.ray_range"] = "wide";
  CHECK_THROWS_WITH(ApplyEnvMetadata(EnvConfig{}, broken),
                    "checkpoint metadata: env.ray_range: not a number: 'wide'");
}

}  // namespace
}  // namespace uavnav::hybrid
