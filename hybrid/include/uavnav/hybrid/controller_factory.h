#pragma once
/**
 * @file
 * One place that turns "a baseline name or a checkpoint" into a Controller.
 */

#include <memory>
#include <string>

#include "uavnav/hybrid/controller.h"

namespace uavnav::hybrid {

/**
 * A baseline controller by name (MakeBaselineController) when `checkpoint` is empty, else the
 * trained agent of `checkpoint` (PolicyController). For a checkpoint and
 * `apply_checkpoint_env`, the profile and observation type it was trained with are written
 * into *env (so that the network's input matches). With `guided`, the controller flies a
 * route's look-ahead point as its goal (GuidedController, GuidanceConfig::For(*env)).
 * @throws geometry::ConfigError for an unknown name, policy::CheckpointError for a bad file.
 */
std::unique_ptr<Controller> MakeController(const std::string& controller,
                                           const std::string& checkpoint,
                                           std::shared_ptr<const geometry::Scenario> scenario,
                                           EnvConfig* env, bool apply_checkpoint_env = true,
                                           bool guided = false);

}  // namespace uavnav::hybrid
