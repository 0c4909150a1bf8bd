// uavnav_bag_to_recording: a rosbag of a flight (odometry, obstacles, the node's status, the goal,
// the simulator's result) as a recording that `uavnav view` opens (docs/ros.md, docs/viewer.md).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "message_conversion.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/ros/flight_log.h"
#include "uavnav/ros/flight_map.h"

namespace {

namespace un = uavnav::ros;
namespace hybrid = uavnav::hybrid;

struct Options {
  std::string bag, scenario, env, checkpoint, out, method = "ros/uavnav_node";
  std::string odom = "/odom", obstacles = "/obstacles", status = "/status", goal = "/goal",
              result = "/sim_result", map_frame = "map", base_frame = "base_link";
  int64_t scenario_seed = -1, seed = 0;
};

un::FlightLog ReadBag(const Options& o) {
  rosbag::Bag bag(o.bag, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery({o.odom, o.obstacles, o.status, o.goal, o.result}));
  un::FlightLog log;
  for (const rosbag::MessageInstance& m : view) {
    const std::string& topic = m.getTopic();
    if (topic == o.odom) {
      if (auto odometry = m.instantiate<nav_msgs::Odometry>())
        log.odometry.push_back(un::FromMessage(*odometry));
    } else if (topic == o.obstacles) {
      if (auto array = m.instantiate<visualization_msgs::MarkerArray>()) {
        log.obstacles.push_back(un::FromMessage(*array, m.getTime().toSec()));
      }
    } else if (topic == o.status) {
      if (auto status = m.instantiate<diagnostic_msgs::DiagnosticArray>()) {
        un::StatusSample s;
        s.stamp_s = status->header.stamp.toSec();
        s.trigger =
            hybrid::TriggerNames().Parse(un::StatusValue(*status, "trigger"), "status trigger");
        const std::string mode = un::StatusValue(*status, "mode");
        s.flying = mode == un::ToString(un::NavigationMode::kPolicy) ||
                   mode == un::ToString(un::NavigationMode::kEmergency);
        const std::string maneuver = un::StatusValue(*status, "maneuver");
        if (s.trigger != hybrid::Trigger::kNone)
          s.maneuver = hybrid::ManeuverNames().Parse(maneuver, "status maneuver");
        log.status.push_back(s);
      }
    } else if (topic == o.goal) {
      if (auto goal = m.instantiate<geometry_msgs::PoseStamped>())
        log.goal = un::FromMessage(*goal).position;
    } else if (topic == o.result) {
      if (auto text = m.instantiate<std_msgs::String>()) {
        const nlohmann::json result = nlohmann::json::parse(text->data, nullptr, false);
        if (result.is_object() && result.contains("outcome")) {
          log.outcome = hybrid::OutcomeNames().Parse(result["outcome"].get<std::string>(),
                                                     "sim_result outcome");
        }
      }
    }
  }
  return log;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"A rosbag of a uavnav flight as a recording for `uavnav view` (docs/ros.md)"};
  Options o;
  app.add_option("bag", o.bag,
                 "The bag (rosbag record of odom, obstacles, status, goal, sim_result)")
      ->required();
  app.add_option("--scenario", o.scenario,
                 "The scenario file the navigation node flew (its ~scenario)")
      ->required();
  app.add_option("--scenario-seed", o.scenario_seed,
                 "A generator's layout seed (the node's ~scenario_seed)");
  app.add_option("--env", o.env,
                 "The env config (the node's ~env_config; default: the built-in hybrid env)");
  app.add_option("--checkpoint", o.checkpoint, "The policy flown (its env settings are applied)");
  app.add_option("--seed", o.seed, "The episode seed to record");
  app.add_option("--method", o.method, "The method name in the recording")->capture_default_str();
  app.add_option("--odom", o.odom, "Odometry topic")->capture_default_str();
  app.add_option("--obstacles", o.obstacles, "Obstacle topic")->capture_default_str();
  app.add_option("--status", o.status, "The node's status topic")->capture_default_str();
  app.add_option("--goal", o.goal, "Goal topic")->capture_default_str();
  app.add_option("--result", o.result, "The simulator's result topic")->capture_default_str();
  app.add_option("--map-frame", o.map_frame, "The map frame")->capture_default_str();
  app.add_option("--base-frame", o.base_frame, "The base frame")->capture_default_str();
  app.add_option("--out", o.out, "The recording to write (JSON)")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    std::optional<uint64_t> layout_seed;
    if (o.scenario_seed >= 0) layout_seed = static_cast<uint64_t>(o.scenario_seed);
    const auto map = un::LoadFlightMap(o.scenario, layout_seed);
    hybrid::EnvConfig env =
        o.env.empty() ? hybrid::BuiltInHybridEnvConfig() : hybrid::LoadEnvConfig(o.env);
    if (!o.checkpoint.empty()) hybrid::MakeController("", o.checkpoint, map, &env);
    un::FrameNames frames;
    frames.map = o.map_frame;
    frames.base = o.base_frame;
    const un::FlightLog log = ReadBag(o);
    const uavnav::experiments::Recording recording =
        un::FlightLogToRecording(log, map, env, frames, o.method, static_cast<uint64_t>(o.seed));
    uavnav::experiments::SaveRecording(recording, o.out);
    std::cerr << "uavnav_bag_to_recording: " << log.odometry.size() << " steps, "
              << hybrid::ToString(recording.episodes[0].outcome) << " -> " << o.out << "\n";
  } catch (const std::exception& e) {
    std::cerr << "uavnav_bag_to_recording: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
