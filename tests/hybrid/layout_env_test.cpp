// UavNavEnv and evaluation on a generator scenario (configs/scenarios/generated_test.yaml):
// the env flies each seed's layout, reuses it within a layout, observes the layout's
// obstacles, and the RRT* tracker plans per layout and mostly succeeds.
#include <cmath>
#include <memory>

#include <catch2/catch.hpp>

#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/evaluation.h"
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

TEST_CASE("The RRT* tracker plans per layout and mostly succeeds on generated_test", "[env][layout]") {
  const auto gen = Load("generated_test.yaml");
  EvaluationConfig config;
  config.episodes = 5;
  config.seed = 1000000;
  config.threads = 1;
  config.reference_per_layout = true;
  // Episodes 1000000, 1000010, ...: five different layouts.
  std::vector<EpisodeInfo> episodes;
  int success = 0;
  for (int i = 0; i < 5; ++i) {
    config.episodes = 1;
    config.seed = 1000000 + 10 * static_cast<uint64_t>(i);
    const auto controller = MakeBaselineController("rrtstar_tracker", gen, EnvConfig{});
    const EvaluationResult r = Evaluate(gen, EnvConfig{}, *controller, config);
    REQUIRE(r.episodes.size() == 1);
    const EpisodeInfo& e = r.episodes[0];
    INFO("seed " << e.seed << " outcome " << ToString(e.outcome));
    CHECK(e.layout_index == 100000 + static_cast<uint64_t>(i));
    CHECK(e.outcome != Outcome::kCollision);
    // The reference of that layout: at least the straight line, at most a detour of 30 %.
    CHECK(e.reference_path_length_m >= std::sqrt(40.0 * 40 * 2 + 25) - 1e-9);
    CHECK(e.reference_path_length_m <= 1.3 * std::sqrt(40.0 * 40 * 2 + 25));
    success += e.outcome == Outcome::kSuccess;
    episodes.push_back(e);
  }
  CHECK(success >= 4);
  // path_length_ratio divides by each episode's own layout reference.
  const Metrics m = ComputeMetrics(episodes, 0.0, 0.0);
  double ratio = 0;
  int n = 0;
  for (const EpisodeInfo& e : episodes) {
    if (e.outcome == Outcome::kSuccess) ratio += e.path_length_m / e.reference_path_length_m, ++n;
  }
  REQUIRE(n > 0);
  CHECK(m.path_length_ratio == Approx(ratio / n));
}

}  // namespace
}  // namespace uavnav::hybrid
