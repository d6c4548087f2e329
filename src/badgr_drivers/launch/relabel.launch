<launch>
  <!-- Relabel a recorded bag with fresh detectors (e.g. new thresholds, the IMU detector instead of the
       LIDAR one, another robot's IMU mounting), on sim time:
         roslaunch badgr_drivers relabel.launch bag:=/data/in.bag out:=/data/relabelled.bag detector:=imu
         rosrun badgr_drivers relabel bag:=... out:=...      (the same, with the relabel's exit status)
       The supervisor (badgr_drivers relabel_supervisor.py) checks the bag first (missing, empty, unindexed:
       an error), records every replayed topic except the old events/* (replayed as old_events/*, not
       recorded) plus the fresh events/collision and events/bumpiness, keeps the player paused until the
       recorder and the detectors are connected, warns when a detector's input is not in the bag or has no
       publisher, stops the recorder with SIGINT (the output bag is closed and indexed) and fails (status 1,
       errors printed) when playback fails or a detector refused to label or labelled nothing. roslaunch
       itself exits 0 when the supervisor ends: use `rosrun badgr_drivers relabel` for the status. -->
  <arg name="bag" default="" doc="input bag (absolute path, or relative to the working directory of roslaunch); required"/>
  <arg name="out" default="relabelled.bag" doc="output bag (absolute path, or relative to ROS_HOME)"/>
  <arg name="detector" default="lidar" doc="collision detector: lidar | imu | both"/>
  <arg name="robot" default="sim" doc="robot profile: sim | jackal | generic, or the path of a profile YAML (topics, geometry, IMU mounting)"/>
  <arg name="config" default="$(find badgr_drivers)/config/detectors.yaml" doc="detector thresholds (YAML)"/>
  <arg name="override" default="" doc="optional YAML loaded last (e.g. new thresholds)"/>
  <arg name="scan_topic" default="" doc="LaserScan topic in the bag; empty: the profile's topics/scan"/>
  <arg name="imu_topic" default="" doc="Imu topic in the bag (e.g. /imu/data_raw); empty: the profile's topics/imu"/>
  <arg name="odom_topic" default="" doc="Odometry topic in the bag; empty: the profile's topics/odometry"/>
  <arg name="cmd_topic" default="" doc="executed Twist topic in the bag; empty: the profile's topics/cmd_executed"/>
  <arg name="imu_mounting_rpy" default="" doc="IMU roll, pitch, yaw in base_link '[r, p, y]' [rad] (upside down: '[3.14159, 0, 0]'); empty: the profile's"/>
  <arg name="imu_accel_units" default="" doc="mps2 | g; empty: the profile's imu/accel_units"/>
  <arg name="rate" default="1.0" doc="playback rate factor (the detectors keep up far beyond 10x)"/>
  <arg name="compression" default="--lz4" doc="rosbag record compression flag: --lz4 | --bz2 | empty"/>
  <arg name="no_publisher_timeout" default="5.0" doc="wall seconds of playback after which a detector input without a publisher is warned about"/>
  <arg name="status_file" default="" doc="if set, the supervisor writes its exit status and errors here (rosrun badgr_drivers relabel uses it)"/>

  <param name="/use_sim_time" value="true"/>
  <include file="$(find badgr_drivers)/launch/detectors.launch">
    <arg name="detector" value="$(arg detector)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="override" value="$(arg override)"/>
    <arg name="scan_topic" value="$(arg scan_topic)"/>
    <arg name="imu_topic" value="$(arg imu_topic)"/>
    <arg name="odom_topic" value="$(arg odom_topic)"/>
    <arg name="cmd_topic" value="$(arg cmd_topic)"/>
    <arg name="imu_mounting_rpy" value="$(arg imu_mounting_rpy)"/>
    <arg name="imu_accel_units" value="$(arg imu_accel_units)"/>
  </include>
  <node pkg="badgr_drivers" type="relabel_supervisor.py" name="relabel" output="screen" required="true">
    <param name="bag" value="$(arg bag)"/>
    <param name="out" value="$(arg out)"/>
    <param name="compression" value="$(arg compression)"/>
    <param name="rate" value="$(arg rate)" type="double"/>
    <param name="no_publisher_timeout_s" value="$(arg no_publisher_timeout)" type="double"/>
    <param name="status_file" value="$(arg status_file)"/>
    <param name="detectors" value="$(eval ('/lidar_collision_detector ' if detector in ('lidar', 'both') else '') + ('/imu_collision_detector ' if detector in ('imu', 'both') else '') + '/bumpiness_labeller')"/>
  </node>
</launch>
