// The safety supervisor's estimate view (DESIGN §12): it decides on UavNavEnv::perception(),
// inflated by the uncertainty it is told. Independent truth: with sensing noise too small to
// move any double (σ = 1e-300 m), the estimate is the truth bit for bit and its margins vanish,
// so it must decide exactly as the truth view does, trigger, maneuver and command, over many
// supervised states; with real noise its margins make it take over earlier, never later.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

const std::string kRoot = std::string(UAVNAV_SOURCE_DIR) + "/";

std::shared_ptr<const geometry::Scenario> PaperTest() {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(kRoot + "configs/scenarios/paper_test.yaml"));
}

SupervisorConfig View(SupervisorView view) {
  SupervisorConfig config;
  config.view = view;
  return config;
}

// Straight at the goal (through paper_test's obstacles), as a world-frame action.
policy::Action TowardGoal(const UavNavEnv& env) {
  const Eigen::Vector3d to_goal = (env.goal() - env.position()).normalized() * 1.5;
  const Eigen::Vector3f a = env.VelocityCommandToAction(to_goal);
  return a.cast<float>();
}

TEST_CASE("supervisor estimate view: a noiseless estimate decides as the truth",
          "[supervisor][disturbances]") {
  EnvConfig config = EnvConfigFromYaml("disturbances: {position_noise: 1.0e-300}\n", "test");
  UavNavEnv env(PaperTest(), config);
  int supervised = 0, compared = 0;
  for (uint64_t seed = 0; seed < 12; ++seed) {
    SafetySupervisor on_estimate(View(SupervisorView::kEstimate));
    SafetySupervisor on_truth(View(SupervisorView::kTruth));
    // The estimate view predicts every maneuver in full; the truth view's culling leaves the
    // clearances of maneuvers that cannot win inexact (set_exhaustive), so compare those.
    on_truth.set_exhaustive(true);
    env.Reset(seed);
    on_estimate.Reset();
    on_truth.Reset();
    REQUIRE(env.perception().estimated);
    REQUIRE(env.perception().position == env.position());
    for (int t = 0; t < 400 && env.running(); ++t) {
      const policy::Action a = TowardGoal(env);
      const SupervisorDecision e = hybrid::DecideIn(env, on_estimate, a);
      const SupervisorDecision truth = hybrid::DecideIn(env, on_truth, a);
      ++compared;
      REQUIRE(e.trigger == truth.trigger);
      if (!truth.supervising()) {
        env.Step(a);
        continue;
      }
      ++supervised;
      REQUIRE(e.maneuver == truth.maneuver);
      REQUIRE(e.velocity_command.isApprox(truth.velocity_command, 1e-12));
      for (int k = 0; k < kNumManeuvers; ++k) {
        CHECK(e.predicted_clearance[k] == Approx(truth.predicted_clearance[k]).margin(1e-9));
      }
      env.StepVelocityCommand(truth.velocity_command, env.emergency_limits());
    }
  }
  CHECK(compared > 1000);
  CHECK(supervised > 50);  // the comparison covers takeovers, not only quiet flight
}

TEST_CASE("supervisor estimate view: uncertainty makes it take over earlier, never later",
          "[supervisor][disturbances]") {
  // The same flight (the truth view flies it) watched by both views: with σ and a lag, the
  // estimate view's margins are > 0, so wherever the truth view's clearance trigger fires the
  // estimate view has fired too, up to the noise itself (σ 2 cm: margins of ≥ 5.6 cm cover a
  // 2.8σ draw; the few exceptions are counted).
  EnvConfig config = EnvConfigFromYaml(
      "disturbances: {position_noise: 0.02, obstacle_position_noise: 0.02, response_time: 0.3}\n",
      "test");
  UavNavEnv env(PaperTest(), config);
  int truth_triggers = 0, missed = 0, earlier = 0;
  for (uint64_t seed = 0; seed < 12; ++seed) {
    SafetySupervisor on_estimate(View(SupervisorView::kEstimate));
    SafetySupervisor on_truth(View(SupervisorView::kTruth));
    env.Reset(seed);
    on_estimate.Reset();
    on_truth.Reset();
    for (int t = 0; t < 400 && env.running(); ++t) {
      const policy::Action a = TowardGoal(env);
      const SupervisorDecision e = hybrid::DecideIn(env, on_estimate, a);
      const SupervisorDecision truth = hybrid::DecideIn(env, on_truth, a);
      if (truth.trigger == Trigger::kClearance) {
        ++truth_triggers;
        missed += !e.supervising();
      }
      earlier += e.supervising() && !truth.supervising();
      if (truth.supervising()) {
        env.StepVelocityCommand(truth.velocity_command, env.emergency_limits());
      } else {
        env.Step(a);
      }
    }
  }
  CHECK(truth_triggers > 20);
  CHECK(missed <= truth_triggers / 50);
  CHECK(earlier > 0);
}

}  // namespace
}  // namespace uavnav::hybrid
