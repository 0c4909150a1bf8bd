// uavnav_node: the flight stack (observation → controller → safety supervisor) over ROS 1.
// Topics, messages, parameters and frames: docs/ros.md. The decisions themselves are
// uavnav::ros::NavigationCore (ROS-free); this file converts messages and publishes.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <vector>

#include "message_conversion.h"
#include "node_params.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/supervisor_config.h"
#include "uavnav/ros/flight_map.h"
#include "uavnav/ros/navigation_core.h"
#include "uavnav/ros/route_planning.h"

namespace {

namespace un = uavnav::ros;
namespace hybrid = uavnav::hybrid;
using Clock = std::chrono::steady_clock;

struct Setup {
  std::shared_ptr<const uavnav::geometry::Scenario> map;
  hybrid::EnvConfig env;
  std::unique_ptr<hybrid::Controller> controller;
  std::optional<hybrid::SupervisorConfig> supervisor;
  un::NavigationConfig config;
};

Setup ReadSetup(const ros::NodeHandle& p) {
  Setup s;
  s.map = un::LoadFlightMap(un::RequiredParam(p, "scenario"), un::SeedParam(p, "scenario_seed"));
  const std::string env_file = un::Param<std::string>(p, "env_config", "");
  s.env = env_file.empty() ? hybrid::BuiltInHybridEnvConfig() : hybrid::LoadEnvConfig(env_file);
  const std::string checkpoint = un::Param<std::string>(p, "checkpoint", "");
  const std::string controller = un::Param<std::string>(p, "controller", "");
  if (checkpoint.empty() == controller.empty()) {
    throw uavnav::core::ConfigError(
        "rosparam", "~checkpoint",
        "give exactly one of ~checkpoint (a policy) and ~controller (a baseline)");
  }
  s.controller = hybrid::MakeController(controller, checkpoint, s.map, &s.env);
  if (un::Param<bool>(p, "supervisor", true)) {
    const std::string file = un::Param<std::string>(p, "supervisor_config", "");
    s.supervisor = file.empty() ? hybrid::SupervisorConfig{} : hybrid::LoadSupervisorConfig(file);
  }
  un::NavigationConfig& c = s.config;
  c.frames.map = un::Param<std::string>(p, "map_frame", c.frames.map);
  c.frames.base = un::Param<std::string>(p, "base_frame", c.frames.base);
  c.watchdog.max_odometry_age_s =
      un::Param<double>(p, "max_odometry_age", c.watchdog.max_odometry_age_s);
  c.watchdog.max_obstacle_age_s =
      un::Param<double>(p, "max_obstacle_age", c.watchdog.max_obstacle_age_s);
  c.watchdog.require_obstacles =
      un::Param<bool>(p, "require_obstacles", c.watchdog.require_obstacles);
  c.synchronous = un::Param<bool>(p, "synchronous", c.synchronous);
  c.max_obstacle_slots = un::Param<int>(p, "max_obstacle_slots", c.max_obstacle_slots);
  c.goal_altitude_m = un::Param<double>(p, "goal_altitude", c.goal_altitude_m);
  c.seed = un::SeedParam(p, "seed").value_or(0);
  hybrid::SensingUncertainty& u = c.uncertainty;
  u.latency_s = un::Param<double>(p, "sensing_uncertainty/latency", 0.0);
  u.position_noise_m = un::Param<double>(p, "sensing_uncertainty/position_noise", 0.0);
  u.velocity_noise_mps = un::Param<double>(p, "sensing_uncertainty/velocity_noise", 0.0);
  u.obstacle_position_noise_m =
      un::Param<double>(p, "sensing_uncertainty/obstacle_position_noise", 0.0);
  u.obstacle_velocity_noise_mps =
      un::Param<double>(p, "sensing_uncertainty/obstacle_velocity_noise", 0.0);
  u.response_time_s = un::Param<double>(p, "sensing_uncertainty/response_time", 0.0);
  return s;
}

class NavigationNode {
 public:
  NavigationNode(ros::NodeHandle& nh, const ros::NodeHandle& p, Setup setup)
      : map_(setup.map),
        env_(setup.env),
        frame_(setup.config.frames.map),
        core_(setup.map, setup.env, std::move(setup.controller), setup.supervisor, setup.config) {
    const double rate = un::Param<double>(p, "rate", 100.0);
    const double marker_rate = un::Param<double>(p, "marker_rate", 5.0);
    plan_reference_ = un::Param<bool>(p, "plan_reference", true);
    if (!(rate > 0)) throw uavnav::core::ConfigError("rosparam", "~rate", "must be > 0");
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    command_ = nh.advertise<geometry_msgs::TwistStamped>("cmd_vel", 10);
    status_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("status", 10);
    path_ = nh.advertise<nav_msgs::Path>("reference_path", 1, true);
    markers_ = nh.advertise<visualization_msgs::MarkerArray>("markers", 1);
    odometry_ = nh.subscribe("odom", 10, &NavigationNode::OnOdometry, this, hints);
    obstacles_ = nh.subscribe("obstacles", 10, &NavigationNode::OnObstacles, this, hints);
    goal_ = nh.subscribe("goal", 1, &NavigationNode::OnGoal, this, hints);
    watch_ = nh.createTimer(ros::Duration(1.0 / rate), &NavigationNode::OnWatch, this);
    if (marker_rate > 0) {
      marker_timer_ =
          nh.createTimer(ros::Duration(1.0 / marker_rate), &NavigationNode::OnMarkers, this);
    }
    ROS_INFO_STREAM("uavnav_node: map '"
                    << map_->name() << "' (" << map_->num_static() << " static obstacles), "
                    << (setup.supervisor ? "with" : "without")
                    << " the supervisor, decision interval " << env_.action_repeat * env_.dt
                    << " s; waiting for a goal");
  }

