<launch>
  <!-- Records one detector test bag from the simulator: sim (no useful camera), a scripted driver, and
       rosbag record of scan, imu/data, odometry/filtered, cmd_vel, sim/ground_truth/state (bz2).
       Used by scripts/record_test_bags.py; ends when the driver is done. -->
  <arg name="world" default="wall" doc="badgr_sim world (wall, urban, grass_concrete, tall_grass, thick_grass, ...)"/>
  <arg name="pattern" default="wall" doc="driving pattern of scripts/test_bag_driver.py (wall, urban, grass, tall, thick)"/>
  <arg name="out" default="detector_test.bag" doc="bag file to write (.bag; relative paths land in ROS_HOME)"/>
  <arg name="seed" default="0" doc="world and noise seed, and the driver's"/>
  <arg name="cycles" default="5" doc="push / reset cycles (wall, thick)"/>
  <arg name="duration_s" default="60" doc="duration of the urban pattern [s of sim time]"/>
  <arg name="rtf" default="4.0" doc="real-time factor cap of the simulator"/>

  <include file="$(find badgr_sim)/launch/sim.launch">
    <arg name="world" value="$(arg world)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="camera_rate" value="0.1"/>
    <arg name="camera_width" value="16"/>
    <arg name="camera_height" value="12"/>
    <arg name="odom_rate" value="20.0"/>
    <arg name="ground_truth_rate" value="50.0"/>
  </include>
  <node pkg="badgr_drivers" type="test_bag_driver.py" name="test_bag_driver" output="screen" required="true">
    <!-- The simulator's robot profile: the urban pattern's action limits. -->
    <rosparam command="load" file="$(find badgr_drivers)/config/robots/sim.yaml"/>
    <param name="pattern" value="$(arg pattern)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="cycles" value="$(arg cycles)"/>
    <param name="duration_s" value="$(arg duration_s)"/>
  </node>
  <node pkg="rosbag" type="record" name="test_bag_recorder" output="screen"
        args="--bz2 -O $(arg out) scan imu/data odometry/filtered cmd_vel sim/ground_truth/state"/>
</launch>
