<launch>
  <!-- The self-supervised event detectors (badgr_drivers), one nodelet manager:
       `roslaunch badgr detectors.launch detector:=imu robot:=jackal`.
       Publishes events/collision (badgr_msgs/Collision) and events/bumpiness (badgr_msgs/Bumpiness).
       Forwards every argument to badgr_drivers/launch/detectors.launch (see src/badgr_drivers/README.md). -->
  <arg name="detector" default="lidar" doc="collision detector: lidar (urban) | imu (off-road) | both; bumpiness always runs"/>
  <arg name="robot" default="sim" doc="robot profile: sim | jackal | generic (badgr_drivers/config/robots/NAME.yaml) or the path of a profile YAML"/>
  <arg name="manager" default="" doc="join this existing nodelet manager; empty: start detector_manager"/>
  <arg name="config" default="$(find badgr_drivers)/config/detectors.yaml" doc="detector thresholds (YAML)"/>
  <arg name="override" default="" doc="optional YAML loaded last"/>
  <arg name="scan_topic" default="" doc="LaserScan input; empty: the profile's topics/scan"/>
  <arg name="imu_topic" default="" doc="Imu input; empty: the profile's topics/imu"/>
  <arg name="odom_topic" default="" doc="Odometry input; empty: the profile's topics/odometry"/>
  <arg name="cmd_topic" default="" doc="executed Twist input; empty: the profile's topics/cmd_executed"/>
  <arg name="imu_mounting_rpy" default="" doc="IMU roll, pitch, yaw in base_link '[r, p, y]' [rad]; empty: the profile's"/>
  <arg name="imu_accel_units" default="" doc="mps2 | g; empty: the profile's"/>
  <arg name="use_sim_time" default="false" doc="set /use_sim_time (bag replay; the simulator sets it itself)"/>

  <param if="$(arg use_sim_time)" name="/use_sim_time" value="true"/>
  <include file="$(find badgr_drivers)/launch/detectors.launch">
    <arg name="detector" value="$(arg detector)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="override" value="$(arg override)"/>
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="imu_topic" value="$(arg imu_topic)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
    <arg name="cmd_topic" value="$(arg cmd_topic)"/>
    <arg name="imu_mounting_rpy" value="$(arg imu_mounting_rpy)"/>
    <arg name="imu_accel_units" value="$(arg imu_accel_units)"/>
  </include>
</launch>