 private:
  void OnOdometry(const ros::MessageEvent<nav_msgs::Odometry const>& event) {
    const Clock::time_point start = Clock::now();
    const nav_msgs::Odometry::ConstPtr& message = event.getMessage();
    // On wall time: how long the message took from its stamp, and from roscpp's receipt (its
    // network thread) to this callback.
    if (!ros::Time::isSimTime()) {
      const ros::Time now = ros::Time::now();
      input_age_us_ = (now - message->header.stamp).toSec() * 1e6;
      queued_us_ = (now - event.getReceiptTime()).toSec() * 1e6;
    }
    if (!Accept(core_.AcceptOdometry(un::FromMessage(*message)))) return;
    last_odometry_stamp_ = message->header.stamp;
    last_odometry_s_ = message->header.stamp.toSec();
    DecideIfReady(start);
  }

  void OnObstacles(const visualization_msgs::MarkerArray::ConstPtr& message) {
    const Clock::time_point start = Clock::now();
    if (!Accept(core_.AcceptObstacles(un::FromMessage(*message, ros::Time::now().toSec())))) return;
    DecideIfReady(start);
  }

  void OnGoal(const geometry_msgs::PoseStamped::ConstPtr& message) {
    if (!Accept(core_.AcceptGoal(un::FromMessage(*message)))) return;
    const Eigen::Vector3d& g = core_.goal();
    ROS_INFO("uavnav_node: mission %d: goal (%.2f, %.2f, %.2f) accepted", core_.missions(), g.x(),
             g.y(), g.z());
    plan_requested_ = plan_reference_;
  }

  void OnWatch(const ros::TimerEvent&) {
    if (std::optional<un::NavigationCommand> hold = core_.Watch(ros::Time::now().toSec())) {
      Publish(*hold, Clock::now());
    }
    PublishFinishedPlans();
  }

