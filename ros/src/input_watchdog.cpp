#include "uavnav/ros/input_watchdog.h"

#include <cmath>

#include "uavnav/core/config_error.h"

namespace uavnav::ros {
namespace {

std::string Seconds(double s) { return core::FormatNumber(std::round(s * 1000.0) / 1000.0) + " s"; }

}  // namespace

void WatchdogConfig::Validate(const std::string& source) const {
  const auto positive = [&](const char* key, double value) {
    if (!(std::isfinite(value) && value > 0)) {
      throw core::ConfigError(source, key,
                              "must be a finite number > 0, got " + core::FormatNumber(value));
    }
  };
  positive("max_odometry_age", max_odometry_age_s);
  positive("max_obstacle_age", max_obstacle_age_s);
}

InputWatchdog::InputWatchdog(WatchdogConfig config) : config_(config) { config_.Validate(); }

InputHealth InputWatchdog::Check(double now_s) const {
  if (!has_odometry_) return {false, "no odometry yet"};
  const double odometry_age = now_s - odometry_s_;
  if (odometry_age > config_.max_odometry_age_s) {
    return {false, "odometry stale: " + Seconds(odometry_age) + " old (limit " +
                       Seconds(config_.max_odometry_age_s) + ")"};
  }
  if (config_.require_obstacles) {
    if (!has_obstacles_) return {false, "no obstacle snapshot yet"};
    const double obstacle_age = now_s - obstacles_s_;
    if (obstacle_age > config_.max_obstacle_age_s) {
      return {false, "obstacles stale: " + Seconds(obstacle_age) + " old (limit " +
                         Seconds(config_.max_obstacle_age_s) + ")"};
    }
  }
  return {true, ""};
}

}  // namespace uavnav::ros
