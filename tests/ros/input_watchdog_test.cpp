// The watchdog's limits, checked from both sides.
#include "uavnav/ros/input_watchdog.h"

#include <catch2/catch.hpp>

#include "uavnav/core/config_error.h"

namespace uavnav::ros {
namespace {

TEST_CASE("watchdog: stale exactly beyond each limit, with the input and its age named") {
  WatchdogConfig config;
  config.max_odometry_age_s = 0.15;
  config.max_obstacle_age_s = 0.25;
  InputWatchdog watchdog(config);
  CHECK(watchdog.Check(5.0).reason == "no odometry yet");
  watchdog.NoteOdometry(10.0);
  CHECK(watchdog.Check(10.0).reason == "no obstacle snapshot yet");
  watchdog.NoteObstacles(10.0);
  CHECK(watchdog.Check(10.0).fresh);
  CHECK(watchdog.Check(10.149).fresh);
  CHECK(watchdog.Check(9.0).fresh);  // a lagging clock: stamped after now
  InputHealth stale = watchdog.Check(10.151);
  CHECK_FALSE(stale.fresh);
  CHECK(stale.reason == "odometry stale: 0.151 s old (limit 0.15 s)");
  watchdog.NoteOdometry(10.2);
  CHECK(watchdog.Check(10.249).fresh);
  stale = watchdog.Check(10.251);
  CHECK(stale.reason == "obstacles stale: 0.251 s old (limit 0.25 s)");
}

TEST_CASE("watchdog: without required obstacles only odometry counts") {
  WatchdogConfig config;
  config.require_obstacles = false;
  InputWatchdog watchdog(config);
  watchdog.NoteOdometry(1.0);
  CHECK(watchdog.Check(1.1).fresh);
}

TEST_CASE("watchdog: limits must be finite and positive") {
  WatchdogConfig config;
  config.max_odometry_age_s = 0;
  REQUIRE_THROWS_WITH(InputWatchdog(config),
                      "WatchdogConfig: max_odometry_age: must be a finite number > 0, got 0");
  config.max_odometry_age_s = 0.1;
  config.max_obstacle_age_s = -1;
  REQUIRE_THROWS_WITH(config.Validate("uavnav_node"),
                      "uavnav_node: max_obstacle_age: must be a finite number > 0, got -1");
}

}  // namespace
}  // namespace uavnav::ros
