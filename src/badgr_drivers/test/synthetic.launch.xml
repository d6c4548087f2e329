<launch>
  <!-- The three detectors, as nodelets in one manager or as nodes, fed synthetic messages by the checker.
       LIDAR and IMU collision outputs are remapped apart so the checker can tell them apart. -->
  <arg name="variant" doc="nodelet | node"/>
  <arg name="nodelet" value="$(eval variant == 'nodelet')"/>

  <group if="$(arg nodelet)">
    <node pkg="nodelet" type="nodelet" name="manager" args="manager" output="screen"/>
    <node pkg="nodelet" type="nodelet" name="lidar_collision" args="load badgr_drivers/LidarCollisionDetector manager"
          output="screen">
      <remap from="events/collision" to="lidar/events/collision"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="imu_collision" args="load badgr_drivers/ImuCollisionDetector manager"
          output="screen">
      <remap from="events/collision" to="imu/events/collision"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="bumpiness" args="load badgr_drivers/BumpinessLabeller manager"
          output="screen">
      <param name="threshold_radps" value="0.15"/>  <!-- a non-default: dynamic_reconfigure must keep it -->
    </node>
  </group>
  <group unless="$(arg nodelet)">
    <node pkg="badgr_drivers" type="lidar_collision_detector" name="lidar_collision" output="screen">
      <remap from="events/collision" to="lidar/events/collision"/>
    </node>
    <node pkg="badgr_drivers" type="imu_collision_detector" name="imu_collision" output="screen">
      <remap from="events/collision" to="imu/events/collision"/>
    </node>
    <node pkg="badgr_drivers" type="bumpiness_labeller" name="bumpiness" output="screen">
      <param name="threshold_radps" value="0.15"/>
    </node>
  </group>
  <test test-name="synthetic_$(arg variant)" pkg="badgr_drivers" type="synthetic_checker.py" time-limit="90.0"/>
</launch>
