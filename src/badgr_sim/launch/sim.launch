<launch>
  <!-- The simulated Jackal (MuJoCo). Publishes camera/image_raw, camera/camera_info, scan, imu/data,
       odometry/filtered, navsat/fix, compass/heading, tf, tf_static, /clock and sim/ground_truth/state;
       listens to cmd_vel; serves sim/reset, sim/pause, sim/step. Sim time: /use_sim_time is set true.
       lockstep:=true: stops every lockstep_period_s of sim time, publishes sim/lockstep and waits for the
       planner's cmd_vel_stamped of that tick (instead of cmd_vel); the command takes effect latency_s later. -->
  <arg name="world" default="urban" doc="urban | offroad | offroad_dense | offroad_thick | offroad_forest | empty | wall | tall_grass | grass_concrete | thick_grass | paved_v, or a world YAML file"/>
  <arg name="seed" default="0" doc="default of world_seed and noise_seed"/>
  <arg name="world_seed" default="$(arg seed)" doc="seed of a generated world (urban, offroad, test worlds' noise)"/>
  <arg name="noise_seed" default="$(arg seed)" doc="seed of the sensor noise (IMU, GPS, compass, LIDAR, odometry)"/>
  <arg name="rtf" default="1.0" doc="cap on the real-time factor; 0 = as fast as possible"/>
  <arg name="start_x" default="" doc="start x in the world frame [m]; empty = the world's free start pose"/>
  <arg name="start_y" default="" doc="start y in the world frame [m]; empty = the world's start"/>
  <arg name="start_yaw" default="" doc="start yaw, ENU [rad]; empty = the world's start"/>
  <arg name="start_paused" default="false" doc="start paused (use sim/pause and sim/step)"/>
  <arg name="lockstep" default="false" doc="true: wait for the planner at every tick (sim/lockstep, cmd_vel_stamped); false: real time"/>
  <arg name="lockstep_period_s" default="0.25" doc="lockstep: sim time between ticks, the planner's control period [s]"/>
  <arg name="latency_s" default="0.05" doc="lockstep: sim time from a tick to its command taking effect, in [0, 1] [s]"/>
  <arg name="lockstep_timeout_s" default="10.0" doc="lockstep: wall time to wait for one answer before the node ends with an error [s]"/>
  <arg name="lockstep_start_timeout_s" default="120.0" doc="lockstep: the same for the first answer (the planner loads its model) [s]"/>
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
  <arg name="caller_dir" default="$(optenv PWD)" doc="directory that relative world and save_world paths are taken against (default: where roslaunch was run)"/>

  <param name="/use_sim_time" value="true"/>
  <node pkg="badgr_sim" type="sim_node" name="sim" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <param name="world" value="$(arg world)"/>
    <param name="world_seed" value="$(arg world_seed)"/>
    <param name="seed" value="$(arg noise_seed)"/>
    <param name="rtf" value="$(arg rtf)"/>
    <param name="start_x" value="$(arg start_x)"/>
    <param name="start_y" value="$(arg start_y)"/>
    <param name="start_yaw" value="$(arg start_yaw)"/>
    <param name="start_paused" value="$(arg start_paused)"/>
    <param name="lockstep" value="$(arg lockstep)"/>
    <param name="lockstep_period_s" value="$(arg lockstep_period_s)" type="double"/>
    <param name="latency_s" value="$(arg latency_s)" type="double"/>
    <param name="lockstep_timeout_s" value="$(arg lockstep_timeout_s)" type="double"/>
    <param name="lockstep_start_timeout_s" value="$(arg lockstep_start_timeout_s)" type="double"/>
    <param name="camera_rate_hz" value="$(arg camera_rate)"/>
    <param name="camera_width" value="$(arg camera_width)"/>
    <param name="camera_height" value="$(arg camera_height)"/>
    <param name="camera_fovy_deg" value="$(arg camera_fovy)"/>
    <param name="camera_model" value="$(arg camera_model)"/>
    <param name="camera_fisheye_fov_deg" value="$(arg camera_fisheye_fov)"/>
    <param name="lidar_rate_hz" value="$(arg lidar_rate)"/>
    <param name="imu_rate_hz" value="$(arg imu_rate)"/>
    <param name="odom_rate_hz" value="$(arg odom_rate)"/>
    <param name="gps_rate_hz" value="$(arg gps_rate)"/>
    <param name="compass_rate_hz" value="$(arg compass_rate)"/>
    <param name="ground_truth_rate_hz" value="$(arg ground_truth_rate)"/>
    <param name="gps_origin_lat_deg" value="$(arg gps_origin_lat)"/>
    <param name="gps_origin_lon_deg" value="$(arg gps_origin_lon)"/>
    <param name="auto_reset_on_flip" value="$(arg auto_reset_on_flip)"/>
    <param name="save_world" value="$(arg save_world)"/>
    <param name="caller_dir" value="$(arg caller_dir)"/>
  </node>
</launch>