  void OnMarkers(const ros::TimerEvent&) {
    if (markers_.getNumSubscribers() == 0) return;
    visualization_msgs::MarkerArray array;
    const ros::Time stamp = ros::Time::now();
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    clear.header.frame_id = frame_;
    array.markers.push_back(clear);
    un::AppendStaticMarkers(*map_, frame_, stamp, &array);
    const hybrid::PerceivedState& s = core_.state();
    const auto& obstacles = core_.tracks().map().scenario().obstacles();
    int id = 0;
    for (const uavnav::geometry::TrackedObstacle& t : s.tracks) {
      visualization_msgs::Marker m =
          ShapeMarker(obstacles[t.obstacle], t.center, "tracks", id++, stamp);
      array.markers.push_back(m);
      visualization_msgs::Marker arrow =
          Arrow(t.center, t.center + t.velocity, "track_velocity", id++, stamp);
      array.markers.push_back(arrow);
    }
    if (core_.has_goal()) {
      visualization_msgs::Marker goal =
          Sphere(core_.goal(), env_.success_radius_m, "goal", 0, stamp);
      goal.color.g = 1.0f;
      array.markers.push_back(goal);
    }
    visualization_msgs::Marker uav = Sphere(s.position, env_.uav_radius_m, "uav", 0, stamp);
    uav.color.b = 1.0f;
    array.markers.push_back(uav);
    visualization_msgs::Marker safety =
        Sphere(s.position, env_.uav_radius_m + env_.safety_distance_m, "uav", 1, stamp);
    safety.color.b = 1.0f;
    safety.color.a = 0.15f;
    array.markers.push_back(safety);
    array.markers.push_back(Arrow(s.position, s.position + last_command_, "command", 0, stamp));
    markers_.publish(array);
  }

  // True when accepted; else counts and logs the refusal (nothing is published from it).
  bool Accept(const std::string& problem) {
    if (problem.empty()) return true;
    ++refused_;
    last_refusal_ = problem;
    ROS_WARN_STREAM_THROTTLE(1.0, "uavnav_node: refused: " << problem);
    return false;
  }

  void DecideIfReady(Clock::time_point start) {
    if (!core_.ReadyToDecide()) return;
    Publish(core_.Decide(ros::Time::now().toSec()), start);
    if (plan_requested_ && core_.has_odometry() && core_.has_goal()) StartPlan();
  }

  void Publish(const un::NavigationCommand& c, Clock::time_point start) {
    const ros::Time stamp =
        c.stamp_s == last_odometry_s_ ? last_odometry_stamp_ : ros::Time(c.stamp_s);
    if (c.mode != mode_ || c.reason != reason_) {
      const std::string text = un::ToString(c.mode) + (c.reason.empty() ? "" : ": " + c.reason);
      if (c.mode == un::NavigationMode::kHolding) {
        ROS_WARN_STREAM("uavnav_node: " << text);
      } else {
        ROS_INFO_STREAM("uavnav_node: " << text);
      }
      mode_ = c.mode;
      reason_ = c.reason;
    }
    last_command_ = c.velocity_mps;
    const double decide_us =
        std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    const bool on_odometry = c.stamp_s == last_odometry_s_;
    command_.publish(un::CommandMessage(c, frame_, stamp));
    status_.publish(un::StatusMessage(c, stamp, core_.missions(), refused_, last_refusal_,
                                      decide_us, on_odometry ? queued_us_ + decide_us : 0.0,
                                      on_odometry ? input_age_us_ : 0.0));
  }

  void StartPlan() {
    plan_requested_ = false;
    plans_.push_back({core_.missions(), std::async(std::launch::async, un::PlanRoute, map_, env_,
                                                   core_.odometry().position, core_.goal(), 2.0)});
  }

  void PublishFinishedPlans() {
    for (auto it = plans_.begin(); it != plans_.end();) {
      if (it->second.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
        ++it;
        continue;
      }
      const uavnav::planning::PlanResult plan = it->second.get();
      if (it->first == core_.missions()) {
        nav_msgs::Path path;
        path.header.stamp = ros::Time::now();
        path.header.frame_id = frame_;
        for (const Eigen::Vector3d& w : plan.waypoints) {
          geometry_msgs::PoseStamped pose;
          pose.header = path.header;
          pose.pose.position = un::ToPoint(w);
          pose.pose.orientation.w = 1.0;
          path.poses.push_back(pose);
        }
        path_.publish(path);
        ROS_INFO("uavnav_node: reference path %s, %.1f m, %zu waypoints",
                 uavnav::planning::ToString(plan.status).c_str(), plan.length_m,
                 plan.waypoints.size());
      }
      it = plans_.erase(it);
    }
  }

