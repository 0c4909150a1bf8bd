// The planners' culled motion check (planning/src/ompl_problem.cpp, not installed) against OMPL's
// own DiscreteMotionValidator, which asks every obstacle at every state: the same answer (and
// the same last valid state) for many random motions, near and far from the obstacles.
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <catch2/catch.hpp>
#include <vector>

#include "../../planning/src/ompl_problem.h"
#include "planning_test_support.h"
#include "uavnav/core/random.h"

namespace uavnav::planning {
namespace {

namespace ob = ompl::base;

// The three static shapes (a tilted cylinder, boxes long along x, y and z) and two extra spheres
// in a 40 x 20 x 15 m room.
constexpr const char* kMixedScene = R"(
name: mixed
bounds: {min: [0, 0, 0], max: [40, 20, 15]}
start: [2, 2, 2]
goal: [38, 18, 13]
static_obstacles:
  - {name: pillar, shape: cylinder, radius: 2.0, height: 9, position: [12, 8, 4.5], rpy: [25, 10, 0]}
  - {name: ball, shape: sphere, radius: 2.5, position: [26, 13, 7]}
  - {name: slab, shape: box, size: [6, 2, 8], position: [20, 5, 6], rpy: [0, 0, 35]}
  - {name: beam, shape: box, size: [1, 9, 2], position: [31, 11, 10], rpy: [10, 0, 0]}
  - {name: fin, shape: box, size: [7, 1, 2], position: [6, 15, 12], rpy: [0, 0, 0]}
)";

void SetState(ob::State* state, const Eigen::Vector3d& p) {
  auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  for (int i = 0; i < 3; ++i) s->values[i] = p[i];
}

TEST_CASE("the bounded validity check answers as the exact clearance", "[planning]") {
  const auto scene = test::SceneFromYaml(kMixedScene);
  const geometry::World world(scene, 0.3);
  const std::vector<SphereObstacle> extra = {{{8, 15, 9}, 1.8}, {{33, 6, 4}, 2.2}};
  const ClearanceField field(&world, 0.3, nullptr, &extra);
  core::Rng rng(15);
  int valid = 0, invalid = 0;
  for (int k = 0; k < 50000; ++k) {
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) p[i] = rng.Uniform(0.0, scene->bounds_max()[i]);
    const double required = k % 2 == 0 ? 2.0 + kValidityMarginM : rng.Uniform(0.0, 6.0);
    const bool expected = field.Clearance(p) >= required;  // FCL for every obstacle
    INFO("p " << p.transpose() << ", required " << required);
    REQUIRE(field.ClearanceAtLeast(p, required) == expected);
    (expected ? valid : invalid)++;
  }
  CHECK(valid > 10000);
  CHECK(invalid > 10000);
}

TEST_CASE("the culled motion check answers as OMPL's discrete one", "[planning]") {
  const auto scene = test::SceneFromYaml(kMixedScene);
  const geometry::World world(scene, 0.3);
  const std::vector<SphereObstacle> extra = {{{8, 15, 9}, 1.8}, {{33, 6, 4}, 2.2}};
  const ClearanceField field(&world, 0.3, nullptr, &extra);
  const double required = 2.0 + kValidityMarginM;
  for (const bool monotone : {false, true}) {
    PlannerConfig config;
    config.monotone_altitude = monotone;
    const internal::OmplProblem problem = internal::MakeOmplProblem(
        config, scene->bounds_min(), scene->bounds_max(), &field, required, scene->start(),
        scene->goal(), 1);
    const ob::SpaceInformationPtr& si = problem.si;
    const ob::DiscreteMotionValidator exhaustive(si);
    core::Rng rng(monotone ? 17 : 16);
    ob::State* s1 = si->allocState();
    ob::State* s2 = si->allocState();
    ob::State* last_culled = si->allocState();
    ob::State* last_exhaustive = si->allocState();
    int valid = 0, invalid = 0, checked = 0;
    for (int k = 0; k < 20000; ++k) {
      // Short and long motions (up to the room's diagonal) from anywhere in the room.
      Eigen::Vector3d a, b;
      for (int i = 0; i < 3; ++i) a[i] = rng.Uniform(0.0, scene->bounds_max()[i]);
      const double length = k % 2 == 0 ? rng.Uniform(0.0, 4.0) : rng.Uniform(0.0, 45.0);
      Eigen::Vector3d direction(rng.Normal(), rng.Normal(), rng.Normal());
      b = a + length * direction.normalized();
      b = b.cwiseMax(scene->bounds_min()).cwiseMin(scene->bounds_max());
      // OMPL's validator assumes a valid first state, as the planners guarantee.
      if (!field.ClearanceAtLeast(a, required)) continue;
      ++checked;
      SetState(s1, a);
      SetState(s2, b);
      const bool descends = b.z() < a.z() - 1e-9;
      const bool expected = exhaustive.checkMotion(s1, s2) && !(monotone && descends);
      INFO("motion " << k << ": " << a.transpose() << " -> " << b.transpose());
      REQUIRE(si->checkMotion(s1, s2) == expected);
      (expected ? valid : invalid)++;
      if (monotone && descends) continue;  // OMPL's has no climbing rule to compare with
      std::pair<ob::State*, double> culled(last_culled, -1.0), full(last_exhaustive, -1.0);
      REQUIRE(si->getMotionValidator()->checkMotion(s1, s2, culled) ==
              exhaustive.checkMotion(s1, s2, full));
      if (!expected) {
        REQUIRE(culled.second == full.second);
        REQUIRE(internal::ToVector(last_culled) == internal::ToVector(last_exhaustive));
      }
    }
    for (ob::State* s : {s1, s2, last_culled, last_exhaustive}) si->freeState(s);
    // Both kinds of answer occur often (the test is not passed by answering one way).
    CHECK(checked > 12000);
    CHECK(valid > 2000);
    CHECK(invalid > 2000);
  }
}

}  // namespace
}  // namespace uavnav::planning
