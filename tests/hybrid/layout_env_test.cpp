// UavNavEnv and evaluation on a generator scenario (configs/scenarios/generated_test.yaml):
// the env flies each seed's layout, reuses it within a layout, observes the layout's
// obstacles, and the RRT* tracker plans per layout and mostly succeeds.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/planning/layout_path_check.h"

namespace uavnav::hybrid {
namespace {

std::shared_ptr<const geometry::Scenario> Load(const char* file) {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(std::string(UAVNAV_SOURCE_DIR "/configs/scenarios/") + file));
}

TEST_CASE("The env flies the layout of each seed", "[env][layout]") {
  const auto gen = Load("generated_test.yaml");
  UavNavEnv env(gen, EnvConfig{});
  env.Reset(1000000);
  const geometry::Scenario* first = &env.scenario();
  const auto expected =
      geometry::SampleEpisode(*gen, 1000000, planning::MakeLayoutPathCheck());
  CHECK(env.layout_index() == 100000);
  CHECK(env.episode_info().layout_index == 100000);
  CHECK(env.scenario().name() == "generated_test[100000]");
  CHECK(&env.source_scenario() == gen.get());
  CHECK(geometry::ScenarioToYaml(env.scenario()) == geometry::ScenarioToYaml(*expected.layout));
  CHECK(env.world().active().size() ==
        static_cast<size_t>(expected.layout->num_static()) + expected.active_dynamic.size());
  // The observation sees the layout's obstacles: the nearest one's clearance from the World.
  CHECK(env.min_clearance() == env.world().MinClearance(env.position()));
  CHECK(env.position() == expected.layout->start());
  CHECK(env.goal() == expected.layout->goal());

  // Another seed of the same layout keeps the World's scenario; a new layout replaces it.
  env.Reset(1000009);
  CHECK(&env.scenario() == first);
  env.Reset(1000010);
  CHECK(env.layout_index() == 100001);
  CHECK(env.scenario().name() == "generated_test[100001]");
  CHECK(geometry::ScenarioToYaml(env.scenario()) !=
        geometry::ScenarioToYaml(*expected.layout));
  // Back to the first layout: the same obstacles again (regenerated, deterministic).
  env.Reset(1000000);
  CHECK(geometry::ScenarioToYaml(env.scenario()) == geometry::ScenarioToYaml(*expected.layout));
}

TEST_CASE("A fixed scenario keeps its World across resets", "[env][layout]") {
  const auto paper = Load("paper_test.yaml");
  UavNavEnv env(paper, EnvConfig{});
  env.Reset(1);
  CHECK(&env.scenario() == paper.get());
  env.Reset(2);
  CHECK(&env.scenario() == paper.get());
  CHECK(env.layout_index() == 0);
}

}  // namespace
}  // namespace uavnav::hybrid
