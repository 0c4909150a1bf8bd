// The suites of issue #32 with the OMPL path check: maps_test's missions and traffic_test's
// layouts have a path at the safety distance past their static obstacles (an independent RRT*
// run, other seed and larger budget, verified with the planner's exact clearance), and the
// suites without the new keys still draw, path check included, the layouts that the code
// before those keys drew (exports of commit a728235 in tests/planning/data/).
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "geometry/layout_checks.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/planning/layout_path_check.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::planning {
namespace {

PlannerConfig Independent() {
  PlannerConfig c;
  c.max_iterations = 60000;
  c.iterations_after_first_solution = 500;
  c.time_limit_s = 60;
  c.monotone_altitude = false;  // the files' constraints.descent
  c.seed = 424242;
  return c;
}

TEST_CASE("Layouts of suites without the new keys are those of the code before them",
          "[layout][map][traffic]") {
  const geometry::LayoutPathCheck check = MakeLayoutPathCheck();
  for (const char* suite : {"missions_test", "generated_test"}) {
    INFO(suite);
    const auto gen = test::LoadShared(std::string("configs/scenarios/") + suite + ".yaml");
    const std::string before = test::ReadSourceFile(std::string("tests/planning/data/") + suite +
                                                    "_layout100000_a728235.yaml");
    REQUIRE(!before.empty());
    CHECK(geometry::ScenarioToYaml(*geometry::SampleLayout(*gen, 100000, check)) == before);
  }
}

TEST_CASE("maps_test's missions keep their constraints and have a path past the map",
          "[layout][map]") {
  const auto gen = test::LoadShared("configs/scenarios/maps_test.yaml");
  const geometry::LayoutPathCheck check = MakeLayoutPathCheck();
  test::LayoutLimits limits;
  limits.cutting_static = 1;
  limits.max_bounding_m = 1.8;
  for (int i = 0; i < 6; ++i) {
    // Two maps, three missions each.
    const uint64_t seed = 1000000 + 20 * static_cast<uint64_t>(i / 3) + 2 * (i % 3);
    const geometry::EpisodeSample sample = geometry::SampleEpisode(*gen, seed, check);
    REQUIRE(sample.layout);
    const geometry::Scenario& layout = *sample.layout;
    INFO(layout.name());
    CHECK(layout.num_static() > 20);
    test::CheckLayoutConstraints(layout, limits);
    const ReferencePlanner planner(test::StaticOnly(layout), Independent());
    const PlanResult plan = planner.Plan();
    CHECK(plan.solved());
    if (plan.solved()) CHECK(planner.PathClearance(plan.waypoints) >= 2.0);
  }
}

TEST_CASE("traffic_test's layouts have a path past their static obstacles", "[layout][traffic]") {
  const auto gen = test::LoadShared("configs/scenarios/traffic_test.yaml");
  const geometry::LayoutPathCheck check = MakeLayoutPathCheck();
  for (uint64_t seed = 1000000; seed < 1000004; ++seed) {
    const geometry::EpisodeSample sample = geometry::SampleEpisode(*gen, seed, check);
    REQUIRE(sample.layout);
    const geometry::Scenario& layout = *sample.layout;
    INFO(layout.name());
    const double length = (layout.goal() - layout.start()).norm();
    CHECK(layout.num_dynamic() >= std::floor(20 * length / 100));
    const ReferencePlanner planner(test::StaticOnly(layout), Independent());
    const PlanResult plan = planner.Plan();
    CHECK(plan.solved());
    if (plan.solved()) CHECK(planner.PathClearance(plan.waypoints) >= 2.0);
  }
}

}  // namespace
}  // namespace uavnav::planning
