<?xml version="1.0"?>
<!-- The uavnav ROS 1 package as roslaunch sees it: the build copies this file into
     <build>/ros/uavnav next to the executables (bin/), launch/ and rviz/; put <build>/ros on
     ROS_PACKAGE_PATH (lib/ holds the nodelets). No catkin: CMake builds the nodes against Debian's ROS packages. -->
<package format="2">
  <name>uavnav</name>
  <version>0.1.0</version>
  <description>uavnav's flight stack over ROS 1: uavnav_node (navigation; also the nodelet uavnav/NavigationNodelet), uavnav_sim_node (the project's world and vehicle)</description>
  <maintainer email="uavnav@example.org">uavnav</maintainer>
  <license>unspecified (see the uavnav repository)</license>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>nav_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>std_msgs</depend>
  <depend>nodelet</depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
