// uavnav_sim_node: the project's world and vehicle (UavNavEnv) over ROS 1: publishes odometry,
// obstacle tracks, the goal, TF map -> base_link (and /clock in lockstep), flies cmd_vel. The
// simulation itself is uavnav::ros::SimulationCore (ROS-free); docs/ros.md has the topics.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "message_conversion.h"
#include "node_params.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/hybrid/disturbances.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/ros/simulation_core.h"

namespace {

namespace un = uavnav::ros;
namespace hybrid = uavnav::hybrid;

// A sensor silenced over [at, at + length) of simulated time (fault injection; at < 0: never).
struct Silence {
  double at_s = -1.0;
  double length_s = 0.0;
  bool Covers(double t) const { return at_s >= 0 && t >= at_s && t < at_s + length_s; }
};

hybrid::EnvConfig ReadEnv(const ros::NodeHandle& p,
                          const std::shared_ptr<const uavnav::geometry::Scenario>& scenario) {
  const std::string env_file = un::Param<std::string>(p, "env_config", "");
  hybrid::EnvConfig env =
      env_file.empty() ? hybrid::BuiltInHybridEnvConfig() : hybrid::LoadEnvConfig(env_file);
  // The navigation's env: a checkpoint's settings (dt, decision interval, time budget, limits).
  const std::string checkpoint = un::Param<std::string>(p, "checkpoint", "");
  if (!checkpoint.empty()) hybrid::MakeController("", checkpoint, scenario, &env);
  const std::string disturbances = un::Param<std::string>(p, "disturbances", "");
  if (!disturbances.empty()) env.disturbances = hybrid::LoadDisturbances(disturbances);
  return env;
}

class SimulatorNode {
 public:
  SimulatorNode(ros::NodeHandle& nh, const ros::NodeHandle& p,
                std::shared_ptr<const uavnav::geometry::Scenario> scenario)
      : seed_(un::SeedParam(p, "seed").value_or(0)), sim_(scenario, ReadEnv(p, scenario)) {
    sim_.Reset(seed_);
    frames_.map = un::Param<std::string>(p, "map_frame", frames_.map);
    frames_.base = un::Param<std::string>(p, "base_frame", frames_.base);
    lockstep_ = un::Param<bool>(p, "lockstep", false);
    const double real_time_factor = un::Param<double>(p, "real_time_factor", 1.0);
    command_timeout_s_ = un::Param<double>(p, "command_timeout", 0.5);
    thrust_reinforcement_ = un::Param<bool>(p, "thrust_reinforcement", true);
    exit_on_end_ = un::Param<bool>(p, "exit_on_end", false);
    result_file_ = un::Param<std::string>(p, "result_file", "");
    odometry_silence_ = {un::Param<double>(p, "fault/odometry_silence_at", -1.0),
                         un::Param<double>(p, "fault/odometry_silence_for", 0.0)};
    obstacle_silence_ = {un::Param<double>(p, "fault/obstacle_silence_at", -1.0),
                         un::Param<double>(p, "fault/obstacle_silence_for", 0.0)};
    if (!(real_time_factor > 0))
      throw uavnav::core::ConfigError("rosparam", "~real_time_factor", "must be > 0");
    dt_ = sim_.env().config().dt;
    base_stamp_ = ros::Time(un::Param<double>(p, "start_time", 1000.0));

    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    odometry_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
    obstacles_ = nh.advertise<visualization_msgs::MarkerArray>("obstacles", 10);
    tf_ = nh.advertise<tf2_msgs::TFMessage>("/tf", 10);
    goal_ = nh.advertise<geometry_msgs::PoseStamped>("goal", 1, true);
    result_ = nh.advertise<std_msgs::String>("sim_result", 1, true);
    if (lockstep_) clock_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    command_sub_ = nh.subscribe("cmd_vel", 10, &SimulatorNode::OnCommand, this, hints);
    status_sub_ = nh.subscribe("status", 10, &SimulatorNode::OnStatus, this, hints);
    if (un::Param<bool>(p, "publish_goal", true)) {
      goal_.publish(un::ToMessage(sim_.Goal(frames_, 0.0), Stamp()));
    }
    const double period = lockstep_ ? 0.05 : dt_ / real_time_factor;
    timer_ = nh.createWallTimer(ros::WallDuration(period), &SimulatorNode::OnTimer, this);
    ROS_INFO_STREAM("uavnav_sim_node: '"
                    << sim_.env().scenario().name() << "' seed " << seed_
                    << (lockstep_ ? ", lockstep (one physics step per command)" : ", free-running")
                    << "; flying at the first command of the navigation node");
  }

