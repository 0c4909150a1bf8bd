// The latency benchmark's measuring side (latency_bench.h).
#include "latency_bench.h"

#include <nav_msgs/Odometry.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <boost/make_shared.hpp>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "message_conversion.h"
#include "node_params.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/ros/flight_map.h"

namespace uavnav::ros {

namespace {

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t k =
      std::min(v.size() - 1, static_cast<size_t>(std::floor(q * (v.size() - 1) + 0.5)));
  return v[k];
}

nlohmann::ordered_json Summary(const std::vector<double>& v) {
  return {{"median", Percentile(v, 0.5)},
          {"p90", Percentile(v, 0.9)},
          {"p99", Percentile(v, 0.99)},
          {"max", Percentile(v, 1.0)}};
}

}  // namespace

LatencyBench::LatencyBench(::ros::NodeHandle& nh, const ::ros::NodeHandle& p,
                           bool shut_down_when_done)
    : shut_down_when_done_(shut_down_when_done) {
  const auto map = LoadFlightMap(RequiredParam(p, "scenario"), SeedParam(p, "scenario_seed"));
  start_ = map->start();
  goal_ = map->goal();
  tracks_ = Param<int>(p, "tracks", 50);
  rate_ = Param<double>(p, "rate", 20.0);
  duration_s_ = Param<double>(p, "duration", 20.0);
  warmup_s_ = Param<double>(p, "warmup", 2.0);
  result_file_ = Param<std::string>(p, "result_file", "");
  closest_m_ = Param<double>(p, "closest", 3.4);
  if (!(rate_ > 0)) throw core::ConfigError("rosparam", "~rate", "must be > 0");
  const ::ros::TransportHints hints = ::ros::TransportHints().tcpNoDelay();
  odometry_ = nh.advertise<nav_msgs::Odometry>("odom", 10);
  obstacles_ = nh.advertise<visualization_msgs::MarkerArray>("obstacles", 10);
  goal_pub_ = nh.advertise<geometry_msgs::PoseStamped>("goal", 1, true);
  command_ = nh.subscribe("cmd_vel", 100, &LatencyBench::OnCommand, this, hints);
  status_ = nh.subscribe("status", 100, &LatencyBench::OnStatus, this, hints);
  GoalInput goal;
  goal.frame_id = "map";
  goal.position = goal_;
  goal_pub_.publish(
      boost::make_shared<geometry_msgs::PoseStamped>(ToMessage(goal, ::ros::Time::now())));
  begin_ = ::ros::WallTime::now();
  timer_ = nh.createWallTimer(::ros::WallDuration(1.0 / rate_), &LatencyBench::OnTick, this);
}

void LatencyBench::OnTick(const ::ros::WallTimerEvent&) {
  const double t = (::ros::WallTime::now() - begin_).toSec();
  if (t > warmup_s_ + duration_s_) return Finish();
  const ::ros::Time stamp = ::ros::Time::now();
  // The UAV flies the start-goal line at 1.5 m/s (open loop: only the latency is measured).
  const Eigen::Vector3d direction = (goal_ - start_).normalized();
  const double along = std::fmod(1.5 * t, std::max(1.0, (goal_ - start_).norm() - 2.0));
  const Eigen::Vector3d p = start_ + along * direction;
  ObstacleSnapshot snapshot;
  snapshot.receipt_s = stamp.toSec();
  ObstacleMarker open;
  open.stamp_s = stamp.toSec();
  open.frame_id = "map";
  open.action = kMarkerDeleteAll;
  snapshot.markers.push_back(open);
  for (int i = 0; i < tracks_; ++i) {
    // Spheres (r = 1 m) circling the UAV at `closest` to `closest` + 10 m from its centre.
    const double r = closest_m_ + 10.0 * (i % 7) / 7.0;
    const double w = 0.1 + 0.02 * (i % 5);
    const double a = 2.0 * M_PI * i / tracks_ + w * t;
    ObstacleMarker m;
    m.stamp_s = stamp.toSec();
    m.frame_id = "map";
    m.ns = "bench";
    m.id = i;
    m.type = kMarkerSphere;
    m.scale = Eigen::Vector3d::Constant(2.0);
    m.position = p + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 1.5 * std::sin(0.5 * a));
    m.has_velocity = true;
    m.velocity =
        Eigen::Vector3d(-r * w * std::sin(a), r * w * std::cos(a), 0.75 * w * std::cos(0.5 * a)) +
        1.5 * direction;
    snapshot.markers.push_back(m);
  }
  OdometryInput odometry;
  odometry.frame_id = "map";
  odometry.child_frame_id = "base_link";
  odometry.position = p;
  odometry.linear_velocity = 1.5 * direction;
  obstacles_.publish(
      boost::make_shared<visualization_msgs::MarkerArray>(ToMessage(snapshot, stamp)));
  // Built before the clock starts: the round trip is publish → the command's callback.
  const auto message = boost::make_shared<nav_msgs::Odometry>(ToMessage(odometry, stamp));
  if (t > warmup_s_) measured_.insert(stamp.toNSec());
  sent_[stamp.toNSec()] = Clock::now();
  odometry_.publish(message);
}

void LatencyBench::OnCommand(const geometry_msgs::TwistStamped::ConstPtr& m) {
  const Clock::time_point received = Clock::now();
  const auto found = sent_.find(m->header.stamp.toNSec());
  if (found == sent_.end()) return;
  if (measured_.count(found->first)) {
    latency_us_.push_back(
        std::chrono::duration<double, std::micro>(received - found->second).count());
  }
  sent_.erase(found);
}

void LatencyBench::OnStatus(const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
  if (!measured_.count(m->header.stamp.toNSec())) return;
  ++modes_[StatusValue(*m, "mode")];
  decide_us_.push_back(std::stod(StatusValue(*m, "decide_us")));
  input_age_us_.push_back(std::stod(StatusValue(*m, "input_age_us")));
  in_node_us_.push_back(std::stod(StatusValue(*m, "in_node_us")));
}

void LatencyBench::Finish() {
  if (finished_) return;
  finished_ = true;
  timer_.stop();
  nlohmann::ordered_json r;
  r["tracks"] = tracks_;
  r["rate_hz"] = rate_;
  r["odometry_sent"] = measured_.size();
  r["commands_received"] = latency_us_.size();
  r["achieved_rate_hz"] = latency_us_.size() / duration_s_;
  r["round_trip_us"] = Summary(latency_us_);
  r["node_decide_us"] = Summary(decide_us_);
  r["node_in_to_out_us"] = Summary(in_node_us_);
  r["odometry_to_node_us"] = Summary(input_age_us_);
  r["closest_center_m"] = closest_m_;
  r["modes"] = modes_;
  std::cout << r.dump(2) << std::endl;
  if (!result_file_.empty()) core::WriteFileAtomically(result_file_, r.dump(2) + "\n");
  if (shut_down_when_done_) ::ros::shutdown();
}

}  // namespace uavnav::ros
