<launch>
  <!-- The event detectors of badgr_drivers as nodelets in one manager:
       a collision detector (LIDAR, IMU or both) and the bumpiness labeller (always).
       Outputs: events/collision (badgr_msgs/Collision), events/bumpiness (badgr_msgs/Bumpiness). -->
  <arg name="detector" default="lidar" doc="collision detector: lidar | imu | both (both publish events/collision; the source field tells them apart)"/>
  <arg name="robot" default="sim" doc="sim | jackal: which topic names the inputs have"/>
  <arg name="manager" default="" doc="name of an existing nodelet manager to join; empty: start detector_manager here"/>
  <arg name="config" default="$(find badgr_drivers)/config/detectors.yaml" doc="detector parameters (YAML, one section per detector)"/>
  <arg name="override" default="" doc="optional YAML loaded after config (e.g. thresholds of one robot)"/>
  <arg name="scan_topic" default="$(eval 'front/scan' if robot == 'jackal' else 'scan')" doc="LaserScan input (Jackal: front/scan)"/>
  <arg name="imu_topic" default="imu/data" doc="Imu input (Jackal: imu/data from imu_filter_madgwick)"/>
  <arg name="odom_topic" default="odometry/filtered" doc="Odometry input (Jackal: odometry/filtered from its EKF)"/>
  <arg name="cmd_topic" default="$(eval 'jackal_velocity_controller/cmd_vel' if robot == 'jackal' else 'cmd_vel')" doc="Twist the base executes (Jackal: twist_mux output jackal_velocity_controller/cmd_vel)"/>

  <!-- Invalid choices stop the launch with a NameError naming the problem. -->
  <arg name="_check_detector" value="$(eval detector in ('lidar', 'imu', 'both') or ERROR_detector_must_be_lidar_imu_or_both)"/>
  <arg name="_check_robot" value="$(eval robot in ('sim', 'jackal') or ERROR_robot_must_be_sim_or_jackal)"/>
  <arg name="_own_manager" value="$(eval manager == '')"/>
  <arg name="_mgr" value="$(eval 'detector_manager' if manager == '' else manager)"/>

  <rosparam command="load" file="$(arg config)"/>
  <rosparam if="$(eval override != '')" command="load" file="$(arg override)"/>

  <node if="$(arg _own_manager)" pkg="nodelet" type="nodelet" name="detector_manager" args="manager" output="screen">
    <param name="num_worker_threads" value="2"/>
  </node>

  <node if="$(eval detector in ('lidar', 'both'))" pkg="nodelet" type="nodelet" name="lidar_collision_detector"
        args="load badgr_drivers/LidarCollisionDetector $(arg _mgr)" output="screen">
    <remap from="scan" to="$(arg scan_topic)"/>
  </node>
  <node if="$(eval detector in ('imu', 'both'))" pkg="nodelet" type="nodelet" name="imu_collision_detector"
        args="load badgr_drivers/ImuCollisionDetector $(arg _mgr)" output="screen">
    <remap from="imu/data" to="$(arg imu_topic)"/>
    <remap from="odometry/filtered" to="$(arg odom_topic)"/>
    <remap from="cmd_vel" to="$(arg cmd_topic)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="bumpiness_labeller" args="load badgr_drivers/BumpinessLabeller $(arg _mgr)"
        output="screen">
    <remap from="imu/data" to="$(arg imu_topic)"/>
  </node>
</launch>
