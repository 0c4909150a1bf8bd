// World's culled queries (NearestK, MinClearance, MinClearanceAt) against the same World with
// every exact clearance computed (set_exhaustive), bit for bit, over random points and times on
// the shipped scenarios and layouts; the bounds they cull with against the exact clearance.
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "same_bits.h"
#include "test_support.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

using testing::SameBits;

bool Same(const ObstacleClearance& a, const ObstacleClearance& b) {
  return a.obstacle == b.obstacle && SameBits(a.distance_m, b.distance_m) &&
         testing::SameVector(a.nearest_point, b.nearest_point);
}

// The shipped fixed scenario and a few layouts of each generator (the layout path check, an
// OMPL planner, lives in planning: any layout the other constraints accept is a fair test).
std::vector<std::shared_ptr<const Scenario>> Scenarios() {
  std::vector<std::shared_ptr<const Scenario>> out{
      test::LoadShared("configs/scenarios/paper_test.yaml")};
  const LayoutPathCheck any = [](const std::shared_ptr<const Scenario>&,
                                 const LayoutConstraints&) { return true; };
  for (const char* file : {"generated_test.yaml", "missions_test.yaml"}) {
    const auto generator = test::LoadShared(std::string("configs/scenarios/") + file);
    for (uint64_t index = 0; index < 4; ++index) out.push_back(SampleLayout(*generator, index, any));
  }
  return out;
}

// A point uniform in the bounds, or (half the time) near a random obstacle: its centre plus
// up to 1.5 bounding radii (inside it, on it, just outside), where the lists are decided.
Eigen::Vector3d RandomPoint(const World& world, test::Rng& rng) {
  const Scenario& s = world.scenario();
  if (rng.Coin() || world.active().empty()) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = rng.Uniform(s.bounds_min()[a], s.bounds_max()[a]);
    return p;
  }
  const int i = world.active()[static_cast<size_t>(rng.Uniform() * world.active().size())];
  const Eigen::Vector3d dir =
      Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
  return world.ObstaclePosition(i) +
         rng.Uniform(0.0, 1.5) * s.obstacles()[i].shape.BoundingRadius() * dir;
}

TEST_CASE("The culling bounds enclose the exact clearance", "[world][culling]") {
  test::Rng rng(2301);
  int inside = 0;
  for (const auto& scenario : Scenarios()) {
    World world(scenario, 0.3);
    for (uint64_t seed = 0; seed < 5; ++seed) {
      world.SetEpisode(SampleEpisode(*scenario, seed));
      for (int trial = 0; trial < 200; ++trial) {
        world.SetTime(rng.Uniform(0, 200));
        const Eigen::Vector3d p = RandomPoint(world, rng);
        for (int i : world.active()) {
          const Eigen::Vector3d c = world.ObstaclePosition(i);
          const double exact = world.ClearanceTo(i, p).distance_m;
          inside += exact < -0.3;
          CHECK(world.ClearanceLowerBound(i, p, c) <= exact);
          CHECK(world.ClearanceUpperBound(i, p, c) >= exact);
          // Tight where the bounding sphere is the shape.
          if (scenario->obstacles()[i].shape.type == ShapeType::kSphere) {
            CHECK(world.ClearanceLowerBound(i, p, c) >= exact - 2e-6);
          }
        }
      }
    }
  }
  CHECK(inside > 1000);  // the centres of many samples were inside an obstacle
}

TEST_CASE("Sweep bounds hold anywhere on the paths, extrapolated, at scaled speeds",
          "[world][culling]") {
  // SweepLowerBound(i, p, s) bounds the clearance to obstacle i centred at Position(t) +
  // s'·Velocity(t) for any t and 0 <= s' <= s; max_speed_bound() bounds every speed. With the
  // obstacles three times as fast, both must grow (the paths, and the sweep spheres, do not).
  test::Rng rng(2303);
  int tight = 0;
  for (const auto& scenario : Scenarios()) {
    World world(scenario, 0.3);
    for (const double scale : {1.0, 3.0}) {
      world.SetEpisode(SampleEpisode(*scenario, 7));
      if (scale != 1.0) world.SetObstacleSpeedScale(scale);
      for (int trial = 0; trial < 300; ++trial) {
        world.SetTime(rng.Uniform(0, 300));
        const Eigen::Vector3d p = RandomPoint(world, rng);
        const double ahead = rng.Uniform(0, 5);
        for (int i : world.active()) {
          const Eigen::Vector3d v = world.ObstacleVelocity(i);
          CHECK(v.norm() <= world.max_speed_bound() + 1e-12);
          const Eigen::Vector3d c = world.ObstaclePosition(i) + ahead * v;
          const double exact = world.ClearanceToAtCenter(i, p, c).distance_m;
          const double bound = world.SweepLowerBound(i, p, ahead);
          CHECK(bound <= exact);
          CHECK(world.SweepLowerBound(i, p, 0.0) <= world.ClearanceTo(i, p).distance_m);
          tight += bound > exact - 1.0;
        }
      }
    }
  }
  CHECK(tight > 1000);  // often within a metre: a bound that holds by being useless would not
}

