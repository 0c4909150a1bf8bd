#pragma once
/**
 * @file
 * UavNavEnv seen through route guidance: what a policy that is flown guided is trained on.
 */

#include <cstdint>

#include "uavnav/hybrid/guided_controller.h"
#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/policy/environment.h"

namespace uavnav::hybrid {

/**
 * A UavNavEnv whose observations and actions are those of the inner controller of a
 * GuidedController (DESIGN §14): at Reset a route to the goal is planned on the static map,
 * and at every decision the policy observes the perceived state with the route's look-ahead
 * point as its goal, in that point's goal-aligned frame, and its action is read in that frame
 * — exactly what GuidedController hands the navigator policy when it flies guided (`uavnav eval
 * --guided`, bench `guided: true`), so that training and flight observations match.
 *
 * Rewards, termination and episode statistics are the wrapped env's, toward the mission's own
 * goal: the route only says where to look. Not thread-safe (one per thread, like the env).
 */
class GuidedEnv : public policy::Environment {
 public:
  /**
   * @param env the env to fly (not owned; it must outlive this object).
   * @param config the guidance (GuidanceConfig::For(env->config()) for the deployed one).
   * @throws geometry::ConfigError for a null env or a bad config.
   */
  GuidedEnv(UavNavEnv* env, GuidanceConfig config);

  int observation_dim() const override { return env_->observation_dim(); }
  int action_dim() const override { return env_->action_dim(); }
  /** Resets the env and the guidance (a route from the start); returns the guided observation. */
  policy::Observation Reset(uint64_t seed) override;
  /**
   * One decision: the action (clipped to [-1, 1]) read in the guidance's frame and flown as
   * GuidedController flies it (turned into the env's action); the next observation is the
   * guided one.
   * @throws as UavNavEnv::Step.
   */
  policy::StepResult Step(const Eigen::Ref<const policy::Action>& action) override;

  /** The wrapped env (episode info, perception). */
  const UavNavEnv& env() const { return *env_; }
  /** The guidance (its route and plans). */
  const GuidedController& guidance() const { return guidance_; }

 private:
  UavNavEnv* env_;
  GuidedController guidance_;
};

}  // namespace uavnav::hybrid
