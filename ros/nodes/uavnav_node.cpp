// uavnav_node: the flight stack (observation → controller → safety supervisor) over ROS 1, in a
// process of its own. Topics, messages, parameters and frames: docs/ros.md. The node's body is
// uavnav::ros::NavigationNode (navigation_node.h), which the nodelet uavnav/NavigationNodelet
// runs as well; the decisions are NavigationCore's (ROS-free).
#include <ros/ros.h>

#include <exception>

#include "navigation_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "uavnav_node");
  ros::NodeHandle nh;
  ros::NodeHandle p("~");
  try {
    uavnav::ros::NavigationNode node(nh, p, "uavnav_node");
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("uavnav_node: %s", e.what());
    return 2;
  }
  return 0;
}
