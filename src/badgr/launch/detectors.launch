<launch>
  <!-- The self-supervised event detectors (badgr_drivers), one nodelet manager:
       `roslaunch badgr detectors.launch detector:=imu robot:=jackal`.
       Publishes events/collision (badgr_msgs/Collision) and events/bumpiness (badgr_msgs/Bumpiness).
       Forwards every argument to badgr_drivers/launch/detectors.launch (see src/badgr_drivers/README.md). -->
  <arg name="detector" default="lidar" doc="collision detector: lidar (urban) | imu (off-road) | both; bumpiness always runs"/>
  <arg name="robot" default="sim" doc="sim | jackal: input topic names (jackal: front/scan, jackal_velocity_controller/cmd_vel)"/>
  <arg name="manager" default="" doc="join this existing nodelet manager; empty: start detector_manager"/>
  <arg name="config" default="$(find badgr_drivers)/config/detectors.yaml" doc="detector parameters (YAML)"/>
  <arg name="override" default="" doc="optional YAML loaded after config"/>
  <arg name="use_sim_time" default="false" doc="set /use_sim_time (bag replay; the simulator sets it itself)"/>

  <param if="$(arg use_sim_time)" name="/use_sim_time" value="true"/>
  <include file="$(find badgr_drivers)/launch/detectors.launch">
    <arg name="detector" value="$(arg detector)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="override" value="$(arg override)"/>
  </include>
</launch>
