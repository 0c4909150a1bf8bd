// The navigation node's body (navigation_node.h): messages in and out around NavigationCore.
#include "navigation_node.h"

#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Path.h>

#include <boost/make_shared.hpp>
#include <optional>

#include "message_conversion.h"
#include "node_params.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/hybrid/supervisor_config.h"
#include "uavnav/ros/flight_map.h"

namespace uavnav::ros {

namespace {

visualization_msgs::Marker Base(const std::string& frame, const std::string& ns, int id,
                                const ::ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.ns = ns;
  m.id = id;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.a = 0.8f;
  return m;
}

visualization_msgs::Marker Sphere(const std::string& frame, const Eigen::Vector3d& c, double radius,
                                  const std::string& ns, int id, const ::ros::Time& stamp) {
  visualization_msgs::Marker m = Base(frame, ns, id, stamp);
  m.type = visualization_msgs::Marker::SPHERE;
  m.pose.position = ToPoint(c);
  m.scale.x = m.scale.y = m.scale.z = 2.0 * radius;
  return m;
}

visualization_msgs::Marker Arrow(const std::string& frame, const Eigen::Vector3d& from,
                                 const Eigen::Vector3d& to, const std::string& ns, int id,
                                 const ::ros::Time& stamp) {
  visualization_msgs::Marker m = Base(frame, ns, id, stamp);
  m.type = visualization_msgs::Marker::ARROW;
  m.points = {ToPoint(from), ToPoint(to)};
  m.scale.x = 0.1;
  m.scale.y = 0.2;
  m.color.r = m.color.g = 1.0f;
  return m;
}

visualization_msgs::Marker ShapeMarker(const std::string& frame, const geometry::Obstacle& o,
                                       const Eigen::Vector3d& c, const std::string& ns, int id,
                                       const ::ros::Time& stamp) {
  visualization_msgs::Marker m = Sphere(frame, c, o.shape.radius_m, ns, id, stamp);
  const Eigen::Quaterniond q(o.rotation);
  m.pose.orientation.w = q.w(), m.pose.orientation.x = q.x();
  m.pose.orientation.y = q.y(), m.pose.orientation.z = q.z();
  if (o.shape.type == geometry::ShapeType::kBox) {
    m.type = visualization_msgs::Marker::CUBE;
    m.scale.x = o.shape.box_size_m.x(), m.scale.y = o.shape.box_size_m.y();
    m.scale.z = o.shape.box_size_m.z();
  } else if (o.shape.type == geometry::ShapeType::kCylinder) {
    m.type = visualization_msgs::Marker::CYLINDER;
    m.scale.z = o.shape.height_m;
  }
  m.color.r = 1.0f;
  m.color.g = 0.3f;
  return m;
}

// Published as a shared pointer: a subscriber in the same process gets this very message.
template <typename Message>
void PublishShared(const ::ros::Publisher& publisher, Message&& message) {
  publisher.publish(boost::make_shared<std::decay_t<Message>>(std::forward<Message>(message)));
}

}  // namespace

struct NavigationNode::Setup {
  std::shared_ptr<const geometry::Scenario> map;
  hybrid::EnvConfig env;
  std::unique_ptr<hybrid::Controller> controller;
  std::optional<hybrid::SupervisorConfig> supervisor;
  NavigationConfig config;
};

NavigationNode::Setup NavigationNode::ReadSetup(const ::ros::NodeHandle& p) {
  Setup s;
  s.map = LoadFlightMap(RequiredParam(p, "scenario"), SeedParam(p, "scenario_seed"));
  const std::string env_file = Param<std::string>(p, "env_config", "");
  s.env = env_file.empty() ? hybrid::BuiltInHybridEnvConfig() : hybrid::LoadEnvConfig(env_file);
  const std::string checkpoint = Param<std::string>(p, "checkpoint", "");
  const std::string controller = Param<std::string>(p, "controller", "");
  if (checkpoint.empty() == controller.empty()) {
    throw core::ConfigError(
        "rosparam", "~checkpoint",
        "give exactly one of ~checkpoint (a policy) and ~controller (a baseline)");
  }
  s.controller = hybrid::MakeController(controller, checkpoint, s.map, &s.env);
  if (Param<bool>(p, "supervisor", true)) {
    const std::string file = Param<std::string>(p, "supervisor_config", "");
    s.supervisor = file.empty() ? hybrid::SupervisorConfig{} : hybrid::LoadSupervisorConfig(file);
  }
  NavigationConfig& c = s.config;
  c.frames.map = Param<std::string>(p, "map_frame", c.frames.map);
  c.frames.base = Param<std::string>(p, "base_frame", c.frames.base);
  c.watchdog.max_odometry_age_s =
      Param<double>(p, "max_odometry_age", c.watchdog.max_odometry_age_s);
  c.watchdog.max_obstacle_age_s =
      Param<double>(p, "max_obstacle_age", c.watchdog.max_obstacle_age_s);
  c.watchdog.require_obstacles = Param<bool>(p, "require_obstacles", c.watchdog.require_obstacles);
  c.synchronous = Param<bool>(p, "synchronous", c.synchronous);
  c.max_obstacle_slots = Param<int>(p, "max_obstacle_slots", c.max_obstacle_slots);
  c.goal_altitude_m = Param<double>(p, "goal_altitude", c.goal_altitude_m);
  c.seed = SeedParam(p, "seed").value_or(0);
  hybrid::SensingUncertainty& u = c.uncertainty;
  u.latency_s = Param<double>(p, "sensing_uncertainty/latency", 0.0);
  u.position_noise_m = Param<double>(p, "sensing_uncertainty/position_noise", 0.0);
  u.velocity_noise_mps = Param<double>(p, "sensing_uncertainty/velocity_noise", 0.0);
  u.obstacle_position_noise_m =
      Param<double>(p, "sensing_uncertainty/obstacle_position_noise", 0.0);
  u.obstacle_velocity_noise_mps =
      Param<double>(p, "sensing_uncertainty/obstacle_velocity_noise", 0.0);
  u.response_time_s = Param<double>(p, "sensing_uncertainty/response_time", 0.0);
  return s;
}

NavigationNode::NavigationNode(::ros::NodeHandle& topics, const ::ros::NodeHandle& parameters,
                               std::string log_name)
    : NavigationNode(topics, parameters, std::move(log_name), ReadSetup(parameters)) {}

NavigationNode::NavigationNode(::ros::NodeHandle& nh, const ::ros::NodeHandle& p,
                               std::string log_name, Setup setup)
    : log_name_(std::move(log_name)),
      map_(setup.map),
      env_(setup.env),
      frame_(setup.config.frames.map),
      core_(setup.map, setup.env, std::move(setup.controller), setup.supervisor, setup.config) {
  const double rate = Param<double>(p, "rate", 100.0);
  const double marker_rate = Param<double>(p, "marker_rate", 5.0);
  plan_reference_ = Param<bool>(p, "plan_reference", true);
  if (!(rate > 0)) throw core::ConfigError("rosparam", "~rate", "must be > 0");
  const ::ros::TransportHints hints = ::ros::TransportHints().tcpNoDelay();
  command_ = nh.advertise<geometry_msgs::TwistStamped>("cmd_vel", 10);
  status_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("status", 10);
  path_ = nh.advertise<nav_msgs::Path>("reference_path", 1, true);
  markers_ = nh.advertise<visualization_msgs::MarkerArray>("markers", 1);
  odometry_ = nh.subscribe("odom", 10, &NavigationNode::OnOdometry, this, hints);
  obstacles_ = nh.subscribe("obstacles", 10, &NavigationNode::OnObstacles, this, hints);
  goal_ = nh.subscribe("goal", 1, &NavigationNode::OnGoal, this, hints);
  watch_ = nh.createTimer(::ros::Duration(1.0 / rate), &NavigationNode::OnWatch, this);
  if (marker_rate > 0) {
    marker_timer_ =
        nh.createTimer(::ros::Duration(1.0 / marker_rate), &NavigationNode::OnMarkers, this);
  }
  ROS_INFO_STREAM(log_name_ << ": map '" << map_->name() << "' (" << map_->num_static()
                            << " static obstacles), " << (setup.supervisor ? "with" : "without")
                            << " the supervisor, decision interval " << env_.action_repeat * env_.dt
                            << " s; waiting for a goal");
}

void NavigationNode::OnOdometry(const ::ros::MessageEvent<nav_msgs::Odometry const>& event) {
  const Clock::time_point start = Clock::now();
  const nav_msgs::Odometry::ConstPtr& message = event.getMessage();
  // On wall time: how long the message took from its stamp, and from roscpp's receipt (its
  // network thread, or the publisher's thread in the same process) to this callback.
  if (!::ros::Time::isSimTime()) {
    const ::ros::Time now = ::ros::Time::now();
    input_age_us_ = (now - message->header.stamp).toSec() * 1e6;
    queued_us_ = (now - event.getReceiptTime()).toSec() * 1e6;
  }
  if (!Accept(core_.AcceptOdometry(FromMessage(*message)))) return;
  last_odometry_stamp_ = message->header.stamp;
  last_odometry_s_ = message->header.stamp.toSec();
  DecideIfReady(start);
}

void NavigationNode::OnObstacles(const visualization_msgs::MarkerArray::ConstPtr& message) {
  const Clock::time_point start = Clock::now();
  if (!Accept(core_.AcceptObstacles(FromMessage(*message, ::ros::Time::now().toSec())))) return;
  DecideIfReady(start);
}

void NavigationNode::OnGoal(const geometry_msgs::PoseStamped::ConstPtr& message) {
  if (!Accept(core_.AcceptGoal(FromMessage(*message)))) return;
  const Eigen::Vector3d& g = core_.goal();
  ROS_INFO("%s: mission %d: goal (%.2f, %.2f, %.2f) accepted", log_name_.c_str(), core_.missions(),
           g.x(), g.y(), g.z());
  plan_requested_ = plan_reference_;
}

void NavigationNode::OnWatch(const ::ros::TimerEvent&) {
  if (std::optional<NavigationCommand> hold = core_.Watch(::ros::Time::now().toSec())) {
    Publish(*hold, Clock::now());
  }
  PublishFinishedPlans();
}

void NavigationNode::OnMarkers(const ::ros::TimerEvent&) {
  if (markers_.getNumSubscribers() == 0) return;
  visualization_msgs::MarkerArray array;
  const ::ros::Time stamp = ::ros::Time::now();
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  clear.header.frame_id = frame_;
  array.markers.push_back(clear);
  AppendStaticMarkers(*map_, frame_, stamp, &array);
  const hybrid::PerceivedState& s = core_.state();
  const auto& obstacles = core_.tracks().map().scenario().obstacles();
  int id = 0;
  for (const geometry::TrackedObstacle& t : s.tracks) {
    array.markers.push_back(
        ShapeMarker(frame_, obstacles[t.obstacle], t.center, "tracks", id++, stamp));
    array.markers.push_back(
        Arrow(frame_, t.center, t.center + t.velocity, "track_velocity", id++, stamp));
  }
  if (core_.has_goal()) {
    visualization_msgs::Marker goal =
        Sphere(frame_, core_.goal(), env_.success_radius_m, "goal", 0, stamp);
    goal.color.g = 1.0f;
    array.markers.push_back(goal);
  }
  visualization_msgs::Marker uav = Sphere(frame_, s.position, env_.uav_radius_m, "uav", 0, stamp);
  uav.color.b = 1.0f;
  array.markers.push_back(uav);
  visualization_msgs::Marker safety =
      Sphere(frame_, s.position, env_.uav_radius_m + env_.safety_distance_m, "uav", 1, stamp);
  safety.color.b = 1.0f;
  safety.color.a = 0.15f;
  array.markers.push_back(safety);
  array.markers.push_back(
      Arrow(frame_, s.position, s.position + last_command_, "command", 0, stamp));
  PublishShared(markers_, std::move(array));
}

bool NavigationNode::Accept(const std::string& problem) {
  if (problem.empty()) return true;
  ++refused_;
  last_refusal_ = problem;
  ROS_WARN_STREAM_THROTTLE(1.0, log_name_ << ": refused: " << problem);
  return false;
}

void NavigationNode::DecideIfReady(Clock::time_point start) {
  if (!core_.ReadyToDecide()) return;
  Publish(core_.Decide(::ros::Time::now().toSec()), start);
  if (plan_requested_ && core_.has_odometry() && core_.has_goal()) StartPlan();
}

void NavigationNode::Publish(const NavigationCommand& c, Clock::time_point start) {
  const ::ros::Time stamp =
      c.stamp_s == last_odometry_s_ ? last_odometry_stamp_ : ::ros::Time(c.stamp_s);
  if (c.mode != mode_ || c.reason != reason_) {
    const std::string text = ToString(c.mode) + (c.reason.empty() ? "" : ": " + c.reason);
    if (c.mode == NavigationMode::kHolding) {
      ROS_WARN_STREAM(log_name_ << ": " << text);
    } else {
      ROS_INFO_STREAM(log_name_ << ": " << text);
    }
    mode_ = c.mode;
    reason_ = c.reason;
  }
  last_command_ = c.velocity_mps;
  const double decide_us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
  const bool on_odometry = c.stamp_s == last_odometry_s_;
  PublishShared(command_, CommandMessage(c, frame_, stamp));
  PublishShared(status_, StatusMessage(c, stamp, core_.missions(), refused_, last_refusal_,
                                       decide_us, on_odometry ? queued_us_ + decide_us : 0.0,
                                       on_odometry ? input_age_us_ : 0.0));
}

void NavigationNode::StartPlan() {
  plan_requested_ = false;
  plans_.push_back({core_.missions(), std::async(std::launch::async, PlanRoute, map_, env_,
                                                 core_.odometry().position, core_.goal(), 2.0)});
}

void NavigationNode::PublishFinishedPlans() {
  for (auto it = plans_.begin(); it != plans_.end();) {
    if (it->second.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
      ++it;
      continue;
    }
    const planning::PlanResult plan = it->second.get();
    if (it->first == core_.missions()) {
      nav_msgs::Path path;
      path.header.stamp = ::ros::Time::now();
      path.header.frame_id = frame_;
      for (const Eigen::Vector3d& w : plan.waypoints) {
        geometry_msgs::PoseStamped pose;
        pose.header = path.header;
        pose.pose.position = ToPoint(w);
        pose.pose.orientation.w = 1.0;
        path.poses.push_back(pose);
      }
      PublishShared(path_, std::move(path));
      ROS_INFO("%s: reference path %s, %.1f m, %zu waypoints", log_name_.c_str(),
               planning::ToString(plan.status).c_str(), plan.length_m, plan.waypoints.size());
    }
    it = plans_.erase(it);
  }
}

}  // namespace uavnav::ros
