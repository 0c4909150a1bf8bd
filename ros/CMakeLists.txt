# The ROS 1 interface (DESIGN §13, docs/ros.md).
#
# uavnav::ros is its ROS-free part — message checks, the watchdog, the map of tracked
# obstacles, what the navigation node and the simulator node decide, bag-to-recording — built
# always, so that its tests (tests/ros/*_test.cpp) need no ROS. The nodes and tools (nodes/) are
# built when roscpp, rosbag, nodelet and the message headers of Debian's ROS 1 packages are found
# (scripts/setup installs them), into a ROS package folder <build>/ros/uavnav that roslaunch and
# the nodelet manager find with ROS_PACKAGE_PATH=<build>/ros.
find_package(yaml-cpp REQUIRED)
uavnav_module_sources(ROS_SOURCES)
uavnav_add_module(ros SOURCES ${ROS_SOURCES}
  PUBLIC_DEPS uavnav::hybrid uavnav::experiments
  PRIVATE_DEPS uavnav::core_yaml yaml-cpp)
if(NOT TARGET uavnav::ros)
  return()
endif()

# Debian's ROS runs Python scripts at configure time that import its own modules: they need
# Debian's python3, not one found first on PATH (pyenv's, on these machines). python/ sets the
# same when it is built; the sanitize preset does not build it.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian's python3 (ROS needs its modules)")
endif()
find_package(roscpp QUIET)
find_package(rosbag QUIET)
find_package(nodelet QUIET)
set(UAVNAV_ROS_HEADERS nav_msgs/Odometry.h nav_msgs/Path.h geometry_msgs/TwistStamped.h
    geometry_msgs/PoseStamped.h visualization_msgs/MarkerArray.h diagnostic_msgs/DiagnosticArray.h
    rosgraph_msgs/Clock.h tf2_msgs/TFMessage.h std_msgs/String.h)
set(UAVNAV_ROS_MISSING "")
if(NOT roscpp_FOUND)
  list(APPEND UAVNAV_ROS_MISSING roscpp)
endif()
if(NOT rosbag_FOUND)
  list(APPEND UAVNAV_ROS_MISSING rosbag)
endif()
if(NOT nodelet_FOUND)
  list(APPEND UAVNAV_ROS_MISSING nodelet)
endif()
foreach(header ${UAVNAV_ROS_HEADERS})
  string(MAKE_C_IDENTIFIER "UAVNAV_HAVE_${header}" var)
  find_path(${var} ${header} PATHS ${roscpp_INCLUDE_DIRS})
  if(NOT ${var})
    list(APPEND UAVNAV_ROS_MISSING ${header})
  endif()
endforeach()
if(UAVNAV_ROS_MISSING)
  message(STATUS "uavnav: ROS 1 nodes skipped (missing: ${UAVNAV_ROS_MISSING}; "
                 "scripts/setup installs ros-core-dev ros-base-dev libnodeletlib-dev libtf2-msgs-dev)")
  return()
endif()

# The package folder: package.xml, launch/ and rviz/ configured here, the executables built here.
set(UAVNAV_ROS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/ros/uavnav CACHE INTERNAL "")
configure_file(package.xml ${UAVNAV_ROS_PACKAGE_DIR}/package.xml COPYONLY)
configure_file(nodelet_plugins.xml ${UAVNAV_ROS_PACKAGE_DIR}/nodelet_plugins.xml COPYONLY)
configure_file(launch/uavnav_sim.launch ${UAVNAV_ROS_PACKAGE_DIR}/launch/uavnav_sim.launch @ONLY)
configure_file(rviz/uavnav.rviz ${UAVNAV_ROS_PACKAGE_DIR}/rviz/uavnav.rviz COPYONLY)

# PIC: linked into the nodelets' shared library as well as into the executables.
add_library(uavnav_ros_messages STATIC nodes/message_conversion.cpp)
target_include_directories(uavnav_ros_messages SYSTEM PUBLIC ${roscpp_INCLUDE_DIRS} ${rosbag_INCLUDE_DIRS})
target_link_libraries(uavnav_ros_messages PUBLIC uavnav::ros ${roscpp_LIBRARIES} PRIVATE uavnav_warnings)

# The bodies of the navigation node and of the latency bench's measuring side, each run both as
# an executable (its own process) and as a nodelet (uavnav_nodelets, in a nodelet manager).
add_library(uavnav_ros_nodes STATIC nodes/navigation_node.cpp nodes/latency_bench.cpp)
target_link_libraries(uavnav_ros_nodes PUBLIC uavnav_ros_messages PRIVATE uavnav_warnings)
set_target_properties(uavnav_ros_messages uavnav_ros_nodes PROPERTIES POSITION_INDEPENDENT_CODE ON)

foreach(tool uavnav_node uavnav_sim_node uavnav_bag_to_recording uavnav_ros_bench)
  add_executable(${tool} nodes/${tool}.cpp)
  target_link_libraries(${tool} PRIVATE uavnav_ros_messages uavnav_warnings)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${UAVNAV_ROS_PACKAGE_DIR}/bin)
endforeach()
target_link_libraries(uavnav_node PRIVATE uavnav_ros_nodes)
target_link_libraries(uavnav_ros_bench PRIVATE uavnav_ros_nodes)
find_package(CLI11 REQUIRED)
target_link_libraries(uavnav_bag_to_recording PRIVATE ${rosbag_LIBRARIES} CLI11::CLI11)

# The nodelets uavnav/NavigationNodelet and uavnav/LatencyBenchNodelet (nodelet_plugins.xml,
# exported by package.xml): <package>/lib/libuavnav_nodelets.so, which pluginlib finds through
# the package's folder on ROS_PACKAGE_PATH.
add_library(uavnav_nodelets MODULE nodes/navigation_nodelet.cpp nodes/latency_bench_nodelet.cpp)
target_include_directories(uavnav_nodelets SYSTEM PRIVATE ${nodelet_INCLUDE_DIRS})
target_link_libraries(uavnav_nodelets PRIVATE uavnav_ros_nodes ${nodelet_LIBRARIES} uavnav_warnings)
set_target_properties(uavnav_nodelets PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${UAVNAV_ROS_PACKAGE_DIR}/lib)
