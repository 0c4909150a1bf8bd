<!-- The uavnav nodelets (docs/ros.md). The library is <build>/ros/uavnav/lib/libuavnav_nodelets.so,
     found through this package's folder on ROS_PACKAGE_PATH. -->
<library path="lib/libuavnav_nodelets">
  <class name="uavnav/NavigationNodelet" type="uavnav::ros::NavigationNodelet"
         base_class_type="nodelet::Nodelet">
    <description>uavnav_node as a nodelet: the same parameters, topics, watchdog and refusals; zero-copy with the nodelets of its manager</description>
  </class>
  <class name="uavnav/LatencyBenchNodelet" type="uavnav::ros::LatencyBenchNodelet"
         base_class_type="nodelet::Nodelet">
    <description>uavnav_ros_bench's measuring side as a nodelet: the navigation nodelet's round trip without TCP (scripts/bench_ros --nodelet)</description>
  </class>
</library>
