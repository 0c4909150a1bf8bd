// The baseline controllers built by name for an env: they command within that env's velocity
// envelope (one vocabulary, planning::VelocityLimits, taken from the EnvConfig).
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/baseline_controllers.h"

#include <algorithm>
#include <memory>

#include <catch2/catch.hpp>

namespace uavnav::hybrid {
namespace {

// Open space; the goal is 8 m below the start.
std::shared_ptr<const geometry::Scenario> DescentScene() {
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: descent\nstart: [10, 30, 12]\ngoal: [40, 30, 4]\n", "descent"));
}

struct Flight {
  Outcome outcome = Outcome::kRunning;
  double lowest_z = 1e9;
};

Flight FlyBaseline(const std::string& name, const EnvConfig& config) {
  const auto scene = DescentScene();
  UavNavEnv env(scene, config);
  std::unique_ptr<Controller> controller = MakeBaselineController(name, scene, config);
  policy::Observation obs = env.Reset(0);
  hybrid::ResetIn(*controller, env, 0);
  Flight flight;
  while (env.running()) {
    obs = env.Step(hybrid::ActIn(*controller, env, obs)).observation;
    flight.lowest_z = std::min(flight.lowest_z, env.position().z());
  }
  flight.outcome = env.episode_info().outcome;
  return flight;
}

TEST_CASE("The potential field descends exactly when the env's envelope allows it",
          "[baselines]") {
  EnvConfig descending;
  descending.min_vertical_speed_mps = -0.75;  // as configs/env/general_rays.yaml
  const Flight down = FlyBaseline("potential_field", descending);
  CHECK(down.outcome == Outcome::kSuccess);
  CHECK(down.lowest_z < 5.0);

  const Flight level = FlyBaseline("potential_field", EnvConfig{});  // the paper's: no descent
  CHECK(level.outcome != Outcome::kSuccess);
  CHECK(level.lowest_z == 12.0);
}

TEST_CASE("The RRT* tracker plans descents exactly when the env's envelope allows it",
          "[baselines]") {
  EnvConfig descending;
  descending.min_vertical_speed_mps = -0.75;  // as configs/env/navigator.yaml
  descending.action_repeat = 5;
  const Flight down = FlyBaseline("rrtstar_tracker", descending);
  CHECK(down.outcome == Outcome::kSuccess);
  CHECK(down.lowest_z < 5.0);

  EnvConfig level = descending;
  level.min_vertical_speed_mps = 0.0;  // climbing only: its plans never go down either
  const Flight stays = FlyBaseline("rrtstar_tracker", level);
  CHECK(stays.outcome != Outcome::kSuccess);
  CHECK(stays.lowest_z >= 12.0 - 1e-9);
}

}  // namespace
}  // namespace uavnav::hybrid
