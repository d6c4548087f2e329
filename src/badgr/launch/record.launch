<launch>
  <!-- Record every topic the dataset export needs (plus sim ground truth, for label checks only) into
       split, lz4-compressed bags under data_dir.
       Names: <data_dir>/<prefix>_<UTC date-time>_<pid>_<split>.bag (the pid makes two recorders started
       in the same second distinct); the recorder refuses to start if a file of that name exists, so
       nothing already written is ever overwritten. The open split is <name>.bag.active.
       SIGINT (Ctrl-C, or the launch ending) closes the open split cleanly. A killed recorder (kill -9,
       power loss) leaves <name>.bag.active without its index: `rosbag reindex <name>.bag.active` restores
       every chunk written (at most the last chunk in memory, chunksize KB, is lost); then rename it to
       .bag and delete the <name>.bag.orig.active backup reindex leaves.
       Latched topics (tf_static, camera_info if latched) are repeated at the start of every split
       (the repeat-latched option), so each split is usable on its own. -->
  <arg name="data_dir" default="$(env HOME)/badgr_data" doc="directory the bags are written into (created)"/>
  <arg name="prefix" default="badgr" doc="bag name prefix; the date, the recorder's pid and the split index follow"/>
  <arg name="split_duration" default="300" doc="seconds (ROS time: sim time in sim) per bag split"/>
  <arg name="chunksize" default="768" doc="bag chunk size [KB]: the most a killed recorder loses of the open split"/>
  <arg name="ground_truth" default="true" doc="also record sim/ground_truth/state (sim only; never used for learning)"/>
  <arg name="extra_topics" default="" doc="space-separated additional topics"/>
  <arg name="output" default="screen" doc="screen | log"/>

  <arg name="base_topics" value="camera/image_raw camera/camera_info scan imu/data odometry/filtered navsat/fix compass/heading cmd_vel events/collision events/bumpiness collector/status tf tf_static"/>
  <arg name="gt_topics" value="sim/ground_truth/state" if="$(arg ground_truth)"/>
  <arg name="gt_topics" value="" unless="$(arg ground_truth)"/>

  <!-- The prefix command makes the directory, picks a fresh name and refuses an existing one, then execs
       the recorder itself (so SIGINT from roslaunch reaches rosbag directly). Backticks, not $(...):
       roslaunch would read $(...) as a substitution. -->
  <node pkg="rosbag" type="record" name="recorder" output="$(arg output)" required="false"
        args="--lz4 --split --duration=$(arg split_duration) --chunksize=$(arg chunksize) --repeat-latched $(arg base_topics) $(arg gt_topics) $(arg extra_topics)"
        launch-prefix="bash -c 'd=&quot;$(arg data_dir)&quot;; mkdir -p &quot;$d&quot; || exit 1; n=&quot;$d/$(arg prefix)_`date -u +%Y-%m-%d-%H-%M-%S`_$$&quot;; if compgen -G &quot;$n*&quot; &gt;/dev/null; then echo &quot;record: $n* exists, refusing to overwrite&quot; &gt;&amp;2; exit 1; fi; exec &quot;$0&quot; &quot;$@&quot; -O &quot;$n.bag&quot;'"/>
</launch>
