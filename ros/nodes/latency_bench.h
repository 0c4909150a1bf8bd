#pragma once
/**
 * @file
 * The measuring side of the navigation node's latency benchmark (scripts/bench_ros, docs/ros.md):
 * publishes a moving odometry and `~tracks` moving spheres around it at `~rate` Hz and times each
 * `cmd_vel` of the odometry's stamp (the round trip), collecting the node's own figures from
 * `status`. One class for both ways to run it: `uavnav_ros_bench` (its own process, over TCP) and
 * the nodelet `uavnav/LatencyBenchNodelet` (in the navigation nodelet's manager, zero-copy).
 * A benchmark, not a test.
 */

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace uavnav::ros {

/**
 * The benchmark on the handles it is given (topics `odom`, `obstacles`, `goal` out, `cmd_vel`,
 * `status` in; parameters `~scenario`, `~tracks`, `~rate`, `~duration`, `~warmup`, `~closest`,
 * `~result_file`). After `~warmup` + `~duration` seconds it stops publishing, prints its JSON and
 * writes it to `~result_file`. Messages go out as shared pointers. Its callbacks must run one at
 * a time.
 */
class LatencyBench {
 public:
  /**
   * Reads the parameters and starts publishing; `shut_down_when_done`: ros::shutdown() once the
   * figures are written (its own process; a nodelet leaves its manager to whoever started it).
   * @throws core::ConfigError on a bad parameter.
   */
  LatencyBench(::ros::NodeHandle& topics, const ::ros::NodeHandle& parameters,
               bool shut_down_when_done);

 private:
  using Clock = std::chrono::steady_clock;

  void OnTick(const ::ros::WallTimerEvent&);
  void OnCommand(const geometry_msgs::TwistStamped::ConstPtr& m);
  void OnStatus(const diagnostic_msgs::DiagnosticArray::ConstPtr& m);
  void Finish();

  Eigen::Vector3d start_, goal_;
  int tracks_ = 50;
  double rate_ = 20.0, duration_s_ = 20.0, warmup_s_ = 2.0, closest_m_ = 3.4;
  std::string result_file_;
  bool shut_down_when_done_ = true;
  bool finished_ = false;
  ::ros::Publisher odometry_, obstacles_, goal_pub_;
  ::ros::Subscriber command_, status_;
  ::ros::WallTimer timer_;
  ::ros::WallTime begin_;
  std::map<uint64_t, Clock::time_point> sent_;
  std::set<uint64_t> measured_;
  std::vector<double> latency_us_, decide_us_, input_age_us_, in_node_us_;
  std::map<std::string, int> modes_;
};

}  // namespace uavnav::ros
