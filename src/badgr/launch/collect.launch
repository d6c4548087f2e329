<launch>
  <!-- BADGR autonomous data collection (Algorithm 1, lines 1-10): the robot (simulated Jackal, or a real
       Jackal's adapters), the event detectors, the random-walk collector and rosbag record.
         roslaunch badgr collect.launch world:=urban duration:=3600 rtf:=0 data_dir:=/data/collect_urban
       The collector is required: when `duration` (sim / robot time) is reached it exits and the whole
       launch ends; the recorder closes its open split on the way out (Ctrl-C does the same). -->
  <arg name="robot" default="sim" doc="robot profile: sim (MuJoCo simulated Jackal) | jackal (a real Clearpath Jackal, through its adapter) | generic | the path of a profile YAML (its drivers running)"/>
  <arg name="world" default="urban" doc="sim world: urban | offroad | offroad_dense | offroad_thick | offroad_forest | empty | wall | tall_grass | grass_concrete | thick_grass | paved_v, or a world YAML"/>
  <arg name="seed" default="0" doc="seed of the world, the sensor noise and the collector's random walk"/>
  <arg name="detector" default="lidar" doc="collision detector: lidar (the paper's choice in urban areas) | imu (off-road) | both"/>
  <arg name="duration" default="0" doc="collection time [s of sim / robot time]; 0 = until stopped"/>
  <arg name="data_dir" default="$(env HOME)/badgr_data" doc="directory the bags are written into (created; nothing is overwritten)"/>
  <arg name="record" default="true" doc="record bags (false: drive only)"/>
  <arg name="prefix" default="$(arg robot)" doc="bag name prefix"/>
  <arg name="split_duration" default="300" doc="seconds of sim / robot time per bag split"/>
  <arg name="rtf" default="1.0" doc="sim: cap on the real-time factor; 0 = as fast as possible"/>
  <arg name="control_rate" default="20.0" doc="collector control loop and cmd_vel rate [Hz]; a multiple of 1/dt_s (4 Hz)"/>
  <arg name="status_rate" default="1.0" doc="collector/status rate [Hz]"/>
  <arg name="log_period" default="30.0" doc="one-line progress summary every this many wall-clock seconds"/>
  <arg name="camera_rate" default="10.0" doc="sim camera rate [Hz]"/>
  <arg name="camera_model" default="pinhole" doc="sim camera: pinhole | fisheye (170 deg, the paper's; badgr_sim README)"/>
  <arg name="lidar_rate" default="10.0" doc="sim LIDAR rate [Hz]"/>
  <arg name="imu_rate" default="100.0" doc="sim IMU rate [Hz]"/>
  <arg name="odom_rate" default="50.0" doc="sim odometry/filtered rate [Hz]"/>
  <arg name="config" default="$(find badgr_learning)/config/collector.yaml" doc="collector parameters (YAML)"/>
  <arg name="override" default="" doc="optional YAML loaded after config (e.g. a gentler reset for one robot)"/>
  <arg name="output" default="screen" doc="screen | log: where the collector and recorder print"/>
  <arg name="extra_topics" default="" doc="space-separated topics recorded besides the stack's (e.g. a robot's own camera topic)"/>

  <arg name="_profile" value="$(eval (find('badgr_drivers') + '/config/robots/' + robot + '.yaml') if robot in ('sim', 'jackal', 'generic') else robot)"/>
  <arg name="_sim" value="$(eval robot == 'sim')"/>
  <arg name="_other" value="$(eval robot not in ('sim', 'jackal'))"/>
  <!-- Recording in sim: the simulator starts paused and the collector un-pauses it once the recorder is
       connected to every publisher (at rtf 0 the first split would otherwise miss seconds of some topics)
       and the detectors are loaded and connected to theirs (else the bumpiness labeller's gravity check
       starts on a later IMU message and the first split's labels start late). -->
  <arg name="_gate" value="$(eval robot == 'sim' and record)"/>
  <arg name="_gate_nodelets" value="$(eval str(['/' + n for n in (['lidar_collision_detector'] if detector in ('lidar', 'both') else []) + (['imu_collision_detector'] if detector in ('imu', 'both') else []) + ['bumpiness_labeller']]))"/>

  <group if="$(arg _sim)">
    <include file="$(find badgr_sim)/launch/sim.launch">
      <arg name="world" value="$(arg world)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="rtf" value="$(arg rtf)"/>
      <arg name="camera_rate" value="$(arg camera_rate)"/>
      <arg name="camera_model" value="$(arg camera_model)"/>
      <arg name="lidar_rate" value="$(arg lidar_rate)"/>
      <arg name="imu_rate" value="$(arg imu_rate)"/>
      <arg name="odom_rate" value="$(arg odom_rate)"/>
      <arg name="start_paused" value="$(arg _gate)"/>
    </include>
    <include file="$(find badgr_drivers)/launch/detectors.launch">
      <arg name="robot" value="sim"/>
      <arg name="detector" value="$(arg detector)"/>
    </include>
  </group>
  <!-- A real Jackal: its drivers run on the robot; the adapters map its topics onto ours and start the
       detectors on its topic names. -->
  <include if="$(eval robot == 'jackal')" file="$(find badgr_drivers)/launch/jackal_adapter.launch">
    <arg name="detector" value="$(arg detector)"/>
  </include>
  <!-- Any other robot: its drivers run on it; the detectors read the profile's topics. Record the robot's
       own topic names with extra_topics if they differ from the stack's. -->
  <include if="$(arg _other)" file="$(find badgr_drivers)/launch/detectors.launch">
    <arg name="robot" value="$(arg robot)"/>
    <arg name="detector" value="$(arg detector)"/>
  </include>

  <node pkg="badgr_learning" type="collector" name="collector" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <!-- the robot profile: action limits, simulated, topics, IMU mounting (flip check) -->
    <rosparam command="load" file="$(arg _profile)"/>
    <rosparam if="$(eval override != '')" command="load" file="$(arg override)"/>
    <param name="robot" value="$(arg robot)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="duration_s" value="$(arg duration)" type="double"/>
    <param name="rate_hz" value="$(arg control_rate)" type="double"/>
    <param name="status_rate_hz" value="$(arg status_rate)" type="double"/>
    <param name="log_period_s" value="$(arg log_period)" type="double"/>
    <rosparam if="$(arg _gate)" param="start_gate" subst_value="true">
      [{node: /recorder}, {node: /detector_manager, nodelets: $(arg _gate_nodelets)}]
    </rosparam>
  </node>

  <include if="$(arg record)" file="$(find badgr)/launch/record.launch">
    <arg name="data_dir" value="$(arg data_dir)"/>
    <arg name="prefix" value="$(arg prefix)"/>
    <arg name="split_duration" value="$(arg split_duration)"/>
    <arg name="ground_truth" value="$(arg _sim)"/>
    <arg name="extra_topics" value="$(arg extra_topics)"/>
    <arg name="output" value="$(arg output)"/>
  </include>
</launch>
