// World's queries through the spatial index against the same World without it (the culled
// walk over every obstacle) and with every exact clearance computed (set_exhaustive), bit for
// bit, over random states on large random maps (thousands of obstacles) and the shipped
// scenarios; what the visiting queries leave out against exact clearances; rays with and
// without the index; whole flights through a large map compared step by step.
#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "same_bits.h"
#include "test_support.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/random_map.h"
#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/tracked_obstacle.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

using testing::SameBits;

bool Same(const ObstacleClearance& a, const ObstacleClearance& b) {
  return a.obstacle == b.obstacle && SameBits(a.distance_m, b.distance_m) &&
         testing::SameVector(a.nearest_point, b.nearest_point);
}

std::shared_ptr<const Scenario> LargeMap(int num_static, int num_moving, double side,
                                         uint64_t seed) {
  RandomMapSpec spec;
  spec.num_static = num_static;
  spec.num_moving = num_moving;
  spec.side_m = side;
  spec.seed = seed;
  return RandomMapScenario(spec);
}

// Two large maps (a 1.1 km town and a dense 300 m block), the fixed test scenario and layouts.
std::vector<std::shared_ptr<const Scenario>> Scenarios() {
  std::vector<std::shared_ptr<const Scenario>> out{
      LargeMap(3000, 300, 0.0, 11), LargeMap(1500, 400, 300.0, 12),
      test::LoadShared("configs/scenarios/paper_test.yaml")};
  const LayoutPathCheck any = [](const std::shared_ptr<const Scenario>&,
                                 const LayoutConstraints&) { return true; };
  for (const char* file : {"generated_test.yaml", "missions_test.yaml"}) {
    const auto generator = test::LoadShared(std::string("configs/scenarios/") + file);
    for (uint64_t index = 0; index < 2; ++index) {
      out.push_back(SampleLayout(*generator, index, any));
    }
  }
  return out;
}

// Uniform in the bounds, near the mission's line, or near (in, on, just outside) a random
// active obstacle, in turn.
Eigen::Vector3d RandomPoint(const World& world, test::Rng& rng) {
  const Scenario& s = world.scenario();
  const double u = rng.Uniform();
  if (u < 0.2 || world.active().empty()) {
    Eigen::Vector3d p;
    for (int a = 0; a < 3; ++a) p[a] = rng.Uniform(s.bounds_min()[a], s.bounds_max()[a]);
    return p;
  }
  if (u < 0.5) {
    const Eigen::Vector3d offset(rng.Uniform(-15, 15), rng.Uniform(-15, 15), rng.Uniform(-5, 5));
    return s.start() + rng.Uniform() * (s.goal() - s.start()) + offset;
  }
  const int i = world.active()[static_cast<size_t>(rng.Uniform() * world.active().size())];
  const Eigen::Vector3d dir =
      Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
  return world.ObstaclePosition(i) +
         rng.Uniform(0.0, 1.5) * s.obstacles()[i].shape.BoundingRadius() * dir;
}

Eigen::Vector3d RandomDirection(test::Rng& rng) {
  return Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
}

// The three Worlds of a comparison: with the index, without it, and exhaustive.
struct Trio {
  World indexed, unindexed, exhaustive;
  explicit Trio(const World& w) : indexed(w), unindexed(w), exhaustive(w) {
    indexed.set_indexed(true);
    unindexed.set_indexed(false);
    exhaustive.set_exhaustive(true);
  }
  void SetTime(double t) {
    for (World* w : {&indexed, &unindexed, &exhaustive}) w->SetTime(t);
  }
};

