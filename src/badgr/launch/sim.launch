<launch>
  <!-- The simulated Jackal, headless by default: `roslaunch badgr sim.launch world:=offroad seed:=3 rtf:=10`.
       Forwards every argument to badgr_sim/launch/sim.launch (see src/badgr_sim/README.md). -->
  <arg name="world" default="urban" doc="urban | offroad | offroad_dense | offroad_thick | offroad_forest | empty | wall | tall_grass | grass_concrete | thick_grass | paved_v, or a world YAML file"/>
  <arg name="seed" default="0" doc="default of world_seed and noise_seed"/>
  <arg name="world_seed" default="$(arg seed)" doc="seed of a generated world (urban, offroad, test worlds' noise)"/>
  <arg name="noise_seed" default="$(arg seed)" doc="seed of the sensor noise (IMU, GPS, compass, LIDAR, odometry)"/>
  <arg name="rtf" default="1.0" doc="cap on the real-time factor; 0 = as fast as possible"/>
  <arg name="start_x" default="" doc="start x in the world frame [m]; empty = the world's free start pose"/>
  <arg name="start_y" default="" doc="start y in the world frame [m]; empty = the world's start"/>
  <arg name="start_yaw" default="" doc="start yaw, ENU [rad]; empty = the world's start"/>
  <arg name="start_paused" default="false" doc="start paused (use sim/pause and sim/step)"/>
  <arg name="lockstep" default="false" doc="true: wait for a planner (lockstep true) at every tick; false: real time"/>
  <arg name="lockstep_period_s" default="0.25" doc="lockstep: sim time between ticks, the planner's control period [s]"/>
  <arg name="latency_s" default="0.05" doc="lockstep: sim time from a tick to its command taking effect [s]"/>
  <arg name="lockstep_timeout_s" default="10.0" doc="lockstep: wall time to wait for one answer before the sim ends with an error [s]"/>
  <arg name="camera_rate" default="10.0" doc="camera frame rate [Hz]"/>
  <arg name="camera_width" default="160" doc="image width [px]"/>
  <arg name="camera_height" default="120" doc="image height [px]"/>
  <arg name="camera_fovy" default="90.0" doc="vertical field of view [deg] (106 deg horizontal at 4:3)"/>
  <arg name="camera_model" default="pinhole" doc="pinhole (camera_fovy) | fisheye: equidistant, camera_fisheye_fov across the width (the paper's robot: 170 deg); a model is trained for one of them"/>
  <arg name="camera_fisheye_fov" default="170.0" doc="fisheye field of view across the image width [deg], in [90, 180]"/>
  <arg name="lidar_rate" default="10.0" doc="LIDAR scan rate [Hz]"/>
  <arg name="imu_rate" default="100.0" doc="IMU rate [Hz]"/>
  <arg name="odom_rate" default="50.0" doc="odometry/filtered and odom->base_link TF rate [Hz]"/>
  <arg name="gps_rate" default="5.0" doc="navsat/fix rate [Hz]"/>
  <arg name="compass_rate" default="10.0" doc="compass/heading rate [Hz]"/>
  <arg name="ground_truth_rate" default="50.0" doc="sim/ground_truth/state rate [Hz]"/>
  <arg name="gps_origin_lat" default="37.915021" doc="latitude of the world origin [deg]"/>
  <arg name="gps_origin_lon" default="-122.334439" doc="longitude of the world origin [deg]"/>
  <arg name="auto_reset_on_flip" default="false" doc="teleport to a random free pose when the robot flips"/>
  <arg name="save_world" default="" doc="if set, write the world description (YAML) to this path"/>
  <arg name="config" default="$(find badgr_sim)/config/sim.yaml" doc="YAML with the remaining simulator parameters"/>
  <arg name="output" default="log" doc="screen | log"/>
  <arg name="caller_dir" default="$(optenv PWD)" doc="directory a relative world / save_world path is resolved against"/>
  <arg name="gui" default="false" doc="start RViz with badgr.rviz"/>

  <include file="$(find badgr_sim)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="world_seed" value="$(arg world_seed)"/>
    <arg name="noise_seed" value="$(arg noise_seed)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="start_x" value="$(arg start_x)"/>
    <arg name="start_y" value="$(arg start_y)"/>
    <arg name="start_yaw" value="$(arg start_yaw)"/>
    <arg name="start_paused" value="$(arg start_paused)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="lockstep_period_s" value="$(arg lockstep_period_s)"/>
    <arg name="latency_s" value="$(arg latency_s)"/>
    <arg name="lockstep_timeout_s" value="$(arg lockstep_timeout_s)"/>
    <arg name="camera_rate" value="$(arg camera_rate)"/>
    <arg name="camera_width" value="$(arg camera_width)"/>
    <arg name="camera_height" value="$(arg camera_height)"/>
    <arg name="camera_fovy" value="$(arg camera_fovy)"/>
    <arg name="camera_model" value="$(arg camera_model)"/>
    <arg name="camera_fisheye_fov" value="$(arg camera_fisheye_fov)"/>
    <arg name="lidar_rate" value="$(arg lidar_rate)"/>
    <arg name="imu_rate" value="$(arg imu_rate)"/>
    <arg name="odom_rate" value="$(arg odom_rate)"/>
    <arg name="gps_rate" value="$(arg gps_rate)"/>
    <arg name="compass_rate" value="$(arg compass_rate)"/>
    <arg name="ground_truth_rate" value="$(arg ground_truth_rate)"/>
    <arg name="gps_origin_lat" value="$(arg gps_origin_lat)"/>
    <arg name="gps_origin_lon" value="$(arg gps_origin_lon)"/>
    <arg name="auto_reset_on_flip" value="$(arg auto_reset_on_flip)"/>
    <arg name="save_world" value="$(arg save_world)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="output" value="$(arg output)"/>
    <arg name="caller_dir" value="$(arg caller_dir)"/>
  </include>
  <node if="$(arg gui)" pkg="rviz" type="rviz" name="rviz" args="-d $(find badgr)/rviz/badgr.rviz"/>
</launch>
