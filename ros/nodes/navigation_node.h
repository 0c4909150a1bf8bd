#pragma once
/**
 * @file
 * The navigation node's body — parameters, subscriptions, publications, the watchdog's timer,
 * markers and the reference path — over uavnav::ros::NavigationCore (which decides). One class
 * for both ways to run it: `uavnav_node` (its own process) and the nodelet
 * `uavnav/NavigationNodelet` (in a nodelet manager, zero-copy with the nodelets beside it).
 * Topics, messages, parameters and frames: docs/ros.md.
 */

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "uavnav/hybrid/env_config.h"
#include "uavnav/ros/navigation_core.h"
#include "uavnav/ros/route_planning.h"

namespace uavnav::ros {

/**
 * The navigation node on the handles it is given: topics (`odom`, `obstacles`, `goal` in;
 * `cmd_vel`, `status`, `reference_path`, `markers` out) on `topics`, parameters (`~scenario`,
 * `~checkpoint` | `~controller`, `~rate`, ...) from `parameters`. Callbacks take the messages'
 * shared pointers and messages are published as shared pointers, so that a subscriber in the
 * same process (a nodelet manager) gets them without serialisation. Not thread-safe: its
 * callbacks must run one at a time (ros::spin(), or a nodelet's single-threaded handles).
 */
class NavigationNode {
 public:
  /**
   * Reads the parameters, loads the map and the controller, subscribes and advertises.
   * `log_name` starts every log line (the node's or the nodelet's name).
   * @throws core::ConfigError on a missing or bad parameter, a file's error otherwise.
   */
  NavigationNode(::ros::NodeHandle& topics, const ::ros::NodeHandle& parameters,
                 std::string log_name);

 private:
  struct Setup;
  NavigationNode(::ros::NodeHandle& topics, const ::ros::NodeHandle& parameters,
                 std::string log_name, Setup setup);
  static Setup ReadSetup(const ::ros::NodeHandle& parameters);

  using Clock = std::chrono::steady_clock;

  void OnOdometry(const ::ros::MessageEvent<nav_msgs::Odometry const>& event);
  void OnObstacles(const visualization_msgs::MarkerArray::ConstPtr& message);
  void OnGoal(const geometry_msgs::PoseStamped::ConstPtr& message);
  void OnWatch(const ::ros::TimerEvent&);
  void OnMarkers(const ::ros::TimerEvent&);

  // True when accepted; else counts and logs the refusal (nothing is published from it).
  bool Accept(const std::string& problem);
  void DecideIfReady(Clock::time_point start);
  void Publish(const NavigationCommand& c, Clock::time_point start);
  void StartPlan();
  void PublishFinishedPlans();

  std::string log_name_;
  std::shared_ptr<const geometry::Scenario> map_;
  hybrid::EnvConfig env_;
  std::string frame_;
  NavigationCore core_;
  ::ros::Publisher command_, status_, path_, markers_;
  ::ros::Subscriber odometry_, obstacles_, goal_;
  ::ros::Timer watch_, marker_timer_;
  ::ros::Time last_odometry_stamp_;
  double last_odometry_s_ = -1.0;
  double input_age_us_ = 0.0;
  double queued_us_ = 0.0;
  Eigen::Vector3d last_command_ = Eigen::Vector3d::Zero();
  NavigationMode mode_ = NavigationMode::kWaiting;
  std::string reason_ = "-";
  long refused_ = 0;
  std::string last_refusal_;
  bool plan_reference_ = true;
  bool plan_requested_ = false;
  std::vector<std::pair<int, std::future<planning::PlanResult>>> plans_;
};

}  // namespace uavnav::ros
