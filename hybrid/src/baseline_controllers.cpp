#include "uavnav/hybrid/baseline_controllers.h"

#include "uavnav/geometry/config_error.h"

namespace uavnav::hybrid {

PotentialFieldController::PotentialFieldController(planning::PotentialFieldConfig config)
    : field_(config) {}

void PotentialFieldController::Reset(const UavNavEnv& env, uint64_t) {
  field_.Reset(env.position(), env.goal());
}

policy::Action PotentialFieldController::Act(const UavNavEnv& env, const policy::Observation&) {
  return env.VelocityCommandToAction(
      field_.Command(env.time(), env.position(), env.velocity(), env.world()));
}

std::vector<std::string> BaselineControllerNames() {
  return {"straight", "random", "potential_field"};
}

std::unique_ptr<Controller> MakeBaselineController(const std::string& name,
                                                   std::shared_ptr<const geometry::Scenario>,
                                                   const EnvConfig&) {
  if (name == "straight") return std::make_unique<StraightController>();
  if (name == "random") return std::make_unique<RandomController>();
  if (name == "potential_field") return std::make_unique<PotentialFieldController>();
  std::string choices;
  for (const auto& n : BaselineControllerNames()) choices += (choices.empty() ? "" : ", ") + n;
  throw geometry::ConfigError("command line", "--controller",
                              "unknown controller '" + name + "' (expected " + choices + ")");
}

}  // namespace uavnav::hybrid
