// Evaluation: metrics arithmetic on hand-made episodes, and thread-count invariance.
#include "uavnav/experiments/evaluation.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "uavnav/hybrid/baseline_controllers.h"

namespace uavnav::experiments {
namespace {

hybrid::EpisodeInfo Episode(hybrid::Outcome outcome, double ret, double length, double time,
                            double clearance, bool violated, int steps, int supervised,
                            int interventions) {
  hybrid::EpisodeInfo e;
  e.outcome = outcome;
  e.episode_return = ret;
  e.path_length_m = length;
  e.time_s = time;
  e.min_clearance_m = clearance;
  e.safety_violated = violated;
  e.steps = steps;
  e.supervised_steps = supervised;
  e.supervisor_interventions = interventions;
  return e;
}

TEST_CASE("Metrics of hand-made episodes", "[evaluation]") {
  const std::vector<hybrid::EpisodeInfo> episodes = {
      Episode(hybrid::Outcome::kSuccess, 100, 60, 40, 2.5, false, 400, 0, 0),
      Episode(hybrid::Outcome::kSuccess, 80, 66, 44, 1.5, true, 440, 40, 2),
      Episode(hybrid::Outcome::kCollision, -50, 20, 10, -0.2, true, 100, 10, 1),
      Episode(hybrid::Outcome::kTimeout, -10, 30, 50, 3.0, false, 500, 0, 0),
  };
  const Metrics m = ComputeMetrics(episodes, 55.0, 0.01);
  CHECK(m.episodes == 4);
  CHECK(m.success_rate == 0.5);
  CHECK(m.collision_rate == 0.25);
  CHECK(m.timeout_rate == 0.25);
  CHECK(m.success_rate + m.collision_rate + m.timeout_rate == 1.0);
  CHECK(m.safety_violation_rate == 0.5);
  CHECK(m.mean_return == Approx(30.0));
  CHECK(m.mean_path_length == Approx(63.0));  // successes only
  CHECK(m.path_length_ratio == Approx((60.0 / 55 + 66.0 / 55) / 2));
  CHECK(m.mean_time_to_goal == Approx(42.0));
  CHECK(m.min_clearance.mean == Approx((2.5 + 1.5 - 0.2 + 3.0) / 4));
  CHECK(m.min_clearance.min == -0.2);
  CHECK(m.min_clearance.p5 == -0.2);  // nearest rank ceil(0.05 * 4) = 1
  CHECK(m.interventions_per_episode == 0.75);
  CHECK(m.supervised_step_fraction == Approx(50.0 / 1440));
  // No successes, no reference: the path figures are NaN, which JSON writes as null.
  const Metrics none = ComputeMetrics({episodes[2]}, 0.0, 0.01);
  CHECK(std::isnan(none.mean_path_length));
  CHECK(ToJson(none)["path_length_ratio"].is_null());
}

TEST_CASE("Results do not depend on the thread count", "[evaluation]") {
  auto scenario = std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(UAVNAV_SOURCE_DIR "/configs/scenarios/paper_test.yaml"));
  EvaluationConfig config;
  config.episodes = 24;
  config.seed = 77;
  config.supervisor = true;
  hybrid::PotentialFieldController controller;
  config.threads = 1;
  const EvaluationResult one = Evaluate(scenario, hybrid::EnvConfig{}, controller, config);
  config.threads = 3;
  const EvaluationResult three = Evaluate(scenario, hybrid::EnvConfig{}, controller, config);
  REQUIRE(one.episodes.size() == 24);
  for (size_t i = 0; i < one.episodes.size(); ++i) {
    CHECK(one.episodes[i].seed == 77 + i);
    CHECK(one.episodes[i].outcome == three.episodes[i].outcome);
    CHECK(one.episodes[i].steps == three.episodes[i].steps);
    CHECK(one.episodes[i].episode_return == three.episodes[i].episode_return);
    CHECK(one.episodes[i].min_clearance_m == three.episodes[i].min_clearance_m);
  }
  CHECK(one.supervisor.supervised_steps == three.supervisor.supervised_steps);
  CHECK(one.supervisor.interventions == three.supervisor.interventions);
  CHECK(one.metrics.success_rate == three.metrics.success_rate);
}

TEST_CASE("Bad evaluation settings are refused", "[evaluation]") {
  EvaluationConfig config;
  config.episodes = 0;
  REQUIRE_THROWS_WITH(config.Validate(), "evaluation: episodes: must be >= 1, got 0");
  config.episodes = 1;
  config.threads = 0;
  REQUIRE_THROWS_WITH(config.Validate(), "evaluation: threads: must be >= 1, got 0");
  REQUIRE_THROWS_WITH(hybrid::MakeBaselineController("teleport", nullptr, hybrid::EnvConfig{}),
                      Catch::Contains("--controller: unknown controller 'teleport'"));
}

}  // namespace
// A controller that fails on its first Reset in every copy (as a policy whose input size does
// not match the env does).
class FailingController : public hybrid::Controller {
 public:
  std::string name() const override { return "failing"; }
  void Reset(const hybrid::PerceivedState&, const hybrid::FlightContext&, uint64_t) override {
    throw std::invalid_argument("failing: bad input met on a worker");
  }
  policy::Action Act(const hybrid::ControlInput&) override {
    return policy::Action::Zero(3);
  }
  std::unique_ptr<hybrid::Controller> Clone() const override {
    return std::make_unique<FailingController>();
  }
};

TEST_CASE("A worker thread's exception reaches the caller, for any thread count", "[evaluation]") {
  auto scenario = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(
      std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml"));
  for (int threads : {1, 2, 4}) {
    INFO(threads << " threads");
    EvaluationConfig config;
    config.episodes = 8;
    config.threads = threads;
    CHECK_THROWS_WITH(Evaluate(scenario, hybrid::EnvConfig{}, FailingController{}, config),
                      "failing: bad input met on a worker");
  }
}

}  // namespace uavnav::experiments