  visualization_msgs::Marker Base(const std::string& ns, int id, const ros::Time& stamp) const {
    visualization_msgs::Marker m;
    m.header.stamp = stamp;
    m.header.frame_id = frame_;
    m.ns = ns;
    m.id = id;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.color.a = 0.8f;
    return m;
  }

  visualization_msgs::Marker Sphere(const Eigen::Vector3d& c, double radius, const std::string& ns,
                                    int id, const ros::Time& stamp) const {
    visualization_msgs::Marker m = Base(ns, id, stamp);
    m.type = visualization_msgs::Marker::SPHERE;
    m.pose.position = un::ToPoint(c);
    m.scale.x = m.scale.y = m.scale.z = 2.0 * radius;
    return m;
  }

  visualization_msgs::Marker Arrow(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                   const std::string& ns, int id, const ros::Time& stamp) const {
    visualization_msgs::Marker m = Base(ns, id, stamp);
    m.type = visualization_msgs::Marker::ARROW;
    m.points = {un::ToPoint(from), un::ToPoint(to)};
    m.scale.x = 0.1;
    m.scale.y = 0.2;
    m.color.r = m.color.g = 1.0f;
    return m;
  }

  visualization_msgs::Marker ShapeMarker(const uavnav::geometry::Obstacle& o,
                                         const Eigen::Vector3d& c, const std::string& ns, int id,
                                         const ros::Time& stamp) const {
    visualization_msgs::Marker m = Sphere(c, o.shape.radius_m, ns, id, stamp);
    const Eigen::Quaterniond q(o.rotation);
    m.pose.orientation.w = q.w(), m.pose.orientation.x = q.x();
    m.pose.orientation.y = q.y(), m.pose.orientation.z = q.z();
    if (o.shape.type == uavnav::geometry::ShapeType::kBox) {
      m.type = visualization_msgs::Marker::CUBE;
      m.scale.x = o.shape.box_size_m.x(), m.scale.y = o.shape.box_size_m.y();
      m.scale.z = o.shape.box_size_m.z();
    } else if (o.shape.type == uavnav::geometry::ShapeType::kCylinder) {
      m.type = visualization_msgs::Marker::CYLINDER;
      m.scale.z = o.shape.height_m;
    }
    m.color.r = 1.0f;
    m.color.g = 0.3f;
    return m;
  }

  std::shared_ptr<const uavnav::geometry::Scenario> map_;
  hybrid::EnvConfig env_;
  std::string frame_;
  un::NavigationCore core_;
  ros::Publisher command_, status_, path_, markers_;
  ros::Subscriber odometry_, obstacles_, goal_;
  ros::Timer watch_, marker_timer_;
  ros::Time last_odometry_stamp_;
  double last_odometry_s_ = -1.0;
  double input_age_us_ = 0.0;
  double queued_us_ = 0.0;
  Eigen::Vector3d last_command_ = Eigen::Vector3d::Zero();
  un::NavigationMode mode_ = un::NavigationMode::kWaiting;
  std::string reason_ = "-";
  long refused_ = 0;
  std::string last_refusal_;
  bool plan_reference_ = true;
  bool plan_requested_ = false;
  std::vector<std::pair<int, std::future<uavnav::planning::PlanResult>>> plans_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "uavnav_node");
  ros::NodeHandle nh;
  ros::NodeHandle p("~");
  try {
    NavigationNode node(nh, p, ReadSetup(p));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("uavnav_node: %s", e.what());
    return 2;
  }
  return 0;
}