 private:
  // The stamp of the next published state: lockstep ticks of dt from start_time, else now.
  ros::Time Stamp() const {
    return lockstep_ ? base_stamp_ + ros::Duration(tick_ * dt_) : ros::Time::now();
  }

  void OnCommand(const geometry_msgs::TwistStamped::ConstPtr& m) {
    command_stamp_ = m->header.stamp;
    command_ = Eigen::Vector3d(m->twist.linear.x, m->twist.linear.y, m->twist.linear.z);
    command_received_ = ros::WallTime::now();
    has_command_ = true;
    if (lockstep_) TryLockstep();
  }

  void OnStatus(const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    status_stamp_ = m->header.stamp;
    const std::string mode = un::StatusValue(*m, "mode");
    flying_ = mode == un::ToString(un::NavigationMode::kPolicy) ||
              mode == un::ToString(un::NavigationMode::kEmergency);
    emergency_ = un::StatusValue(*m, "limits") == "emergency";
    has_status_ = true;
    if (lockstep_) TryLockstep();
  }

  static bool Same(const ros::Time& a, const ros::Time& b) {
    return std::abs((a - b).toSec()) < 1e-6;
  }

  // Lockstep: one physics step once the command and the status of the published state are in.
  void TryLockstep() {
    if (done_ || !has_command_ || !has_status_ || !Same(command_stamp_, published_) ||
        !Same(status_stamp_, published_)) {
      return;
    }
    has_command_ = has_status_ = false;
    if (!started_ && !flying_) {
      // Not flying yet (e.g. no goal yet): the start state again, newly stamped, in 50 ms.
      next_publish_ = ros::WallTime::now() + ros::WallDuration(0.05);
      return;
    }
    Start();
    StepAndPublish(command_, emergency_);
  }

  void OnTimer(const ros::WallTimerEvent&) {
    if (done_) return;
    if (lockstep_) {
      // Before the first flying command, the start state again, newly stamped: 50 ms after a
      // reply that does not fly, 1 s after none (the navigation node is not there yet). Never
      // sooner: a new stamp while the first flying reply is on its way would shift the
      // navigation node's decision schedule against the simulator's steps.
      if (!started_) {
        // Both ways connected: a first reply sent before this node's subscriptions connect is
        // lost, and the navigation node would have started its mission on a state never flown.
        const bool heard = odometry_.getNumSubscribers() > 0 && obstacles_.getNumSubscribers() > 0 &&
                           command_sub_.getNumPublishers() > 0 && status_sub_.getNumPublishers() > 0;
        if (heard && ros::WallTime::now() >= next_publish_) PublishState();
      } else if ((ros::WallTime::now() - published_wall_).toSec() > 5.0) {
        ROS_WARN_THROTTLE(5.0, "uavnav_sim_node: no command for the state at %.3f s",
                          published_.toSec());
      }
      return;
    }
    if (!started_) {
      if (!(has_status_ && flying_)) {
        PublishState();
        return;
      }
      Start();
    }
    const bool fresh =
        has_command_ && (ros::WallTime::now() - command_received_).toSec() <= command_timeout_s_;
    if (!fresh && !holding_)
      ROS_WARN("uavnav_sim_node: no command for %.2f s: holding", command_timeout_s_);
    holding_ = !fresh;
    StepAndPublish(fresh ? command_ : Eigen::Vector3d::Zero().eval(), fresh && emergency_);
  }

  void Start() {
    if (started_) return;
    started_ = true;
    ROS_INFO("uavnav_sim_node: the navigation node flies: episode started");
  }