TEST_CASE("Culled nearest lists and minima equal the exhaustive ones bit for bit",
          "[world][culling]") {
  test::Rng rng(2302);
  int decided_close = 0;  // samples whose third nearest obstacle was within 3.5 m
  for (const auto& scenario : Scenarios()) {
    INFO(scenario->name());
    World culled(scenario, 0.3);
    for (uint64_t seed = 0; seed < 5; ++seed) {
      culled.SetEpisode(SampleEpisode(*scenario, seed));
      World exhaustive = culled;
      exhaustive.set_exhaustive(true);
      CHECK(exhaustive.exhaustive());
      CHECK_FALSE(culled.exhaustive());
      const int n = static_cast<int>(culled.active().size());
      for (int trial = 0; trial < 300; ++trial) {
        const double t = rng.Uniform(0, 200);
        culled.SetTime(t);
        exhaustive.SetTime(t);
        const Eigen::Vector3d p = RandomPoint(culled, rng);
        for (int k : {1, 2, 3, 5, n, n + 2}) {
          std::vector<ObstacleClearance> a(k), b(k), am(k), bm(k);
          const int na = culled.NearestK(p, k, a.data());
          REQUIRE(na == exhaustive.NearestK(p, k, b.data()));
          REQUIRE(na == std::min(k, n));
          for (int j = 0; j < na; ++j) CHECK(Same(a[j], b[j]));
          int n_all = -1, n_moving = -1, e_all = -1, e_moving = -1;
          culled.NearestK(p, k, a.data(), &n_all, am.data(), &n_moving);
          exhaustive.NearestK(p, k, b.data(), &e_all, bm.data(), &e_moving);
          REQUIRE(n_all == e_all);
          REQUIRE(n_moving == e_moving);
          for (int j = 0; j < n_all; ++j) CHECK(Same(a[j], b[j]));
          for (int j = 0; j < n_moving; ++j) {
            CHECK(Same(am[j], bm[j]));
            CHECK(scenario->obstacles()[am[j].obstacle].dynamic);
          }
          if (k == 3 && na == 3) decided_close += a[2].distance_m < 3.5;
        }
        CHECK(SameBits(culled.MinClearance(p), exhaustive.MinClearance(p)));
        const double later = t + rng.Uniform(0, 5);
        CHECK(SameBits(culled.MinClearanceAt(p, later), exhaustive.MinClearanceAt(p, later)));
      }
    }
  }
  CHECK(decided_close > 300);
}

TEST_CASE("Equal clearances keep the active order, culled or not", "[world][culling]") {
  // Two spheres mirrored about p (the same clearance to the bit), listed static-first: a
  // static pair, and the moving pair after the statics even though they are nearer.
  const auto scenario = std::make_shared<const Scenario>(Scenario::FromYaml(R"(
name: ties
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
start: [5, 5, 5]
goal: [55, 55, 5]
static_obstacles:
  - {name: east, shape: sphere, radius: 2, position: [35, 30, 10]}
  - {name: west, shape: sphere, radius: 2, position: [25, 30, 10]}
  - {name: far, shape: box, size: [1, 1, 1], position: [50, 10, 10]}
dynamic_obstacles:
  - {name: north, shape: sphere, radius: 1, trajectory: {type: static, position: [30, 34, 10]}}
  - {name: south, shape: sphere, radius: 1, trajectory: {type: static, position: [30, 26, 10]}}
)",
                                                                               "ties.yaml"));
  World culled(scenario, 0.5);  // radii and offsets exact in binary: exact ties
  World exhaustive = culled;
  exhaustive.set_exhaustive(true);
  const Eigen::Vector3d p(30, 30, 10);
  for (const World* w : {&culled, &exhaustive}) {
    ObstacleClearance all[4], moving[4];
    int n_all = 0, n_moving = 0;
    w->NearestK(p, 4, all, &n_all, moving, &n_moving);
    REQUIRE(n_all == 4);
    REQUIRE(n_moving == 2);
    // north, south at 4 − 1 − 0.5 = 2.5; east, west at 5 − 2 − 0.5 = 2.5 as well.
    CHECK(all[0].distance_m == 2.5);
    CHECK(all[3].distance_m == 2.5);
    CHECK(scenario->obstacles()[all[0].obstacle].name == "east");
    CHECK(scenario->obstacles()[all[1].obstacle].name == "west");
    CHECK(scenario->obstacles()[all[2].obstacle].name == "north");
    CHECK(scenario->obstacles()[all[3].obstacle].name == "south");
    CHECK(scenario->obstacles()[moving[0].obstacle].name == "north");
    CHECK(scenario->obstacles()[moving[1].obstacle].name == "south");
  }
}

TEST_CASE("Obstacles outside the episode answer from their trajectory", "[world][culling]") {
  const auto scenario = test::LoadShared("configs/scenarios/paper_test.yaml");
  World world(scenario, 0.3);
  const EpisodeSample sample = SampleEpisode(*scenario, 3);  // 7 of the 8 moving ones
  world.SetEpisode(sample);
  world.SetTime(12.3);
  int inactive = -1;
  for (int j = 0; j < scenario->num_dynamic(); ++j) {
    const int i = scenario->dynamic_index(j);
    if (std::find(world.active().begin(), world.active().end(), i) == world.active().end()) {
      inactive = i;
    }
  }
  REQUIRE(inactive >= 0);
  const Eigen::Vector3d center = world.trajectory(inactive).Position(12.3);
  const Eigen::Vector3d p(20, 20, 6);
  CHECK(world.ObstaclePosition(inactive) == center);
  CHECK(Same(world.ClearanceTo(inactive, p), world.ClearanceToAtCenter(inactive, p, center)));
  CHECK(Same(world.ClearanceTo(inactive, p), world.ClearanceToAt(inactive, p, 12.3)));
}

}  // namespace
}  // namespace uavnav::geometry
