#include "uavnav/planning/planner_config.h"

#include <cmath>
#include <sstream>

#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

using geometry::ConfigError;

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void Require(bool ok, const std::string& key, const std::string& rule, double value) {
  if (!ok) throw ConfigError("PlannerConfig", key, rule + ", got " + Number(value));
}

}  // namespace

const core::EnumNames<PlannerType>& PlannerTypeNames() {
  static const core::EnumNames<PlannerType> names{{PlannerType::kRrtStar, "rrtstar"},
                                                  {PlannerType::kInformedRrtStar, "informed_rrtstar"},
                                                  {PlannerType::kPrmStar, "prmstar"},
                                                  {PlannerType::kBitStar, "bitstar"}};
  return names;
}

std::string ToString(PlannerType type) { return PlannerTypeNames().ToString(type); }

PlannerType ParsePlannerType(const std::string& name, const std::string& source,
                             const std::string& key) {
  if (!PlannerTypeNames().Contains(name)) {
    throw ConfigError(source, key, "must be " + PlannerTypeNames().Choices() + ", got '" + name + "'");
  }
  return PlannerTypeNames().Parse(name);
}

void PlannerConfig::Validate() const {
  const int planner_index = static_cast<int>(planner);
  Require(planner_index >= 0 && planner_index <= static_cast<int>(PlannerType::kBitStar), "planner",
          "must be a PlannerType", planner_index);
  Require(std::isfinite(time_limit_s) && time_limit_s > 0, "time_limit_s", "must be > 0",
          time_limit_s);
  Require(max_iterations >= 0, "max_iterations", "must be >= 0",
          static_cast<double>(max_iterations));
  Require(iterations_after_first_solution >= -1, "iterations_after_first_solution", "must be >= -1",
          static_cast<double>(iterations_after_first_solution));
  Require(std::isfinite(range_m) && range_m >= 0, "range_m", "must be >= 0", range_m);
  Require(goal_bias >= 0 && goal_bias <= 1, "goal_bias", "must be in [0, 1]", goal_bias);
  Require(std::isfinite(safety_distance_m) && safety_distance_m >= 0, "safety_distance_m",
          "must be >= 0", safety_distance_m);
  Require(std::isfinite(uav_radius_m) && uav_radius_m >= 0, "uav_radius_m", "must be >= 0",
          uav_radius_m);
  Require(validity_resolution_m > 0 && validity_resolution_m <= 0.1, "validity_resolution_m",
          "must be in (0, 0.1]", validity_resolution_m);
  Require(std::isfinite(dynamic_time_s), "dynamic_time_s", "must be finite", dynamic_time_s);
  Require(std::isfinite(dynamic_margin_m) && dynamic_margin_m >= 0, "dynamic_margin_m",
          "must be >= 0", dynamic_margin_m);
}

}  // namespace uavnav::planning
