#include "uavnav/hybrid/checkpoint_env.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "uavnav/geometry/config_error.h"

namespace uavnav::hybrid {

using geometry::ConfigError;

policy::Metadata EnvMetadata(const EnvConfig& env, const std::string& scenario_name) {
  auto number = [](double x) {
    std::ostringstream out;
    out.precision(17);
    out << x;
    return out.str();
  };
  policy::Metadata metadata = {{"env.profile", ToString(env.profile)},
                               {"env.observation", ToString(env.observation)},
                               {"env.goal_reward", ToString(env.goal_reward)},
                               {"env.dt", number(env.dt)},
                               {"env.action_repeat", std::to_string(env.action_repeat)},
                               {"env.max_horizontal_speed", number(env.max_horizontal_speed_mps)},
                               {"env.min_vertical_speed", number(env.min_vertical_speed_mps)},
                               {"env.max_vertical_speed", number(env.max_vertical_speed_mps)},
                               {"env.max_steps", std::to_string(env.max_steps)},
                               {"env.uav_radius", number(env.uav_radius_m)},
                               {"env.safety_distance", number(env.safety_distance_m)},
                               {"train.scenario", scenario_name}};
  // The rays' scale is part of the policy's input; other observations do not use it (and their
  // checkpoints stay as they were).
  if (ReadsRays(env.observation)) metadata["env.ray_range"] = number(env.ray_range_m);
  return metadata;
}

EnvConfig ApplyEnvMetadata(EnvConfig env, const policy::Metadata& metadata) {
  if (auto it = metadata.find("env.profile"); it != metadata.end())
    env.profile = ParseProfile(it->second);
  if (auto it = metadata.find("env.observation"); it != metadata.end()) {
    env.observation = ParseObservationType(it->second);
  }
  if (auto it = metadata.find("env.goal_reward"); it != metadata.end()) {
    env.goal_reward = ParseGoalReward(it->second);
  }
  // The decision interval is part of the policy: 0.5 s decisions flown at 0.1 s are another
  // controller. Checkpoints from before the key existed were trained with one substep.
  const auto number = [&](const char* key, double fallback) {
    const auto it = metadata.find(key);
    if (it == metadata.end()) return fallback;
    char* end = nullptr;
    const double value = std::strtod(it->second.c_str(), &end);
    if (it->second.empty() || *end != '\0' || !std::isfinite(value)) {
      throw ConfigError("checkpoint metadata", key, "not a number: '" + it->second + "'");
    }
    return value;
  };
  env.dt = number("env.dt", env.dt);
  const double repeat = number("env.action_repeat", 1.0);
  if (repeat != std::floor(repeat) || repeat < 1 || repeat > 1000) {
    throw ConfigError("checkpoint metadata", "env.action_repeat",
                      "must be an integer in [1, 1000], got " + std::to_string(repeat));
  }
  env.action_repeat = static_cast<int>(repeat);
  // The action mapping too (absent in checkpoints from before it was recorded: the env's).
  env.max_horizontal_speed_mps = number("env.max_horizontal_speed", env.max_horizontal_speed_mps);
  env.min_vertical_speed_mps = number("env.min_vertical_speed", env.min_vertical_speed_mps);
  env.max_vertical_speed_mps = number("env.max_vertical_speed", env.max_vertical_speed_mps);
  env.ray_range_m = number("env.ray_range", env.ray_range_m);
  if (!(env.ray_range_m > 0)) {
    throw ConfigError("checkpoint metadata", "env.ray_range",
                      "must be > 0, got " + metadata.at("env.ray_range"));
  }
  return env;
}

}  // namespace uavnav::hybrid
