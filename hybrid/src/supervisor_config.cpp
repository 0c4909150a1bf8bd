#include "uavnav/hybrid/supervisor_config.h"

#include <sstream>
#include <stdexcept>

#include "yaml_fields.h"

namespace uavnav::hybrid {
namespace {

constexpr const char* kLimitsMoved =
    "is set in the env config now (its emergency_speed and emergency_accel are the limits the "
    "maneuvers fly); remove it from the supervisor file";

const internal::YamlFields<SupervisorConfig>& Fields() {
  static const auto fields =
      internal::YamlFields<SupervisorConfig>()
          .Double("trigger_ratio", &SupervisorConfig::trigger_ratio)
          .Double("horizon_s", &SupervisorConfig::horizon_s)
          .Double("prediction_range", &SupervisorConfig::prediction_range_m)
          .Double("retreat_blend", &SupervisorConfig::retreat_blend)
          .Enum("prediction", &SupervisorConfig::prediction, PredictionModeNames())
          .Enum("view", &SupervisorConfig::view, SupervisorViewNames())
          // The maneuvers' limits have one owner, the env config (DESIGN §3).
          .Retired("emergency_speed", kLimitsMoved)
          .Retired("emergency_accel", kLimitsMoved);
  return fields;
}

std::string Number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

}  // namespace

const core::EnumNames<SupervisorView>& SupervisorViewNames() {
  static const core::EnumNames<SupervisorView> names{{SupervisorView::kEstimate, "estimate"},
                                                     {SupervisorView::kTruth, "truth"}};
  return names;
}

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
  require(std::isfinite(prediction_range_m) && prediction_range_m > 0, "prediction_range",
          "must be > 0", prediction_range_m);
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
  std::map<std::string, std::string> values = Fields().Values(config);
  // The default view joins no fingerprint (supervised runs keep theirs from before it existed).
  if (config.view == SupervisorView::kEstimate) values.erase("view");
  return values;
}

}  // namespace uavnav::hybrid
