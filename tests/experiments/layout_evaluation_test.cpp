// Evaluation on generated layouts: each episode flies its own layout against its own reference.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "uavnav/experiments/evaluation.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/baseline_controllers.h"

namespace uavnav::experiments {
namespace {

std::shared_ptr<const geometry::Scenario> Load(const char* file) {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(std::string(UAVNAV_SOURCE_DIR "/configs/scenarios/") + file));
}

TEST_CASE("The RRT* tracker plans per layout and mostly succeeds on generated_test",
          "[env][layout]") {
  const auto gen = Load("generated_test.yaml");
  EvaluationConfig config;
  config.episodes = 5;
  config.seed = 1000000;
  config.threads = 1;
  config.reference_per_layout = true;
  // Episodes 1000000, 1000010, ...: five different layouts.
  std::vector<hybrid::EpisodeInfo> episodes;
  int success = 0;
  for (int i = 0; i < 5; ++i) {
    config.episodes = 1;
    config.seed = 1000000 + 10 * static_cast<uint64_t>(i);
    const auto controller =
        hybrid::MakeBaselineController("rrtstar_tracker", gen, hybrid::EnvConfig{});
    const EvaluationResult r = Evaluate(gen, hybrid::EnvConfig{}, *controller, config);
    REQUIRE(r.episodes.size() == 1);
    const hybrid::EpisodeInfo& e = r.episodes[0];
    INFO("seed " << e.seed << " outcome " << ToString(e.outcome));
    CHECK(e.layout_index == 100000 + static_cast<uint64_t>(i));
    CHECK(e.outcome != hybrid::Outcome::kCollision);
    // The reference of that layout: at least the straight line, at most a detour of 30 %.
    CHECK(e.reference_path_length_m >= std::sqrt(40.0 * 40 * 2 + 25) - 1e-9);
    CHECK(e.reference_path_length_m <= 1.3 * std::sqrt(40.0 * 40 * 2 + 25));
    success += e.outcome == hybrid::Outcome::kSuccess;
    episodes.push_back(e);
  }
  CHECK(success >= 4);
  // path_length_ratio divides by each episode's own layout reference.
  const Metrics m = ComputeMetrics(episodes, 0.0, 0.0);
  double ratio = 0;
  int n = 0;
  for (const hybrid::EpisodeInfo& e : episodes) {
    if (e.outcome == hybrid::Outcome::kSuccess)
      ratio += e.path_length_m / e.reference_path_length_m, ++n;
  }
  REQUIRE(n > 0);
  CHECK(m.path_length_ratio == Approx(ratio / n));
}

}  // namespace
}  // namespace uavnav::experiments
