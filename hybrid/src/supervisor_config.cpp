#include "uavnav/hybrid/supervisor_config.h"

#include <sstream>
#include <stdexcept>

#include "yaml_fields.h"

namespace uavnav::hybrid {
namespace {

const internal::YamlFields<SupervisorConfig>& Fields() {
  static const auto fields =
      internal::YamlFields<SupervisorConfig>()
          .Double("trigger_ratio", &SupervisorConfig::trigger_ratio)
          .Double("horizon_s", &SupervisorConfig::horizon_s)
          .Double("emergency_speed", &SupervisorConfig::emergency_speed)
          .Double("emergency_accel", &SupervisorConfig::emergency_accel)
          .Double("prediction_range", &SupervisorConfig::prediction_range)
          .Double("retreat_blend", &SupervisorConfig::retreat_blend)
          .Enum("prediction", &SupervisorConfig::prediction, PredictionModeNames());
  return fields;
}

std::string Number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

const core::EnumNames<PredictionMode>& PredictionModeNames() {
  static const core::EnumNames<PredictionMode> names{
      {PredictionMode::kConstantVelocity, "constant_velocity"}, {PredictionMode::kOracle, "oracle"}};
  return names;
}

std::string ToString(PredictionMode mode) { return PredictionModeNames().ToString(mode); }

void SupervisorConfig::Validate(const std::string& source) const {
  auto require = [&source](bool ok, const char* key, const std::string& rule, double value) {
    if (!ok) throw geometry::ConfigError(source, key, rule + ", got " + Number(value));
  };
  require(std::isfinite(trigger_ratio) && trigger_ratio > 0 && trigger_ratio <= 1, "trigger_ratio",
          "must be in (0, 1]", trigger_ratio);
  require(std::isfinite(horizon_s) && horizon_s > 0 && horizon_s <= 10, "horizon_s",
          "must be in (0, 10] s", horizon_s);
  require(std::isfinite(emergency_speed) && emergency_speed > 0, "emergency_speed", "must be > 0",
          emergency_speed);
  require(std::isfinite(emergency_accel) && emergency_accel > 0, "emergency_accel", "must be > 0",
          emergency_accel);
  require(std::isfinite(prediction_range) && prediction_range > 0, "prediction_range",
          "must be > 0", prediction_range);
  require(std::isfinite(retreat_blend) && retreat_blend >= 0, "retreat_blend", "must be >= 0",
          retreat_blend);
}

SupervisorConfig SupervisorConfigFromYaml(const std::string& yaml_text, const std::string& source) {
  SupervisorConfig config;
  Fields().ReadText(yaml_text, source, &config);
  config.Validate(source);
  return config;
}

SupervisorConfig LoadSupervisorConfig(const std::string& path) {
  return SupervisorConfigFromYaml(internal::ReadTextFile(path), path);
}

std::map<std::string, std::string> FieldValues(const SupervisorConfig& config) {
  return Fields().Values(config);
}

}  // namespace uavnav::hybrid
