<launch>
  <!-- Relabel a bag: replay it on sim time through fresh detectors and record a new bag with the original
       topics minus the old events/* plus fresh events/collision and events/bumpiness. For bags recorded
       without labels, or after a threshold change:
         roslaunch badgr relabel.launch bag:=in.bag out:=relabelled.bag detector:=imu
       The launch ends when playback ends (the player is required). The old events are replayed under
       old_events/* (not recorded), so they cannot mix with the fresh ones. -->
  <arg name="bag" default="" doc="input bag (absolute path, or relative to ROS_HOME); required: rosbag play stops the launch with an error if it is empty"/>
  <arg name="out" default="relabelled.bag" doc="output bag (absolute path, or relative to ROS_HOME)"/>
  <arg name="detector" default="lidar" doc="collision detector: lidar | imu | both"/>
  <arg name="robot" default="sim" doc="sim | jackal: topic names inside the bag"/>
  <arg name="config" default="$(find badgr_drivers)/config/detectors.yaml" doc="detector parameters (YAML)"/>
  <arg name="override" default="" doc="optional YAML loaded after config (e.g. new thresholds)"/>
  <arg name="rate" default="1.0" doc="playback rate factor (the detectors keep up far beyond 10x)"/>
  <arg name="start_delay" default="3.0" doc="wall seconds the player waits after advertising, so that the detectors and the recorder subscribe first"/>
  <arg name="compression" default="--lz4" doc="rosbag record compression flag: --lz4 | --bz2 | empty"/>

  <param name="/use_sim_time" value="true"/>
  <include file="$(find badgr_drivers)/launch/detectors.launch">
    <arg name="detector" value="$(arg detector)"/>
    <arg name="robot" value="$(arg robot)"/>
    <arg name="config" value="$(arg config)"/>
    <arg name="override" value="$(arg override)"/>
  </include>
  <node pkg="rosbag" type="record" name="relabel_recorder" output="screen"
        args="$(arg compression) -O $(arg out) -a -x '(/old_events/.*)|(/rosout.*)|(/clock)|(.*/bond)'"/>
  <node pkg="rosbag" type="play" name="relabel_player" output="screen" required="true"
        args="--clock --quiet --queue=10000 -d $(arg start_delay) -r $(arg rate) $(arg bag)">
    <remap from="events/collision" to="old_events/collision"/>
    <remap from="events/bumpiness" to="old_events/bumpiness"/>
  </node>
</launch>
