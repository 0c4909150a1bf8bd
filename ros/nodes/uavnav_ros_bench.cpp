// uavnav_ros_bench: the navigation node's decision latency, message in -> command out, from a
// process of its own (over TCP to a running uavnav_node). The measuring itself is
// uavnav::ros::LatencyBench (latency_bench.h), which the nodelet uavnav/LatencyBenchNodelet runs
// beside the navigation nodelet. A benchmark, not a test: docs/ros.md has the figures.
#include <ros/ros.h>

#include <exception>
#include <iostream>

#include "latency_bench.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "uavnav_ros_bench");
  ros::NodeHandle nh;
  ros::NodeHandle p("~");
  try {
    uavnav::ros::LatencyBench bench(nh, p, /*shut_down_when_done=*/true);
    ros::spin();
  } catch (const std::exception& e) {
    std::cerr << "uavnav_ros_bench: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
