#pragma once
/**
 * @file
 * A checkpoint's record of the env it was trained in: the metadata keys written with the
 * agent (EnvMetadata) and their application onto an env config (ApplyEnvMetadata), so that a
 * policy is flown with the observation, decision interval and action mapping it learned.
 */

#include <string>

#include "uavnav/hybrid/env_config.h"
#include "uavnav/policy/agent.h"

namespace uavnav::hybrid {

/** The metadata keys a checkpoint carries for the environment. */
policy::Metadata EnvMetadata(const EnvConfig& env, const std::string& scenario_name);
/**
 * Applies a checkpoint's env metadata onto `env`: profile, observation, goal_reward, dt,
 * action_repeat (1 when absent: older checkpoints) and the action mapping (max_horizontal_speed,
 * min/max_vertical_speed; the env's own when absent), and ray_range (the `rays` observation's
 * scale; the env's own when absent).
 * @throws geometry::ConfigError for a malformed value.
 */
EnvConfig ApplyEnvMetadata(EnvConfig env, const policy::Metadata& metadata);

}  // namespace uavnav::hybrid
