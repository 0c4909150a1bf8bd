#include "uavnav/hybrid/env_config.h"


#include <cmath>
#include <sstream>
#include <stdexcept>

#include "uavnav/geometry/config_error.h"
#include "yaml_fields.h"

namespace uavnav::hybrid {
namespace {

using geometry::ConfigError;

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Range checks: each throws "<source>: <key>: <rule>, got <value>".
void RequireFinite(const std::string& source, const char* key, double value) {
  if (!std::isfinite(value)) {
    throw ConfigError(source, key, "must be finite, got " + FormatNumber(value));
  }
}
void RequirePositive(const std::string& source, const char* key, double value) {
  RequireFinite(source, key, value);
  if (!(value > 0.0)) throw ConfigError(source, key, "must be > 0, got " + FormatNumber(value));
}
void RequireNonNegative(const std::string& source, const char* key, double value) {
  RequireFinite(source, key, value);
  if (!(value >= 0.0)) throw ConfigError(source, key, "must be >= 0, got " + FormatNumber(value));
}
void RequireNonPositive(const std::string& source, const char* key, double value) {
  RequireFinite(source, key, value);
  if (!(value <= 0.0)) throw ConfigError(source, key, "must be <= 0, got " + FormatNumber(value));
}

// The YAML keys are exactly the field names.
const internal::YamlFields<EnvConfig>& Fields() {
  static const auto fields =
      internal::YamlFields<EnvConfig>()
          .Enum<Profile>("profile", &EnvConfig::profile, ParseProfile, "paper or hybrid",
                          [](Profile p) { return ToString(p); })
          .Enum<ObservationType>("observation", &EnvConfig::observation, ParseObservationType,
                                 "one of paper15, extended27, rays",
                                 [](ObservationType t) { return ToString(t); })
          .Double("dt", &EnvConfig::dt)
          .Int("action_repeat", &EnvConfig::action_repeat)
          .Int("max_steps", &EnvConfig::max_steps)
          .Double("uav_radius", &EnvConfig::uav_radius)
          .Double("safety_distance", &EnvConfig::safety_distance)
          .Double("caution_distance", &EnvConfig::caution_distance)
          .Double("safety_penalty", &EnvConfig::safety_penalty)
          .Double("contact_penalty", &EnvConfig::contact_penalty)
          .Double("success_radius", &EnvConfig::success_radius)
          .Double("success_bonus", &EnvConfig::success_bonus)
          .Enum<GoalReward>("goal_reward", &EnvConfig::goal_reward, ParseGoalReward,
                            "per_step or difference",
                            [](GoalReward g) { return ToString(g); })
          .Int("hover_window", &EnvConfig::hover_window)
          .Double("hover_displacement", &EnvConfig::hover_displacement)
          .Double("hover_penalty", &EnvConfig::hover_penalty)
          .Double("sensing_range", &EnvConfig::sensing_range)
          .Double("ray_range", &EnvConfig::ray_range)
          .Double("max_horizontal_speed", &EnvConfig::max_horizontal_speed)
          .Double("min_vertical_speed", &EnvConfig::min_vertical_speed)
          .Double("max_vertical_speed", &EnvConfig::max_vertical_speed)
          .Double("max_accel", &EnvConfig::max_accel)
          .Double("emergency_speed", &EnvConfig::emergency_speed)
          .Double("emergency_accel", &EnvConfig::emergency_accel);
  return fields;
}

}  // namespace

std::string ToString(Profile profile) { return profile == Profile::kPaper ? "paper" : "hybrid"; }

std::string ToString(ObservationType type) {
  switch (type) {
    case ObservationType::kPaper15:
      return "paper15";
    case ObservationType::kExtended27:
      return "extended27";
    case ObservationType::kRays:
      return "rays";
  }
  return "unknown";
}

std::string ToString(GoalReward goal_reward) {
  return goal_reward == GoalReward::kPerStep ? "per_step" : "difference";
}

GoalReward ParseGoalReward(const std::string& text) {
  if (text == "per_step") return GoalReward::kPerStep;
  if (text == "difference") return GoalReward::kDifference;
  throw std::invalid_argument("goal_reward must be per_step or difference, got '" + text + "'");
}

Profile ParseProfile(const std::string& text) {
  if (text == "paper") return Profile::kPaper;
  if (text == "hybrid") return Profile::kHybrid;
  throw std::invalid_argument("profile must be paper or hybrid, got '" + text + "'");
}

ObservationType ParseObservationType(const std::string& text) {
  if (text == "paper15") return ObservationType::kPaper15;
  if (text == "extended27") return ObservationType::kExtended27;
  if (text == "rays") return ObservationType::kRays;
  throw std::invalid_argument("observation must be one of paper15, extended27, rays, got '" +
                              text + "'");
}

void EnvConfig::Validate(const std::string& source) const {
  RequirePositive(source, "dt", dt);
  if (action_repeat < 1 || action_repeat > 1000) {
    throw ConfigError(source, "action_repeat",
                      "must be in [1, 1000], got " + std::to_string(action_repeat));
  }
  if (max_steps < 1) {
    throw ConfigError(source, "max_steps", "must be >= 1, got " + std::to_string(max_steps));
  }
  RequireNonNegative(source, "uav_radius", uav_radius);
  RequirePositive(source, "safety_distance", safety_distance);
  RequireFinite(source, "caution_distance", caution_distance);
  if (!(caution_distance >= safety_distance)) {
    throw ConfigError(source, "caution_distance",
                      "must be >= safety_distance (" + FormatNumber(safety_distance) + "), got " +
                          FormatNumber(caution_distance));
  }
  RequireNonPositive(source, "safety_penalty", safety_penalty);
  RequireNonPositive(source, "contact_penalty", contact_penalty);
  RequirePositive(source, "success_radius", success_radius);
  RequireNonNegative(source, "success_bonus", success_bonus);
  if (hover_window < 1 || hover_window > 10000) {
    throw ConfigError(source, "hover_window",
                      "must be in [1, 10000], got " + std::to_string(hover_window));
  }
  RequireNonNegative(source, "hover_displacement", hover_displacement);
  RequireNonPositive(source, "hover_penalty", hover_penalty);
  RequirePositive(source, "sensing_range", sensing_range);
  RequirePositive(source, "ray_range", ray_range);
  RequirePositive(source, "max_horizontal_speed", max_horizontal_speed);
  RequireFinite(source, "min_vertical_speed", min_vertical_speed);
  RequireFinite(source, "max_vertical_speed", max_vertical_speed);
  if (!(max_vertical_speed > min_vertical_speed)) {
    throw ConfigError(source, "max_vertical_speed",
                      "must be > min_vertical_speed (" + FormatNumber(min_vertical_speed) +
                          "), got " + FormatNumber(max_vertical_speed));
  }
  RequirePositive(source, "max_accel", max_accel);
  RequirePositive(source, "emergency_speed", emergency_speed);
  RequirePositive(source, "emergency_accel", emergency_accel);
}

EnvConfig LoadEnvConfig(const std::string& path) {
  return EnvConfigFromYaml(internal::ReadTextFile(path), path);
}

EnvConfig EnvConfigFromYaml(const std::string& yaml_text, const std::string& source) {
  EnvConfig config;
  Fields().ReadText(yaml_text, source, &config);  // an empty document keeps every default
  config.Validate(source);
  return config;
}

std::map<std::string, std::string> FieldValues(const EnvConfig& config) {
  return Fields().Values(config);
}

}  // namespace uavnav::hybrid
