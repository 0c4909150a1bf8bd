#include "uavnav/hybrid/baseline_controllers.h"

#include <algorithm>

#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/kinematics.h"

namespace uavnav::hybrid {

PotentialFieldController::PotentialFieldController(planning::PotentialFieldConfig config)
    : field_(config) {}

void PotentialFieldController::Reset(const PerceivedState& state, const FlightContext&, uint64_t) {
  field_.Reset(state.position, state.goal);
}

policy::Action PotentialFieldController::Act(const ControlInput& input) {
  const PerceivedState& s = input.state;
  return input.ToAction(field_.Command(s.time_s, s.position, s.velocity, *s.map, s.tracks));
}

RrtStarTrackerController::RrtStarTrackerController(
    std::shared_ptr<const geometry::Scenario> scenario, planning::RrtStarTrackerConfig config)
    : tracker_(std::move(scenario), config) {}

void RrtStarTrackerController::Reset(const PerceivedState& state, const FlightContext&, uint64_t) {
  // Plans on the map being flown (a generator scenario changes it between episodes).
  tracker_.Reset(state.map->scenario_ptr(), state.position, state.goal);
}

policy::Action RrtStarTrackerController::Act(const ControlInput& input) {
  const PerceivedState& s = input.state;
  return input.ToAction(tracker_.Command(s.time_s, s.position, s.velocity, *s.map, s.tracks));
}

std::vector<std::string> BaselineControllerNames() {
  return {"straight", "random", "potential_field", "rrtstar_tracker"};
}

void RequireBaselineController(const std::string& name, const std::string& source,
                               const std::string& key) {
  const std::vector<std::string> names = BaselineControllerNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string choices;
  for (const auto& n : names) choices += (choices.empty() ? "" : ", ") + n;
  throw geometry::ConfigError(source, key,
                              "unknown controller '" + name + "' (expected " + choices + ")");
}

std::unique_ptr<Controller> MakeBaselineController(
    const std::string& name, std::shared_ptr<const geometry::Scenario> scenario,
    const EnvConfig& env_config) {
  // The planners command within the policy's velocity envelope of this env.
  const planning::VelocityLimits limits = KinematicLimits::Policy(env_config).velocity;
  if (name == "straight") return std::make_unique<StraightController>();
  if (name == "random") return std::make_unique<RandomController>();
  if (name == "potential_field") {
    planning::PotentialFieldConfig config;
    config.limits = limits;
    return std::make_unique<PotentialFieldController>(config);
  }
  if (name == "rrtstar_tracker") {
    planning::RrtStarTrackerConfig config;
    config.limits = limits;
    config.initial_planner.uav_radius_m = config.replan_planner.uav_radius_m =
        env_config.uav_radius_m;
    // Plans follow the env's vertical envelope: climbing only where it cannot descend.
    config.initial_planner.monotone_altitude = config.replan_planner.monotone_altitude =
        !(limits.min_vertical_speed_mps < 0);
    return std::make_unique<RrtStarTrackerController>(std::move(scenario), config);
  }
  RequireBaselineController(name, "command line", "--controller");
  return nullptr;  // not reached: the name is none of the above
}

}  // namespace uavnav::hybrid