  void StepAndPublish(const Eigen::Vector3d& command, bool emergency) {
    if (!command.allFinite()) {
      ROS_WARN_THROTTLE(1.0, "uavnav_sim_node: refused a non-finite command: holding");
      sim_.Step(Eigen::Vector3d::Zero(), false);
    } else {
      sim_.Step(command, thrust_reinforcement_ && emergency);
    }
    PublishState();
    if (!sim_.running()) Finish();
  }

  void PublishState() {
    const ros::Time stamp = Stamp();
    ++tick_;
    published_ = stamp;
    published_wall_ = ros::WallTime::now();
    next_publish_ = published_wall_ + ros::WallDuration(1.0);
    if (lockstep_) {
      rosgraph_msgs::Clock clock;
      clock.clock = stamp;
      clock_.publish(clock);
    }
    const double t = sim_.time_s();
    if (!obstacle_silence_.Covers(t)) {
      obstacles_.publish(un::ToMessage(sim_.Obstacles(frames_, stamp.toSec()), stamp));
    }
    if (!odometry_silence_.Covers(t)) {
      odometry_.publish(un::ToMessage(sim_.Odometry(frames_, stamp.toSec()), stamp));
    }
    tf2_msgs::TFMessage tf;
    geometry_msgs::TransformStamped transform;
    transform.header.stamp = stamp;
    transform.header.frame_id = frames_.map;
    transform.child_frame_id = frames_.base;
    const Eigen::Vector3d& p = sim_.env().position();
    transform.transform.translation.x = p.x();
    transform.transform.translation.y = p.y();
    transform.transform.translation.z = p.z();
    transform.transform.rotation.w = 1.0;
    tf.transforms.push_back(transform);
    tf_.publish(tf);
  }

  void Finish() {
    done_ = true;
    const hybrid::EpisodeInfo& info = sim_.info();
    nlohmann::ordered_json result;
    result["scenario"] = sim_.env().scenario().name();
    result["seed"] = seed_;
    result["outcome"] = hybrid::ToString(info.outcome);
    result["physics_steps"] = info.steps;
    result["time_s"] = info.time_s;
    result["min_clearance_m"] = std::isfinite(info.min_clearance_m)
                                    ? nlohmann::json(info.min_clearance_m)
                                    : nlohmann::json();
    result["safety_violated"] = info.safety_violated;
    result["path_length_m"] = info.path_length_m;
    result["final_goal_distance_m"] = info.final_goal_distance_m;
    const Eigen::Vector3d& p = sim_.env().position();
    result["final_position"] = {p.x(), p.y(), p.z()};
    const std::string text = result.dump();
    ROS_INFO_STREAM("uavnav_sim_node: episode ended: " << text);
    std_msgs::String message;
    message.data = text;
    result_.publish(message);
    if (!result_file_.empty()) uavnav::core::WriteFileAtomically(result_file_, text + "\n");
    if (exit_on_end_) ros::shutdown();
  }

  uint64_t seed_;
  un::SimulationCore sim_;
  un::FrameNames frames_;
  bool lockstep_ = false;
  double command_timeout_s_ = 0.5;
  bool thrust_reinforcement_ = true;
  bool exit_on_end_ = false;
  std::string result_file_;
  Silence odometry_silence_, obstacle_silence_;
  double dt_ = 0.1;
  ros::Time base_stamp_;
  long tick_ = 0;
  ros::Time published_;
  ros::WallTime published_wall_, next_publish_;
  ros::Publisher odometry_, obstacles_, tf_, goal_, result_, clock_;
  ros::Subscriber command_sub_, status_sub_;
  ros::WallTimer timer_;
  Eigen::Vector3d command_ = Eigen::Vector3d::Zero();
  ros::Time command_stamp_, status_stamp_;
  ros::WallTime command_received_;
  bool has_command_ = false, has_status_ = false, flying_ = false, emergency_ = false;
  bool started_ = false, holding_ = false, done_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "uavnav_sim_node");
  ros::NodeHandle nh;
  ros::NodeHandle p("~");
  try {
    auto scenario = std::make_shared<const uavnav::geometry::Scenario>(
        uavnav::geometry::Scenario::LoadFile(un::RequiredParam(p, "scenario")));
    SimulatorNode node(nh, p, scenario);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("uavnav_sim_node: %s", e.what());
    return 2;
  }
  return 0;
}
