<launch>
  <!-- The event detectors of badgr_drivers as nodelets in one manager:
       a collision detector (LIDAR, IMU or both) and the bumpiness labeller (always).
       Outputs: events/collision (badgr_msgs/Collision), events/bumpiness (badgr_msgs/Bumpiness).
       Parameters: config (thresholds), then the robot profile (geometry, IMU mounting and units, topics)
       into each detector's private namespace, then the topic / IMU arguments, then override. -->
  <arg name="detector" default="lidar" doc="collision detector: lidar | imu | both (both publish events/collision; the source field tells them apart)"/>
  <arg name="robot" default="sim" doc="robot profile: sim | jackal | generic (badgr_drivers/config/robots/NAME.yaml) or the path of a profile YAML"/>
  <arg name="manager" default="" doc="name of an existing nodelet manager to join; empty: start detector_manager here"/>
  <arg name="config" default="$(find badgr_drivers)/config/detectors.yaml" doc="detector thresholds (YAML, one section per detector)"/>
  <arg name="override" default="" doc="optional YAML loaded last (sections per detector, e.g. thresholds or geometry of one robot)"/>
  <arg name="scan_topic" default="" doc="LaserScan input; empty: the profile's topics/scan"/>
  <arg name="imu_topic" default="" doc="Imu input; empty: the profile's topics/imu"/>
  <arg name="odom_topic" default="" doc="Odometry input; empty: the profile's topics/odometry"/>
  <arg name="cmd_topic" default="" doc="Twist the base executes; empty: the profile's topics/cmd_executed"/>
  <arg name="imu_mounting_rpy" default="" doc="IMU roll, pitch, yaw in base_link '[r, p, y]' [rad]; empty: the profile's imu/mounting_rpy_rad"/>
  <arg name="imu_accel_units" default="" doc="mps2 | g; empty: the profile's imu/accel_units"/>

  <!-- Invalid choices stop the launch with a NameError naming the problem. -->
  <arg name="_check_detector" value="$(eval detector in ('lidar', 'imu', 'both') or ERROR_detector_must_be_lidar_imu_or_both)"/>
  <arg name="_profile" value="$(eval (find('badgr_drivers') + '/config/robots/' + robot + '.yaml') if robot in ('sim', 'jackal', 'generic') else robot)"/>
  <arg name="_own_manager" value="$(eval manager == '')"/>
  <arg name="_mgr" value="$(eval 'detector_manager' if manager == '' else manager)"/>

  <rosparam command="load" file="$(arg config)"/>

  <node if="$(arg _own_manager)" pkg="nodelet" type="nodelet" name="detector_manager" args="manager" output="screen">
    <param name="num_worker_threads" value="2"/>
  </node>

  <node if="$(eval detector in ('lidar', 'both'))" pkg="nodelet" type="nodelet" name="lidar_collision_detector"
        args="load badgr_drivers/LidarCollisionDetector $(arg _mgr)" output="screen">
    <rosparam command="load" file="$(arg _profile)"/>
    <param if="$(eval scan_topic != '')" name="topics/scan" value="$(arg scan_topic)"/>
  </node>
  <node if="$(eval detector in ('imu', 'both'))" pkg="nodelet" type="nodelet" name="imu_collision_detector"
        args="load badgr_drivers/ImuCollisionDetector $(arg _mgr)" output="screen">
    <rosparam command="load" file="$(arg _profile)"/>
    <param if="$(eval imu_topic != '')" name="topics/imu" value="$(arg imu_topic)"/>
    <param if="$(eval odom_topic != '')" name="topics/odometry" value="$(arg odom_topic)"/>
    <param if="$(eval cmd_topic != '')" name="topics/cmd_executed" value="$(arg cmd_topic)"/>
    <rosparam if="$(eval imu_mounting_rpy != '')" param="imu/mounting_rpy_rad" subst_value="true">$(arg imu_mounting_rpy)</rosparam>
    <param if="$(eval imu_accel_units != '')" name="imu/accel_units" value="$(arg imu_accel_units)"/>
  </node>
  <node pkg="nodelet" type="nodelet" name="bumpiness_labeller" args="load badgr_drivers/BumpinessLabeller $(arg _mgr)"
        output="screen">
    <rosparam command="load" file="$(arg _profile)"/>
    <param if="$(eval imu_topic != '')" name="topics/imu" value="$(arg imu_topic)"/>
    <rosparam if="$(eval imu_mounting_rpy != '')" param="imu/mounting_rpy_rad" subst_value="true">$(arg imu_mounting_rpy)</rosparam>
    <param if="$(eval imu_accel_units != '')" name="imu/accel_units" value="$(arg imu_accel_units)"/>
  </node>

  <!-- Last, so that it wins over the profile. -->
  <rosparam if="$(eval override != '')" command="load" file="$(arg override)"/>
</launch>
