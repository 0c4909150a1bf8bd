<!-- The loop in one command (docs/ros.md): uavnav_sim_node (the project's world and vehicle),
     uavnav_node (the flight stack) and rviz.
       ROS_PACKAGE_PATH=<build>/ros roslaunch uavnav uavnav_sim.launch [seed:=1000003] [rviz:=false]
     Paths default to the source tree this build was configured from. -->
<launch>
  <arg name="scenario" default="@PROJECT_SOURCE_DIR@/configs/scenarios/missions_test.yaml"/>
  <arg name="seed" default="1000000"/>
  <arg name="checkpoint" default="@PROJECT_SOURCE_DIR@/models/navigator_sac.ckpt"/>
  <arg name="env_config" default="@PROJECT_SOURCE_DIR@/configs/env/navigator.yaml"/>
  <arg name="supervisor" default="true"/>
  <arg name="supervisor_config" default=""/>
  <arg name="disturbances" default=""/>
  <!-- lockstep: one physics step per command on simulated time (/clock); else real time. -->
  <arg name="lockstep" default="false"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="exit_on_end" default="false"/>
  <arg name="result_file" default=""/>
  <arg name="goal_topic" default="goal"/>
  <!-- > 0: goals fly at this altitude (rviz's 2D goal tool sends z = 0) -->
  <arg name="goal_altitude" default="0"/>
  <arg name="rviz" default="true"/>

  <param name="/use_sim_time" value="$(arg lockstep)"/>

  <node pkg="uavnav" type="uavnav_sim_node" name="uavnav_sim" output="screen" required="$(arg exit_on_end)">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="checkpoint" value="$(arg checkpoint)"/>
    <param name="env_config" value="$(arg env_config)"/>
    <param name="disturbances" value="$(arg disturbances)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="exit_on_end" value="$(arg exit_on_end)"/>
    <param name="result_file" value="$(arg result_file)"/>
  </node>

  <node pkg="uavnav" type="uavnav_node" name="uavnav_node" output="screen">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="scenario_seed" value="$(arg seed)"/>
    <param name="checkpoint" value="$(arg checkpoint)"/>
    <param name="env_config" value="$(arg env_config)"/>
    <param name="supervisor" value="$(arg supervisor)"/>
    <param name="supervisor_config" value="$(arg supervisor_config)"/>
    <param name="synchronous" value="$(arg lockstep)"/>
    <param name="goal_altitude" value="$(arg goal_altitude)"/>
    <remap from="goal" to="$(arg goal_topic)"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find uavnav)/rviz/uavnav.rviz"/>
</launch>