// Every nearest list, minimum and visiting query of the three Worlds at p, compared (without
// `full`, the exhaustive World's part is left to the unindexed one, which the culling tests
// hold to it).
void CompareAt(const Trio& w, const Eigen::Vector3d& p, test::Rng& rng, bool full = true) {
  const World& exhaustive = full ? w.exhaustive : w.unindexed;
  const int n = static_cast<int>(w.indexed.active().size());
  for (int k : {1, 3, 5}) {
    std::vector<ObstacleClearance> a(k), b(k), c(k), am(k), bm(k), cm(k);
    const int na = w.indexed.NearestK(p, k, a.data());
    REQUIRE(na == std::min(k, n));
    REQUIRE(na == w.unindexed.NearestK(p, k, b.data()));
    REQUIRE(na == exhaustive.NearestK(p, k, c.data()));
    for (int j = 0; j < na; ++j) {
      CHECK(Same(a[j], b[j]));
      CHECK(Same(a[j], c[j]));
    }
    int n1 = -1, m1 = -1, n2 = -1, m2 = -1, n3 = -1, m3 = -1;
    w.indexed.NearestK(p, k, a.data(), &n1, am.data(), &m1);
    w.unindexed.NearestK(p, k, b.data(), &n2, bm.data(), &m2);
    exhaustive.NearestK(p, k, c.data(), &n3, cm.data(), &m3);
    REQUIRE(n1 == n3);
    REQUIRE(n2 == n3);
    REQUIRE(m1 == m3);
    REQUIRE(m2 == m3);
    for (int j = 0; j < n1; ++j) CHECK(Same(a[j], c[j]));
    for (int j = 0; j < m1; ++j) CHECK(Same(am[j], cm[j]));
  }
  CHECK(SameBits(w.indexed.MinClearance(p), exhaustive.MinClearance(p)));
  const double later = w.indexed.time() + rng.Uniform(0, 5);
  CHECK(SameBits(w.indexed.MinClearanceAt(p, later), exhaustive.MinClearanceAt(p, later)));
  CHECK(SameBits(w.indexed.MinClearanceAt(p, later), w.unindexed.MinClearanceAt(p, later)));
  CHECK(SameBits(w.indexed.MinStaticClearance(p), w.unindexed.MinStaticClearance(p)));
  if (full) {
    double static_min = std::numeric_limits<double>::infinity();
    for (int i = 0; i < w.indexed.scenario().num_static(); ++i) {
      static_min = std::min(static_min, exhaustive.ClearanceTo(i, p).distance_m);
    }
    CHECK(SameBits(w.indexed.MinStaticClearance(p), static_min));
  }
  // ForEachWithin: exactly the walk over active() skipping by SweepLowerBound, in its order.
  for (const double extrapolation : {0.0, 0.1, rng.Uniform(0, 3)}) {
    const double range = rng.Uniform(-1, 40);
    std::vector<int> walked, got, unindexed;
    for (int i : exhaustive.active()) {
      if (exhaustive.SweepLowerBound(i, p, extrapolation) < range) walked.push_back(i);
    }
    w.indexed.CandidatesNear(p, range, extrapolation, &got);
    w.unindexed.CandidatesNear(p, range, extrapolation, &unindexed);
    CHECK(got == walked);
    CHECK(unindexed == walked);
    // The map's static part alone (a UAV's moving obstacles come from tracks).
    std::vector<int> walked_static, got_static;
    for (int i : walked) {
      if (!exhaustive.scenario().obstacles()[i].dynamic) walked_static.push_back(i);
    }
    w.indexed.CandidatesNear(p, range, extrapolation, &got_static, /*static_only=*/true);
    CHECK(got_static == walked_static);
  }
}

TEST_CASE("Indexed nearest lists, minima and candidates equal the unindexed ones bit for bit",
          "[world][index]") {
  test::Rng rng(3310);
  int close = 0;  // samples with the third nearest obstacle within 3.5 m
  for (const auto& scenario : Scenarios()) {
    INFO(scenario->name() << ": " << scenario->obstacles().size() << " obstacles");
    World base(scenario, 0.3);
    for (uint64_t seed = 0; seed < 3; ++seed) {
      base.SetEpisode(SampleEpisode(*scenario, seed));
      Trio w(base);
      CHECK(w.indexed.indexed());
      CHECK_FALSE(w.unindexed.indexed());
      REQUIRE(w.indexed.static_index());
      CHECK_FALSE(w.unindexed.static_index());
      for (int trial = 0; trial < 120; ++trial) {
        w.SetTime(rng.Uniform(0, 300));
        const Eigen::Vector3d p = RandomPoint(w.indexed, rng);
        CompareAt(w, p, rng);
        ObstacleClearance nearest[3];
        if (w.indexed.NearestK(p, 3, nearest) == 3) close += nearest[2].distance_m < 3.5;
      }
    }
    // Faster obstacles: the extrapolated candidates grow with the speed bound.
    Trio fast(base);
    for (World* world : {&fast.indexed, &fast.unindexed, &fast.exhaustive}) {
      world->SetObstacleSpeedScale(3.0);
    }
    for (int trial = 0; trial < 40; ++trial) {
      fast.SetTime(rng.Uniform(0, 300));
      CompareAt(fast, RandomPoint(fast.indexed, rng), rng);
    }
  }
  CHECK(close > 200);
}

