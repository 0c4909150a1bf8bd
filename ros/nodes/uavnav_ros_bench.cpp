// uavnav_ros_bench: the navigation node's decision latency, message in -> command out. Publishes
// a moving odometry and `~tracks` moving spheres around it at `~rate` Hz to a running uavnav_node
// and times each cmd_vel of the odometry's stamp (round trip through ROS, and the node's own
// decide_us from `status`). A benchmark, not a test: docs/ros.md has the figures.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TwistStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "message_conversion.h"
#include "node_params.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/ros/flight_map.h"

namespace {

namespace un = uavnav::ros;
using Clock = std::chrono::steady_clock;

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t k =
      std::min(v.size() - 1, static_cast<size_t>(std::floor(q * (v.size() - 1) + 0.5)));
  return v[k];
}

class Bench {
 public:
  Bench(ros::NodeHandle& nh, const ros::NodeHandle& p) {
    const auto map =
        un::LoadFlightMap(un::RequiredParam(p, "scenario"), un::SeedParam(p, "scenario_seed"));
    start_ = map->start();
    goal_ = map->goal();
    tracks_ = un::Param<int>(p, "tracks", 50);
    rate_ = un::Param<double>(p, "rate", 20.0);
    duration_s_ = un::Param<double>(p, "duration", 20.0);
    warmup_s_ = un::Param<double>(p, "warmup", 2.0);
    result_file_ = un::Param<std::string>(p, "result_file", "");
    closest_m_ = un::Param<double>(p, "closest", 3.4);
    const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    odometry_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
    obstacles_ = nh.advertise<visualization_msgs::MarkerArray>("obstacles", 10);
    goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("goal", 1, true);
    command_ = nh.subscribe("cmd_vel", 100, &Bench::OnCommand, this, hints);
    status_ = nh.subscribe("status", 100, &Bench::OnStatus, this, hints);
    un::GoalInput goal;
    goal.frame_id = "map";
    goal.position = goal_;
    goal_pub_.publish(un::ToMessage(goal, ros::Time::now()));
    begin_ = ros::WallTime::now();
    timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate_), &Bench::OnTick, this);
  }

 private:
  void OnTick(const ros::WallTimerEvent&) {
    const double t = (ros::WallTime::now() - begin_).toSec();
    if (t > warmup_s_ + duration_s_) return Finish();
    const ros::Time stamp = ros::Time::now();
    // The UAV flies the start-goal line at 1.5 m/s (open loop: only the latency is measured).
    const Eigen::Vector3d direction = (goal_ - start_).normalized();
    const double along = std::fmod(1.5 * t, std::max(1.0, (goal_ - start_).norm() - 2.0));
    const Eigen::Vector3d p = start_ + along * direction;
    un::ObstacleSnapshot snapshot;
    snapshot.receipt_s = stamp.toSec();
    un::ObstacleMarker open;
    open.stamp_s = stamp.toSec();
    open.frame_id = "map";
    open.action = un::kMarkerDeleteAll;
    snapshot.markers.push_back(open);
    for (int i = 0; i < tracks_; ++i) {
      // Spheres (r = 1 m) circling the UAV at `closest` to `closest` + 10 m from its centre.
      const double r = closest_m_ + 10.0 * (i % 7) / 7.0;
      const double w = 0.1 + 0.02 * (i % 5);
      const double a = 2.0 * M_PI * i / tracks_ + w * t;
      un::ObstacleMarker m;
      m.stamp_s = stamp.toSec();
      m.frame_id = "map";
      m.ns = "bench";
      m.id = i;
      m.type = un::kMarkerSphere;
      m.scale = Eigen::Vector3d::Constant(2.0);
      m.position = p + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 1.5 * std::sin(0.5 * a));
      m.has_velocity = true;
      m.velocity =
          Eigen::Vector3d(-r * w * std::sin(a), r * w * std::cos(a), 0.75 * w * std::cos(0.5 * a)) +
          1.5 * direction;
      snapshot.markers.push_back(m);
    }
    un::OdometryInput odometry;
    odometry.frame_id = "map";
    odometry.child_frame_id = "base_link";
    odometry.position = p;
    odometry.linear_velocity = 1.5 * direction;
    obstacles_.publish(un::ToMessage(snapshot, stamp));
    sent_[stamp.toNSec()] = Clock::now();
    odometry_.publish(un::ToMessage(odometry, stamp));
    ++published_;
    if (t > warmup_s_) measured_.insert(stamp.toNSec());
  }

  void OnCommand(const geometry_msgs::TwistStamped::ConstPtr& m) {
    const auto found = sent_.find(m->header.stamp.toNSec());
    if (found == sent_.end()) return;
    if (measured_.count(found->first)) {
      latency_us_.push_back(
          std::chrono::duration<double, std::micro>(Clock::now() - found->second).count());
    }
    sent_.erase(found);
  }

  void OnStatus(const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
    if (!measured_.count(m->header.stamp.toNSec())) return;
    const std::string mode = un::StatusValue(*m, "mode");
    ++modes_[mode];
    decide_us_.push_back(std::stod(un::StatusValue(*m, "decide_us")));
    input_age_us_.push_back(std::stod(un::StatusValue(*m, "input_age_us")));
  }

  void Finish() {
    nlohmann::ordered_json r;
    r["tracks"] = tracks_;
    r["rate_hz"] = rate_;
    r["odometry_sent"] = measured_.size();
    r["commands_received"] = latency_us_.size();
    r["achieved_rate_hz"] = latency_us_.size() / duration_s_;
    r["round_trip_us"] = {{"median", Percentile(latency_us_, 0.5)},
                          {"p90", Percentile(latency_us_, 0.9)},
                          {"p99", Percentile(latency_us_, 0.99)},
                          {"max", Percentile(latency_us_, 1.0)}};
    r["node_decide_us"] = {{"median", Percentile(decide_us_, 0.5)},
                           {"p90", Percentile(decide_us_, 0.9)},
                           {"p99", Percentile(decide_us_, 0.99)},
                           {"max", Percentile(decide_us_, 1.0)}};
    r["odometry_to_node_us"] = {{"median", Percentile(input_age_us_, 0.5)},
                                {"p90", Percentile(input_age_us_, 0.9)},
                                {"p99", Percentile(input_age_us_, 0.99)},
                                {"max", Percentile(input_age_us_, 1.0)}};
    r["closest_center_m"] = closest_m_;
    r["modes"] = modes_;
    std::cout << r.dump(2) << std::endl;
    if (!result_file_.empty()) uavnav::core::WriteFileAtomically(result_file_, r.dump(2) + "\n");
    ros::shutdown();
  }

  Eigen::Vector3d start_, goal_;
  int tracks_ = 50;
  double rate_ = 20.0, duration_s_ = 20.0, warmup_s_ = 2.0, closest_m_ = 3.4;
  std::string result_file_;
  ros::Publisher odometry_, obstacles_, goal_pub_;
  ros::Subscriber command_, status_;
  ros::WallTimer timer_;
  ros::WallTime begin_;
  std::map<uint64_t, Clock::time_point> sent_;
  std::set<uint64_t> measured_;
  std::vector<double> latency_us_, decide_us_, input_age_us_;
  std::map<std::string, int> modes_;
  long published_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "uavnav_ros_bench");
  ros::NodeHandle nh;
  ros::NodeHandle p("~");
  try {
    Bench bench(nh, p);
    ros::spin();
  } catch (const std::exception& e) {
    std::cerr << "uavnav_ros_bench: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
