<launch>
  <!-- The BADGR planner alone (inputs and cmd_vel relative to the enclosing namespace):
         roslaunch badgr_planner planner.launch policy:=lidar goal:=37.91505,-122.33440
       Runs as the nodelet badgr_planner/PlannerNodelet in its own manager, or as planner_node. -->
  <arg name="policy" default="badgr" doc="badgr (learned model) | lidar (LIDAR baseline) | naive (straight at the goal)"/>
  <arg name="model" default="$(find badgr_planner)/models/default/model.pt" doc="model.pt of policy badgr (model.json beside it)"/>
  <arg name="goal" default="" doc="GPS goal 'lat,lon' [deg]; empty: wait for the planner/set_goal service"/>
  <arg name="rate" default="4.0" doc="control rate [Hz]"/>
  <arg name="lockstep" default="false" doc="true: plan once per tick of a simulator in lockstep (sim/lockstep) instead of on a timer, answering on cmd_vel_stamped"/>
  <arg name="alpha_pos" default="1.0" doc="weight of the goal-direction reward term"/>
  <arg name="alpha_bumpy" default="1.0" doc="weight of the bumpiness reward term"/>
  <arg name="seed" default="-1" doc="sampling noise seed; -1 = random"/>
  <arg name="config" default="$(find badgr_planner)/config/planner.yaml" doc="planner parameters (YAML)"/>
  <arg name="profile" default="" doc="robot profile YAML (badgr_drivers/config/robots/ROBOT.yaml: geometry, laser pose, action limits), loaded after config"/>
  <arg name="override" default="" doc="optional YAML loaded after config and profile (rate, lockstep, alpha_pos, alpha_bumpy, seed: use the args)"/>
  <arg name="use_nodelet" default="true" doc="true: nodelet in its own manager; false: planner_node"/>
  <arg name="manager" default="planner_manager" doc="name of the nodelet manager started here"/>
  <arg name="output" default="screen" doc="screen | log"/>
  <arg name="_check_policy" value="$(eval policy in ('badgr', 'lidar', 'naive') or ERROR_policy_must_be_badgr_lidar_or_naive)"/>

  <node if="$(arg use_nodelet)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="$(arg output)"/>
  <node if="$(arg use_nodelet)" pkg="nodelet" type="nodelet" name="planner" args="load badgr_planner/PlannerNodelet $(arg manager)"
        output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval profile != '')" command="load" file="$(arg profile)"/>
    <rosparam if="$(eval override != '')" command="load" file="$(arg override)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="model" value="$(arg model)"/>
    <param name="goal" value="$(arg goal)"/>
    <param name="rate" value="$(arg rate)" type="double"/>
    <param name="lockstep" value="$(arg lockstep)" type="bool"/>
    <param name="alpha_pos" value="$(arg alpha_pos)" type="double"/>
    <param name="alpha_bumpy" value="$(arg alpha_bumpy)" type="double"/>
    <param name="seed" value="$(arg seed)" type="int"/>
  </node>
  <node unless="$(arg use_nodelet)" pkg="badgr_planner" type="planner_node" name="planner" output="$(arg output)" required="true">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam if="$(eval profile != '')" command="load" file="$(arg profile)"/>
    <rosparam if="$(eval override != '')" command="load" file="$(arg override)"/>
    <param name="policy" value="$(arg policy)"/>
    <param name="model" value="$(arg model)"/>
    <param name="goal" value="$(arg goal)"/>
    <param name="rate" value="$(arg rate)" type="double"/>
    <param name="lockstep" value="$(arg lockstep)" type="bool"/>
    <param name="alpha_pos" value="$(arg alpha_pos)" type="double"/>
    <param name="alpha_bumpy" value="$(arg alpha_bumpy)" type="double"/>
    <param name="seed" value="$(arg seed)" type="int"/>
  </node>
</launch>