TEST_CASE("The static visiting queries leave out only obstacles clear of the range",
          "[world][index]") {
  test::Rng rng(3311);
  int visited_total = 0, left_out = 0;
  for (const auto& scenario : Scenarios()) {
    INFO(scenario->name());
    const World world(scenario, 0.3);
    const int num_static = scenario->num_static();
    for (int trial = 0; trial < 60; ++trial) {
      const Eigen::Vector3d p = RandomPoint(world, rng);
      const Eigen::Vector3d q = p + rng.Uniform(0, 20) * RandomDirection(rng);
      const double range = rng.Uniform(0, 10);
      std::vector<char> near(num_static, 0), along(num_static, 0);
      world.ForEachStaticWithin(p, range, [&](int i) {
        REQUIRE(i < num_static);
        CHECK(near[i] == 0);
        near[i] = 1;
        return true;
      });
      world.ForEachStaticNearSegment(p, q, range, [&](int i) {
        along[i] = 1;
        return true;
      });
      for (int i = 0; i < num_static; ++i) {
        visited_total += near[i];
        if (!near[i]) {
          ++left_out;
          CHECK(world.ClearanceTo(i, p).distance_m > range);
        }
        if (!along[i]) {
          for (int s = 0; s <= 10; ++s) {
            CHECK(world.ClearanceTo(i, p + (s / 10.0) * (q - p)).distance_m > range);
          }
        }
      }
    }
  }
  CHECK(visited_total > 100);
  CHECK(left_out > 100000);  // the index rules out most of a large map
}

TEST_CASE("Rays with the index equal rays without it bit for bit", "[world][index][rays]") {
  test::Rng rng(3312);
  std::vector<Eigen::Vector3d> directions;
  for (int j = 0; j < 34; ++j) directions.push_back(RandomDirection(rng));
  directions.push_back(Eigen::Vector3d::UnitX());  // axis-parallel rays: zero components
  directions.push_back(-Eigen::Vector3d::UnitZ());
  for (const auto& scenario : Scenarios()) {
    INFO(scenario->name());
    World indexed(scenario, 0.3);
    indexed.SetEpisode(SampleEpisode(*scenario, 1));
    World unindexed = indexed;
    unindexed.set_indexed(false);
    for (int trial = 0; trial < 60; ++trial) {
      const double t = rng.Uniform(0, 200);
      indexed.SetTime(t);
      unindexed.SetTime(t);
      const RayScene fast = RayScene::FromWorld(indexed, RayTargets::kStatic);
      const RayScene slow = RayScene::FromWorld(unindexed, RayTargets::kStatic);
      CHECK(fast.indexed());
      CHECK_FALSE(slow.indexed());
      const RayScene all = RayScene::FromWorld(indexed, RayTargets::kAll);
      RayScene all_slow = all;
      all_slow.set_indexed(false);
      const Eigen::Vector3d p = RandomPoint(indexed, rng);
      for (const double range : {12.0, rng.Uniform(0.5, 60), 1e9}) {
        std::vector<double> a(directions.size()), b(directions.size()), c(directions.size()),
            d(directions.size());
        fast.CastMany(p, directions, range, a.data());
        slow.CastMany(p, directions, range, b.data());
        all.CastMany(p, directions, range, c.data());
        all_slow.CastMany(p, directions, range, d.data());
        for (size_t j = 0; j < directions.size(); ++j) {
          CHECK(SameBits(a[j], b[j]));
          CHECK(SameBits(c[j], d[j]));
          CHECK(SameBits(fast.Cast(p, directions[j], range), a[j]));
          CHECK(SameBits(all.Cast(p, directions[j], range), all_slow.Cast(p, directions[j], range)));
          for (const RayTargets targets : {RayTargets::kStatic, RayTargets::kAll}) {
            CHECK(SameBits(RayCast(indexed, p, directions[j], range, targets),
                           RayCast(unindexed, p, directions[j], range, targets)));
          }
          CHECK(SameBits(RayCast(indexed, p, directions[j], range, RayTargets::kAll), c[j]));
        }
      }
    }
  }
}

