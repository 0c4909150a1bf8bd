#include "uavnav/hybrid/guided_env.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "uavnav/geometry/config_error.h"

namespace uavnav::hybrid {
namespace {

UavNavEnv* RequireEnv(UavNavEnv* env) {
  if (!env) throw geometry::ConfigError("GuidedEnv", "env", "must not be null");
  return env;
}

}  // namespace

// The learner acts in the inner controller's place: the placeholder is never asked to act.
GuidedEnv::GuidedEnv(UavNavEnv* env, GuidanceConfig config)
    : env_(RequireEnv(env)), guidance_(std::make_unique<StraightController>(), std::move(config)) {}

policy::Observation GuidedEnv::Reset(uint64_t seed) {
  env_->Reset(seed);
  guidance_.Reset(env_->perception(), env_->flight_context(), seed);
  guidance_.Guide(env_->perception());
  return guidance_.observation();
}

policy::StepResult GuidedEnv::Step(const Eigen::Ref<const policy::Action>& action) {
  if (action.size() != 3) {
    throw std::invalid_argument("GuidedEnv::Step: action must have 3 entries, got " +
                                std::to_string(action.size()));
  }
  if (!action.allFinite()) {
    throw std::invalid_argument("GuidedEnv::Step: action has a non-finite entry");
  }
  // What GuidedController hands on when it flies: the velocity of the action in the route's
  // frame through the clearance filter, as the env's action (clamped to the policy's box in the
  // env's frame).
  // (Guide last saw this very perception: at Reset or after the previous step.)
  const Eigen::Vector3d velocity = guidance_.KeepClear(
      guidance_.frame().ActionToVelocityCommand(env_->config(), Eigen::Vector3f(action)));
  policy::StepResult result = env_->Step(env_->VelocityCommandToAction(velocity));
  if (!result.terminated && !result.truncated) {
    guidance_.Guide(env_->perception());
    result.observation = guidance_.observation();
  }
  return result;
}

}  // namespace uavnav::hybrid
