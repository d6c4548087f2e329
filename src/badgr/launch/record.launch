<launch>
  <!-- Record every topic the dataset export needs (plus sim ground truth, for label checks only) into
       split, lz4-compressed bags under data_dir. A crash loses at most the open split, which
       `rosbag reindex` restores (see README). Existing bags are never overwritten: names carry a
       timestamp prefix. -->
  <arg name="data_dir" default="$(env HOME)/badgr_data" doc="directory the bags are written into (created)"/>
  <arg name="prefix" default="badgr" doc="bag name prefix; rosbag appends the date and split index"/>
  <arg name="split_duration" default="300" doc="seconds per bag split"/>
  <arg name="ground_truth" default="true" doc="also record sim/ground_truth/* (sim only; never used for learning)"/>
  <arg name="extra_topics" default="" doc="space-separated additional topics"/>

  <arg name="base_topics" value="camera/image_raw camera/camera_info scan imu/data odometry/filtered navsat/fix compass/heading cmd_vel events/collision events/bumpiness collector/status tf tf_static"/>
  <arg name="gt_topics" value="sim/ground_truth/state" if="$(arg ground_truth)"/>
  <arg name="gt_topics" value="" unless="$(arg ground_truth)"/>

  <node pkg="rosbag" type="record" name="recorder" output="screen" required="false"
        args="--lz4 --split --duration=$(arg split_duration) -o $(arg data_dir)/$(arg prefix) $(arg base_topics) $(arg gt_topics) $(arg extra_topics)"
        launch-prefix="bash -c 'mkdir -p $(arg data_dir) &amp;&amp; exec $0 $@'"/>
</launch>
