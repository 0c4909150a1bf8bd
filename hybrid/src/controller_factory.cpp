#include "uavnav/hybrid/controller_factory.h"

#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/policy_controller.h"

namespace uavnav::hybrid {

std::unique_ptr<Controller> MakeController(const std::string& controller,
                                           const std::string& checkpoint,
                                           std::shared_ptr<const geometry::Scenario> scenario,
                                           EnvConfig* env, bool apply_checkpoint_env) {
  if (checkpoint.empty()) return MakeBaselineController(controller, std::move(scenario), *env);
  auto policy = std::make_unique<PolicyController>(checkpoint);
  if (apply_checkpoint_env) *env = ApplyEnvMetadata(*env, policy->metadata());
  return policy;
}

}  // namespace uavnav::hybrid