TEST_CASE("Shapes added after the index are still cast against", "[world][index][rays]") {
  const auto scenario = LargeMap(400, 0, 300.0, 13);
  const World world(scenario, 0.3);
  RayScene scene = RayScene::FromWorld(world, RayTargets::kStatic);
  Obstacle wall;
  wall.shape.type = ShapeType::kBox;
  wall.shape.box_size_m = Eigen::Vector3d(1, 40, 40);
  const Eigen::Vector3d p(150, 150, 20);
  scene.Add(wall, p + Eigen::Vector3d(3.5, 0, 0));  // its face 3 m ahead along +x
  CHECK(scene.Cast(p, Eigen::Vector3d::UnitX(), 50.0) <= 3.0);
  double range = 0.0;
  scene.CastMany(p, {Eigen::Vector3d::UnitX()}, 50.0, &range);
  CHECK(range <= 3.0);
  RayScene rebuilt = scene;
  rebuilt.BuildIndex();
  CHECK(SameBits(rebuilt.Cast(p, Eigen::Vector3d::UnitX(), 50.0),
                 scene.Cast(p, Eigen::Vector3d::UnitX(), 50.0)));
}

TEST_CASE("Flights through a large map answer alike with and without the index, step by step",
          "[world][index][episode]") {
  // A UAV flies each episode from start to goal at 2 m/s, every other 3 s straight at the
  // centre of its nearest obstacle instead (close passes, contacts, insides), 0.1 s steps; at
  // every step the three Worlds' lists, minima, candidates and rays are compared.
  const auto scenario = LargeMap(2000, 400, 700.0, 14);
  test::Rng rng(3313);
  std::vector<Eigen::Vector3d> directions;
  for (int j = 0; j < 34; ++j) directions.push_back(RandomDirection(rng));
  int steps = 0, close = 0;
  for (uint64_t seed = 0; seed < 2; ++seed) {
    World base(scenario, 0.3);
    base.SetEpisode(SampleEpisode(*scenario, seed));
    Trio w(base);
    const RayScene fast = RayScene::FromWorld(w.indexed, RayTargets::kStatic);
    RayScene slow = fast;
    slow.set_indexed(false);
    Eigen::Vector3d p = scenario->start();
    for (int step = 0; step < 1500 && (p - scenario->goal()).norm() > 1.0; ++step, ++steps) {
      w.SetTime(0.1 * step);
      CompareAt(w, p, rng, step % 10 == 0);
      std::vector<double> a(directions.size()), b(directions.size());
      fast.CastMany(p, directions, 15.0, a.data());
      slow.CastMany(p, directions, 15.0, b.data());
      for (size_t j = 0; j < directions.size(); ++j) CHECK(SameBits(a[j], b[j]));
      ObstacleClearance nearest;
      const bool has_nearest = w.indexed.NearestK(p, 1, &nearest) == 1;
      close += has_nearest && nearest.distance_m < 1.0;
      Eigen::Vector3d target = scenario->goal();
      if ((step / 30) % 2 == 1 && has_nearest && nearest.distance_m < 30.0) {
        target = w.indexed.ObstaclePosition(nearest.obstacle);
      }
      if ((target - p).norm() > 1e-6) p += 0.2 * (target - p).normalized();
      p.z() = std::max(p.z(), 1.0);
    }
  }
  CHECK(steps > 1500);
  CHECK(close > 50);  // steps within 1 m of an obstacle (or inside)
}

