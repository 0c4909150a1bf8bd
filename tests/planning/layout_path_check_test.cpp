// The shipped generator files with the OMPL path check (planning/layout_path_check.h): every
// sampled layout keeps its constraints (the test's own distances), and an independent RRT* run
// (other seed, larger budget) finds a climbing path at the safety distance past its static
// obstacles, verified with the planner's exact clearance along the path.
#include "uavnav/planning/layout_path_check.h"

#include <memory>
#include <set>

#include <catch2/catch.hpp>

#include "geometry/layout_checks.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::planning {
namespace {

void CheckFile(const std::string& file, uint64_t first_seed) {
  INFO(file);
  const auto gen = test::LoadShared(file);
  const geometry::LayoutPathCheck check = MakeLayoutPathCheck();
  PlannerConfig independent;
  independent.max_iterations = 60000;
  independent.iterations_after_first_solution = 500;
  independent.time_limit_s = 60;
  independent.monotone_altitude = true;
  independent.seed = 424242;
  std::set<geometry::TrajectoryType> kinds;
  for (int i = 0; i < 25; ++i) {
    const uint64_t seed = first_seed + 10 * static_cast<uint64_t>(i);
    const geometry::EpisodeSample sample = geometry::SampleEpisode(*gen, seed, check);
    REQUIRE(sample.layout);
    const geometry::Scenario& layout = *sample.layout;
    INFO(layout.name());
    CHECK(layout.num_static() == 5);
    CHECK(layout.num_dynamic() >= 7);
    CHECK(layout.num_dynamic() <= 8);
    CHECK(layout.start() == Eigen::Vector3d(10, 10, 5));
    CHECK(layout.goal() == Eigen::Vector3d(50, 50, 10));
    for (auto k : test::CheckLayoutConstraints(layout, test::LayoutLimits{})) kinds.insert(k);
    const ReferencePlanner planner(test::StaticOnly(layout), independent);
    const PlanResult plan = planner.Plan();
    CHECK(plan.solved());
    if (plan.solved()) CHECK(planner.PathClearance(plan.waypoints) >= 2.0);
  }
  CHECK(kinds.size() == 6);
}

TEST_CASE("generated_test.yaml's layouts keep their constraints and have a path", "[layout]") {
  CheckFile("configs/scenarios/generated_test.yaml", 1000000);
}

TEST_CASE("generated_train.yaml's layouts keep their constraints and have a path", "[layout]") {
  CheckFile("configs/scenarios/generated_train.yaml", 0);
}

TEST_CASE("Train and test generator files differ only in name and layout stream", "[layout]") {
  const auto train = test::LoadShared("configs/scenarios/generated_train.yaml");
  const auto test_file = test::LoadShared("configs/scenarios/generated_test.yaml");
  CHECK(train->layout()->seed != test_file->layout()->seed);
  // The same index gives different layouts in the two streams.
  const geometry::LayoutPathCheck check = MakeLayoutPathCheck();
  CHECK(geometry::ScenarioToYaml(*geometry::SampleLayout(*train, 100000, check)).substr(40) !=
        geometry::ScenarioToYaml(*geometry::SampleLayout(*test_file, 100000, check)).substr(40));
}

TEST_CASE("The path check rejects a wall across the climbing slab", "[layout]") {
  const char* walled = R"(
name: walled
start: [10, 10, 5]
goal: [50, 50, 10]
static_obstacles:
  - {name: wall, shape: box, size: [2, 120, 30], position: [30, 30, 15], rpy: [0, 0, 45]}
)";
  const auto scene = std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(walled, "w"));
  const geometry::LayoutPathCheck check = MakeLayoutPathCheck();
  CHECK_FALSE(check(scene, geometry::LayoutConstraints{}));
  const char* open = R"(
name: open
start: [10, 10, 5]
goal: [50, 50, 10]
static_obstacles:
  - {name: pillar, shape: cylinder, radius: 3, height: 30, position: [30, 30, 15]}
)";
  CHECK(check(std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(open, "o")),
              geometry::LayoutConstraints{}));
}

TEST_CASE("The path check follows the scenario's vertical envelope", "[layout][mission]") {
  // A goal 15 m below the start, nothing in the way: only a descent reaches it.
  const char* down = R"(
name: down
start: [10, 10, 20]
goal: [50, 50, 5]
static_obstacles:
  - {name: pillar, shape: cylinder, radius: 3, height: 30, position: [30, 30, 15]}
)";
  const auto scene = std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(down, "d"));
  const geometry::LayoutPathCheck check = MakeLayoutPathCheck();
  geometry::LayoutConstraints climbing_only;
  CHECK_FALSE(check(scene, climbing_only));
  geometry::LayoutConstraints descent = climbing_only;
  descent.descent = true;
  CHECK(check(scene, descent));
}

TEST_CASE("missions_test.yaml's layouts keep their constraints and have a path in their envelope",
          "[layout][mission]") {
  const auto gen = test::LoadShared("configs/scenarios/missions_test.yaml");
  const geometry::LayoutPathCheck check = MakeLayoutPathCheck();
  PlannerConfig independent;
  independent.max_iterations = 60000;
  independent.iterations_after_first_solution = 500;
  independent.time_limit_s = 60;
  independent.monotone_altitude = false;  // the file's constraints.descent
  independent.seed = 424242;
  test::LayoutLimits limits;
  limits.cutting_static = 1;
  int descents = 0;
  for (int i = 0; i < 8; ++i) {
    const uint64_t seed = 1000000 + 10 * static_cast<uint64_t>(i);
    const geometry::EpisodeSample sample = geometry::SampleEpisode(*gen, seed, check);
    REQUIRE(sample.layout);
    const geometry::Scenario& layout = *sample.layout;
    INFO(layout.name());
    descents += layout.goal().z() < layout.start().z();
    test::CheckLayoutConstraints(layout, limits);
    const ReferencePlanner planner(test::StaticOnly(layout), independent);
    const PlanResult plan = planner.Plan();
    CHECK(plan.solved());
    if (plan.solved()) CHECK(planner.PathClearance(plan.waypoints) >= 2.0);
  }
  CHECK(descents >= 1);
}

}  // namespace
}  // namespace uavnav::planning
