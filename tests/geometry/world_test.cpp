// World: episode sampling, time, nearest-k ordering, future-time queries, velocities.
#include <set>

#include <catch2/catch.hpp>

#include "test_support.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

TEST_CASE("Episode samples depend on the seed alone", "[world][episode]") {
  const auto scenario = test::LoadShared("configs/scenarios/paper_test.yaml");
  const EpisodeSample a = SampleEpisode(*scenario, 42), b = SampleEpisode(*scenario, 42);
  CHECK(a.active_dynamic == b.active_dynamic);
  CHECK(a.phase_s == b.phase_s);
  CHECK(a.active_dynamic.size() == 7);
  std::set<std::vector<int>> subsets;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const EpisodeSample s = SampleEpisode(*scenario, seed);
    subsets.insert(s.active_dynamic);
    for (size_t j = 0; j < s.phase_s.size(); ++j) {
      const double period = scenario->obstacles()[scenario->dynamic_index(j)].trajectory.period_s();
      CHECK(s.phase_s[j] >= 0);
      CHECK(s.phase_s[j] < period);
    }
  }
  CHECK(subsets.size() == 8);  // all eight 7-of-8 subsets appear over 200 seeds
  CHECK(SampleEpisode(*scenario, 1).phase_s != SampleEpisode(*scenario, 2).phase_s);
}

TEST_CASE("Subsets are drawn uniformly", "[world][episode]") {
  const auto scenario = test::LoadShared("configs/scenarios/paper_train.yaml");  // 5 of 8
  std::vector<int> count(8, 0);
  const int n = 8000;
  for (uint64_t seed = 0; seed < n; ++seed) {
    for (int j : SampleEpisode(*scenario, seed).active_dynamic) count[j]++;
  }
  // Each obstacle is active with probability 5/8; chi-square over 8 cells, 7 dof, p = 0.001: 24.3.
  double chi2 = 0;
  const double expected = n * 5.0 / 8.0;
  for (int c : count) chi2 += (c - expected) * (c - expected) / expected;
  CHECK(chi2 < 24.3);
}

TEST_CASE("The world follows the episode's phases and time", "[world]") {
  const auto scenario = test::LoadShared("configs/scenarios/paper_test.yaml");
  World world(scenario, 0.3);
  CHECK(world.active().size() == 13);  // every obstacle before an episode is set
  const EpisodeSample sample = SampleEpisode(*scenario, 5);
  world.SetEpisode(sample);
  REQUIRE(world.active().size() == 12);
  world.SetTime(3.7);
  for (int j : sample.active_dynamic) {
    const int i = scenario->dynamic_index(j);
    const Trajectory& tr = scenario->obstacles()[i].trajectory;
    CHECK((world.ObstaclePosition(i) - tr.WithPhase(sample.phase_s[j]).Position(3.7)).norm() < 1e-12);
    CHECK((world.ObstacleVelocity(i) - tr.WithPhase(sample.phase_s[j]).Velocity(3.7)).norm() < 1e-12);
  }
  // A query at a future time equals moving the world there.
  const Eigen::Vector3d p(25, 25, 7);
  World later = world;
  later.SetTime(4.9);
  for (int i : world.active()) {
    CHECK(world.ClearanceToAt(i, p, 4.9).distance_m == Approx(later.ClearanceTo(i, p).distance_m).margin(1e-12));
  }
  CHECK(world.MinClearanceAt(p, 4.9) == Approx(later.MinClearance(p)).margin(1e-12));
  // The copy is independent.
  CHECK(world.time() == 3.7);
}

TEST_CASE("NearestK returns the k smallest clearances in ascending order", "[world]") {
  const auto scenario = test::LoadShared("configs/scenarios/paper_test.yaml");
  World world(scenario, 0.3);
  world.SetEpisode(SampleEpisode(*scenario, 9));
  test::Rng rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    world.SetTime(rng.Uniform(0, 100));
    const Eigen::Vector3d p(rng.Uniform(0, 60), rng.Uniform(0, 60), rng.Uniform(0.5, 30));
    std::vector<ObstacleClearance> all;
    world.Clearances(p, &all);
    std::sort(all.begin(), all.end(),
              [](const auto& x, const auto& y) { return x.distance_m < y.distance_m; });
    ObstacleClearance nearest[3];
    REQUIRE(world.NearestK(p, 3, nearest) == 3);
    for (int k = 0; k < 3; ++k) CHECK(nearest[k].distance_m == all[k].distance_m);
    CHECK(world.MinClearance(p) == all[0].distance_m);
  }
}

}  // namespace
}  // namespace uavnav::geometry