TEST_CASE("Tracks within a range are TrackAll's entries that can come that near",
          "[world][index]") {
  const auto scenario = LargeMap(1500, 400, 300.0, 16);
  World world(scenario, 0.3);
  world.SetEpisode(SampleEpisode(*scenario, 2));
  test::Rng rng(3316);
  int kept = 0;
  for (int trial = 0; trial < 200; ++trial) {
    world.SetTime(rng.Uniform(0, 300));
    const Eigen::Vector3d p = RandomPoint(world, rng);
    const double range = rng.Uniform(0, 30);
    std::vector<TrackedObstacle> all, near, expected;
    TrackAll(world, &all);
    TrackWithin(world, p, range, &near);
    for (const TrackedObstacle& t : all) {
      if (world.SweepLowerBound(t.obstacle, p, 0.0) < range) {
        expected.push_back(t);
      } else {
        CHECK(world.ClearanceTo(t.obstacle, p).distance_m >= range);  // what is left out
      }
    }
    REQUIRE(near.size() == expected.size());
    for (size_t k = 0; k < near.size(); ++k) {
      CHECK(near[k].obstacle == expected[k].obstacle);
      CHECK(testing::SameVector(near[k].center, expected[k].center));
      CHECK(testing::SameVector(near[k].velocity, expected[k].velocity));
    }
    kept += static_cast<int>(near.size());
  }
  CHECK(kept > 100);
}

TEST_CASE("Equal clearances keep the active order with the index", "[world][index]") {
  // Two spheres mirrored about p at the same clearance to the bit, the moving pair (listed
  // after the statics) at it too: the lists follow active() order. 60 small spheres far away
  // make it a map the index serves (World::kIndexMinObstacles).
  std::string yaml = R"(
name: ties
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
start: [5, 5, 5]
goal: [55, 55, 5]
static_obstacles:
  - {name: east, shape: sphere, radius: 2, position: [35, 30, 10]}
  - {name: west, shape: sphere, radius: 2, position: [25, 30, 10]}
  - {name: far, shape: box, size: [1, 1, 1], position: [50, 10, 10]}
  - {name: box_n, shape: box, size: [2, 2, 2], position: [30, 36.5, 10]}
)";
  for (int k = 0; k < 60; ++k) {
    yaml += "  - {name: pad" + std::to_string(k) + ", shape: sphere, radius: 0.25, position: [" +
            std::to_string(k) + ", 59, 29]}\n";
  }
  yaml += R"(dynamic_obstacles:
  - {name: north, shape: sphere, radius: 1, trajectory: {type: static, position: [30, 34, 10]}}
  - {name: south, shape: sphere, radius: 1, trajectory: {type: static, position: [30, 26, 10]}}
)";
  const auto scenario = std::make_shared<const Scenario>(Scenario::FromYaml(yaml, "ties.yaml"));
  World indexed(scenario, 0.5);
  REQUIRE(indexed.indexed());
  REQUIRE(static_cast<int>(indexed.active().size()) >= World::kIndexMinObstacles);
  const int north = scenario->num_static(), south = north + 1;
  const Eigen::Vector3d p(30, 30, 10);
  ObstacleClearance all[5], moving[5];
  int n_all = 0, n_moving = 0;
  indexed.NearestK(p, 5, all, &n_all, moving, &n_moving);
  REQUIRE(n_all == 5);
  REQUIRE(n_moving == 2);
  // east, west, north, south at 2.5 m (in active() order), then box_n at 5.5 − 0.5 = 5 m.
  const std::vector<int> order = {0, 1, north, south, 3};
  for (int k = 0; k < 5; ++k) CHECK(all[k].obstacle == order[k]);
  CHECK(all[3].distance_m == 2.5);
  CHECK(moving[0].obstacle == north);
  ObstacleClearance first;
  REQUIRE(indexed.NearestK(p, 1, &first) == 1);
  CHECK(first.obstacle == 0);
  std::vector<int> near;
  indexed.CandidatesNear(p, 2.6, 0.0, &near);
  CHECK(near == std::vector<int>{0, 1, north, south});
}

TEST_CASE("The index switch: the default, copies, and the process-wide default",
          "[world][index]") {
  const auto scenario = LargeMap(50, 5, 500.0, 15);
  REQUIRE(SpatialIndexDefault());
  World on(scenario, 0.3);
  CHECK(on.indexed());
  SetSpatialIndexDefault(false);
  World off(scenario, 0.3);
  SetSpatialIndexDefault(true);
  CHECK_FALSE(off.indexed());
  const World copy = off;
  CHECK_FALSE(copy.indexed());
  CHECK(World(scenario, 0.3).indexed());
  CHECK_FALSE(RayScene::FromWorld(off, RayTargets::kStatic).indexed());
}

}  // namespace
}  // namespace uavnav::geometry
