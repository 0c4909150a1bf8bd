#include "uavnav/hybrid/env_config.h"


#include <algorithm>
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
          .Enum("profile", &EnvConfig::profile, ProfileNames())
          .Enum("observation", &EnvConfig::observation, ObservationTypeNames())
          .Double("dt", &EnvConfig::dt)
          .Int("action_repeat", &EnvConfig::action_repeat)
          .Int("max_steps", &EnvConfig::max_steps)
          .Double("time_budget_factor", &EnvConfig::time_budget_factor)
          .Double("uav_radius", &EnvConfig::uav_radius_m)
          .Double("safety_distance", &EnvConfig::safety_distance_m)
          .Double("caution_distance", &EnvConfig::caution_distance_m)
          .Double("safety_penalty", &EnvConfig::safety_penalty)
          .Double("contact_penalty", &EnvConfig::contact_penalty)
          .Double("success_radius", &EnvConfig::success_radius_m)
          .Double("success_bonus", &EnvConfig::success_bonus)
          .Enum("goal_reward", &EnvConfig::goal_reward, GoalRewardNames())
          .Int("hover_window", &EnvConfig::hover_window)
          .Double("hover_displacement", &EnvConfig::hover_displacement_m)
          .Double("hover_penalty", &EnvConfig::hover_penalty)
          .Double("sensing_range", &EnvConfig::sensing_range_m)
          .Double("ray_range", &EnvConfig::ray_range_m)
          .Double("max_horizontal_speed", &EnvConfig::max_horizontal_speed_mps)
          .Double("min_vertical_speed", &EnvConfig::min_vertical_speed_mps)
          .Double("max_vertical_speed", &EnvConfig::max_vertical_speed_mps)
          .Double("max_accel", &EnvConfig::max_accel_mps2)
          .Double("emergency_speed", &EnvConfig::emergency_speed_mps)
          .Double("emergency_accel", &EnvConfig::emergency_accel_mps2)
          .Custom("disturbances", [](const std::string& source, const std::string& key,
                                     const YAML::Node& node, EnvConfig* config) {
            config->disturbances = DisturbancesFromYaml(node, source, key);
          });
  return fields;
}

}  // namespace

const core::EnumNames<Profile>& ProfileNames() {
  static const core::EnumNames<Profile> names{{Profile::kPaper, "paper"}, {Profile::kHybrid, "hybrid"}};
  return names;
}

const core::EnumNames<GoalReward>& GoalRewardNames() {
  static const core::EnumNames<GoalReward> names{{GoalReward::kPerStep, "per_step"},
                                                 {GoalReward::kDifference, "difference"}};
  return names;
}

const core::EnumNames<ObservationType>& ObservationTypeNames() {
  static const core::EnumNames<ObservationType> names{{ObservationType::kPaper15, "paper15"},
                                                      {ObservationType::kExtended27, "extended27"},
                                                      {ObservationType::kRays, "rays"},
                                                      {ObservationType::kEgocentric, "egocentric"},
                                                      {ObservationType::kEgocentricWorld,
                                                       "egocentric_world"}};
  return names;
}

std::string ToString(Profile profile) { return ProfileNames().ToString(profile); }
std::string ToString(ObservationType type) { return ObservationTypeNames().ToString(type); }
std::string ToString(GoalReward goal_reward) { return GoalRewardNames().ToString(goal_reward); }

GoalReward ParseGoalReward(const std::string& text) { return GoalRewardNames().Parse(text, "goal_reward"); }
Profile ParseProfile(const std::string& text) { return ProfileNames().Parse(text, "profile"); }
ObservationType ParseObservationType(const std::string& text) {
  return ObservationTypeNames().Parse(text, "observation");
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
  RequireNonNegative(source, "time_budget_factor", time_budget_factor);
  RequireNonNegative(source, "uav_radius", uav_radius_m);
  RequirePositive(source, "safety_distance", safety_distance_m);
  RequireFinite(source, "caution_distance", caution_distance_m);
  if (!(caution_distance_m >= safety_distance_m)) {
    throw ConfigError(source, "caution_distance",
                      "must be >= safety_distance (" + FormatNumber(safety_distance_m) + "), got " +
                          FormatNumber(caution_distance_m));
  }
  RequireNonPositive(source, "safety_penalty", safety_penalty);
  RequireNonPositive(source, "contact_penalty", contact_penalty);
  RequirePositive(source, "success_radius", success_radius_m);
  RequireNonNegative(source, "success_bonus", success_bonus);
  if (hover_window < 1 || hover_window > 10000) {
    throw ConfigError(source, "hover_window",
                      "must be in [1, 10000], got " + std::to_string(hover_window));
  }
  RequireNonNegative(source, "hover_displacement", hover_displacement_m);
  RequireNonPositive(source, "hover_penalty", hover_penalty);
  RequirePositive(source, "sensing_range", sensing_range_m);
  RequirePositive(source, "ray_range", ray_range_m);
  RequirePositive(source, "max_horizontal_speed", max_horizontal_speed_mps);
  // The velocity envelope's rules (planning::VelocityLimits): the UAV can always climb, and
  // a_z = -1 never pushes it up.
  RequireNonPositive(source, "min_vertical_speed", min_vertical_speed_mps);
  RequirePositive(source, "max_vertical_speed", max_vertical_speed_mps);
  RequirePositive(source, "max_accel", max_accel_mps2);
  RequirePositive(source, "emergency_speed", emergency_speed_mps);
  RequirePositive(source, "emergency_accel", emergency_accel_mps2);
  disturbances.Validate(source);
}

EnvConfig LoadEnvConfig(const std::string& path) {
  return EnvConfigFromYaml(internal::ReadTextFile(path), path);
}

EnvConfig BuiltInHybridEnvConfig() {
  EnvConfig config;
  config.goal_reward = GoalReward::kDifference;
  return config;
}

EnvConfig EnvConfigFromYaml(const std::string& yaml_text, const std::string& source) {
  EnvConfig config;
  Fields().ReadText(yaml_text, source, &config);  // an empty document keeps every default
  config.Validate(source);
  return config;
}

std::map<std::string, std::string> FieldValues(const EnvConfig& config) {
  std::map<std::string, std::string> values = Fields().Values(config);
  // So does a time budget (0: off, the fixed max_steps of every env before it).
  if (config.time_budget_factor == 0.0) values.erase("time_budget_factor");
  // Only a block that is on joins (an env without one keeps its fingerprint).
  values.merge(FieldValues(config.disturbances));
  return values;
}

int EpisodeMaxSteps(const EnvConfig& config, const Eigen::Vector3d& start,
                    const Eigen::Vector3d& goal) {
  if (config.time_budget_factor <= 0.0) return config.max_steps;
  const Eigen::Vector3d d = goal - start;
  const double vertical_limit =
      d.z() >= 0.0 ? config.max_vertical_speed_mps : -config.min_vertical_speed_mps;
  double least_s = d.head<2>().norm() / config.max_horizontal_speed_mps;
  if (vertical_limit > 0.0) least_s = std::max(least_s, std::abs(d.z()) / vertical_limit);
  const double decisions =
      std::ceil(config.time_budget_factor * least_s / (config.dt * config.action_repeat));
  // Capped where an int counter of decisions stays exact.
  return static_cast<int>(std::min<double>(std::max<double>(config.max_steps, decisions), 1e9));
}

}  // namespace uavnav::hybrid
