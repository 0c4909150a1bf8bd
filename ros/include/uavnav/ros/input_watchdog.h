#pragma once
/**
 * @file
 * The navigation node's watchdog: is what the UAV knows recent enough to fly on?
 */

#include <string>

namespace uavnav::ros {

/** How old the inputs may be. */
struct WatchdogConfig {
  /** Odometry older than this (ROS time minus its stamp) stops the UAV, seconds. */
  double max_odometry_age_s = 0.15;
  /** An obstacle snapshot older than this stops the UAV, seconds. */
  double max_obstacle_age_s = 0.15;
  /** Whether obstacle snapshots are required at all (false: fly on the static map alone). */
  bool require_obstacles = true;

  /** @throws core::ConfigError "<source>: <field>: ..." for a non-finite or non-positive age. */
  void Validate(const std::string& source = "WatchdogConfig") const;
};

/** Whether the inputs are fresh, and if not, which one is stale and why. */
struct InputHealth {
  /** True when the UAV may fly on the inputs. */
  bool fresh = false;
  /** Why not ("odometry stale: 0.31 s old (limit 0.15 s)"), "" when fresh. */
  std::string reason;
};

/**
 * Remembers the stamps of the latest accepted odometry and obstacle snapshot and judges their
 * age against ROS time. An input stamped after `now` (a clock that lags, e.g. simulated time
 * published after the data) counts as fresh.
 */
class InputWatchdog {
 public:
  /** @throws core::ConfigError for an invalid config. */
  explicit InputWatchdog(WatchdogConfig config);
  /** An odometry message stamped stamp_s was accepted. */
  void NoteOdometry(double stamp_s) {
    odometry_s_ = stamp_s;
    has_odometry_ = true;
  }
  /** An obstacle snapshot stamped stamp_s was accepted. */
  void NoteObstacles(double stamp_s) {
    obstacles_s_ = stamp_s;
    has_obstacles_ = true;
  }
  /** The inputs' health at ROS time now_s. */
  InputHealth Check(double now_s) const;
  /** The settings. */
  const WatchdogConfig& config() const { return config_; }

 private:
  WatchdogConfig config_;
  bool has_odometry_ = false;
  bool has_obstacles_ = false;
  double odometry_s_ = 0.0;
  double obstacles_s_ = 0.0;
};

}  // namespace uavnav::ros
