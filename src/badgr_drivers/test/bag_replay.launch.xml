<launch>
  <!-- One simulator bag through the detectors on sim time; see test/nodes/bag_checker.py. -->
  <arg name="bag" doc="bag name under test/bags (without .bag)"/>
  <arg name="variant" default="nodelet" doc="nodelet (detectors.launch) | node (executables) | jackal (adapter, Jackal names)"/>
  <arg name="expect" doc="checks of bag_checker.py"/>
  <arg name="rate" default="2.0" doc="playback rate"/>
  <arg name="imu_quiet_rule" default="true"
       doc="false: the IMU detector without its quiet rule (quiet_gyro_radps 0), as in urban areas"/>
  <arg name="_bag_file" value="$(find badgr_drivers)/test/bags/$(arg bag).bag"/>

  <param name="/use_sim_time" value="true"/>
  <include if="$(eval variant == 'nodelet')" file="$(find badgr_drivers)/launch/detectors.launch">
    <arg name="detector" value="both"/>
  </include>
  <group if="$(eval variant == 'node')">
    <rosparam command="load" file="$(find badgr_drivers)/config/detectors.yaml"/>
    <node pkg="badgr_drivers" type="lidar_collision_detector" name="lidar_collision_detector" output="screen">
      <rosparam command="load" file="$(find badgr_drivers)/config/robots/sim.yaml"/>
    </node>
    <node pkg="badgr_drivers" type="imu_collision_detector" name="imu_collision_detector" output="screen">
      <rosparam command="load" file="$(find badgr_drivers)/config/robots/sim.yaml"/>
    </node>
    <node pkg="badgr_drivers" type="bumpiness_labeller" name="bumpiness_labeller" output="screen">
      <rosparam command="load" file="$(find badgr_drivers)/config/robots/sim.yaml"/>
    </node>
  </group>
  <include if="$(eval variant == 'jackal')" file="$(find badgr_drivers)/launch/jackal_adapter.launch">
    <arg name="detector" value="both"/>
    <arg name="relay_camera" value="false"/>
  </include>
  <!-- after the detectors' parameters are loaded: this one wins -->
  <param unless="$(arg imu_quiet_rule)" name="/imu_collision_detector/quiet_gyro_radps" value="0.0"/>

  <!-- The Jackal variant replays the bag under a real Jackal's topic names. -->
  <node unless="$(eval variant == 'jackal')" pkg="rosbag" type="play" name="player"
        args="--clock --pause --quiet --queue=10000 -r $(arg rate) $(arg _bag_file)"/>
  <node if="$(eval variant == 'jackal')" pkg="rosbag" type="play" name="player"
        args="--clock --pause --quiet --queue=10000 -r $(arg rate) $(arg _bag_file)">
    <remap from="scan" to="front/scan"/>
    <remap from="cmd_vel" to="jackal_velocity_controller/cmd_vel"/>
  </node>

  <test test-name="bag_$(arg bag)_$(arg variant)" pkg="badgr_drivers" type="bag_checker.py" time-limit="300.0">
    <param name="bag" value="$(arg _bag_file)"/>
    <param name="expect" value="$(arg expect)"/>
    <param name="manager" value="$(eval '' if variant == 'node' else '/detector_manager')"/>
    <param name="nodes" value="/lidar_collision_detector /imu_collision_detector /bumpiness_labeller"/>
    <param name="inputs" value="$(eval 'front/scan imu/data odometry/filtered jackal_velocity_controller/cmd_vel' if variant == 'jackal' else 'scan imu/data odometry/filtered cmd_vel')"/>
  </test>
</launch>
