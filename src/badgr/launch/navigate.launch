<launch>
  <!-- BADGR deployment (Algorithm 2): the robot (simulated Jackal, or a real Jackal's adapters), the event
       detectors (for evaluation: they do not steer) and the planner driving to one GPS goal.
         roslaunch badgr navigate.launch goal:=37.91502,-122.33439 policy:=badgr world:=urban
       The planner stops within 2 m of the goal and publishes planner/plan with goal_reached = true.
       lockstep:=true (sim only): the simulator stops at the end of every control period (1 / rate) until the
       planner has answered for it, and its command takes effect latency_s of sim time later; the run is as
       fast as the machine computes it (rtf 0) and a rerun with the same seeds is identical. -->
  <arg name="goal" default="" doc="GPS goal 'lat,lon' [deg] (give it); empty: the planner waits for planner/set_goal"/>
  <arg name="policy" default="badgr" doc="badgr (learned model) | lidar (LIDAR baseline) | naive (straight at the goal)"/>
  <arg name="model" default="$(find badgr_planner)/models/default/model.pt" doc="model.pt of policy badgr (model.json beside it)"/>
  <arg name="robot" default="sim" doc="sim (MuJoCo simulated Jackal) | jackal (a real Clearpath Jackal)"/>
  <arg name="world" default="urban" doc="sim world: urban | offroad | offroad_dense | offroad_thick | offroad_forest | empty | wall | tall_grass | grass_concrete | thick_grass | paved_v, or a world YAML"/>
  <arg name="seed" default="0" doc="default of world_seed, noise_seed and planner_seed"/>
  <arg name="world_seed" default="$(arg seed)" doc="sim: seed of a generated world"/>
  <arg name="noise_seed" default="$(arg seed)" doc="sim: seed of the sensor noise"/>
  <arg name="planner_seed" default="$(arg seed)" doc="seed of the planner's sampling (-1: random)"/>
  <arg name="start" default="" doc="sim start pose 'x,y,yaw' in the world frame [m, m, rad]; empty = the world's start"/>
  <arg name="alpha_pos" default="1.0" doc="weight of the goal-direction reward term"/>
  <arg name="alpha_bumpy" default="1.0" doc="weight of the bumpiness reward term"/>
  <arg name="rate" default="4.0" doc="planner control rate [Hz]"/>
  <arg name="lockstep" default="false" doc="sim only: true = the sim waits for the planner every control period (1 / rate); false = real time"/>
  <arg name="latency_s" default="0.05" doc="lockstep: sim time from the end of a period to its command taking effect [s]"/>
  <arg name="lockstep_timeout_s" default="10.0" doc="lockstep: wall time the sim waits for one answer before it ends with an error [s]"/>
  <arg name="rtf" default="$(eval 0.0 if arg('lockstep') else 1.0)" doc="sim: cap on the real-time factor; 0 = as fast as possible (the default in lockstep, 1 in real time)"/>
  <arg name="camera_model" default="pinhole" doc="sim camera: pinhole | fisheye (170 deg, the paper's); the model must have been trained on the same camera (model.json camera, pinhole without one): policy badgr refuses to drive on the other one (badgr_planner README), badgr_eval passes the model's"/>
  <arg name="detector" default="lidar" doc="collision detector for evaluation: lidar | imu | both"/>
  <arg name="detectors" default="true" doc="start the event detectors"/>
  <arg name="planner_config" default="$(find badgr_planner)/config/planner.yaml" doc="planner parameters (YAML)"/>
  <arg name="planner_override" default="" doc="optional YAML loaded after planner_config"/>
  <arg name="output" default="screen" doc="screen | log: where the planner prints"/>
  <arg name="record" default="" doc="optional bag path: rosbag record record_topics for the whole run (closed on shutdown)"/>
  <arg name="record_topics" default="camera/image_raw camera/camera_info planner/plan odometry/filtered"
       doc="topics of record (what badgr_eval plan_frames needs, plus odometry); a real robot's names if remapped"/>

  <arg name="_check_robot" value="$(eval robot in ('sim', 'jackal') or ERROR_robot_must_be_sim_or_jackal)"/>
  <arg name="_sim" value="$(eval robot == 'sim')"/>
  <arg name="_check_lockstep" value="$(eval robot == 'sim' or not lockstep or ERROR_lockstep_needs_robot_sim)"/>

  <group if="$(arg _sim)">
    <include file="$(find badgr_sim)/launch/sim.launch">
      <arg name="world" value="$(arg world)"/>
      <arg name="world_seed" value="$(arg world_seed)"/>
      <arg name="noise_seed" value="$(arg noise_seed)"/>
      <arg name="rtf" value="$(arg rtf)"/>
      <arg name="start_x" value="$(eval start.split(',')[0].strip() if start else '')"/>
      <arg name="start_y" value="$(eval start.split(',')[1].strip() if start else '')"/>
      <arg name="start_yaw" value="$(eval start.split(',')[2].strip() if start else '')"/>
      <arg name="camera_model" value="$(arg camera_model)"/>
      <arg name="lockstep" value="$(arg lockstep)"/>
      <arg name="lockstep_period_s" value="$(eval 1.0 / float(rate))"/>
      <arg name="latency_s" value="$(arg latency_s)"/>
      <arg name="lockstep_timeout_s" value="$(arg lockstep_timeout_s)"/>
    </include>
    <include if="$(arg detectors)" file="$(find badgr_drivers)/launch/detectors.launch">
      <arg name="robot" value="sim"/>
      <arg name="detector" value="$(arg detector)"/>
    </include>
  </group>
  <include unless="$(arg _sim)" file="$(find badgr_drivers)/launch/jackal_adapter.launch">
    <arg name="detectors" value="$(arg detectors)"/>
    <arg name="detector" value="$(arg detector)"/>
  </include>

  <include file="$(find badgr_planner)/launch/planner.launch">
    <arg name="policy" value="$(arg policy)"/>
    <arg name="model" value="$(arg model)"/>
    <arg name="goal" value="$(arg goal)"/>
    <arg name="rate" value="$(arg rate)"/>
    <arg name="lockstep" value="$(arg lockstep)"/>
    <arg name="alpha_pos" value="$(arg alpha_pos)"/>
    <arg name="alpha_bumpy" value="$(arg alpha_bumpy)"/>
    <arg name="seed" value="$(arg planner_seed)"/>
    <arg name="config" value="$(arg planner_config)"/>
    <arg name="override" value="$(arg planner_override)"/>
    <arg name="profile" value="$(find badgr_drivers)/config/robots/$(arg robot).yaml"/>
    <arg name="output" value="$(arg output)"/>
  </include>

  <node if="$(eval record != '')" pkg="rosbag" type="record" name="run_recorder"
        args="--lz4 -O $(arg record) $(arg record_topics)"/>
</launch>
