#include "uavnav/hybrid/controller_factory.h"

#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/guided_controller.h"
#include "uavnav/hybrid/policy_controller.h"

namespace uavnav::hybrid {

std::unique_ptr<Controller> MakeController(const std::string& controller,
                                           const std::string& checkpoint,
                                           std::shared_ptr<const geometry::Scenario> scenario,
                                           EnvConfig* env, bool apply_checkpoint_env,
                                           bool guided) {
  std::unique_ptr<Controller> made;
  if (checkpoint.empty()) {
    made = MakeBaselineController(controller, std::move(scenario), *env);
  } else {
    auto policy = std::make_unique<PolicyController>(checkpoint);
    if (apply_checkpoint_env) *env = ApplyEnvMetadata(*env, policy->metadata());
    made = std::move(policy);
  }
  if (!guided) return made;
  return std::make_unique<GuidedController>(std::move(made), GuidanceConfig::For(*env));
}

}  // namespace uavnav::hybrid
