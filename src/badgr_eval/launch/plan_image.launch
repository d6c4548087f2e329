<launch>
  <!-- The planned path drawn into the camera image for RViz (badgr_eval nodes/plan_image): publishes
       planner/plan_image while it has subscribers. Start beside navigate.launch:
         roslaunch badgr_eval plan_image.launch
       then in RViz add an Image display on planner/plan_image. -->
  <arg name="robot" default="sim" doc="robot profile (badgr_drivers/config/robots/ROBOT.yaml): its camera block is the camera's pose on the robot"/>
  <arg name="profile" default="$(find badgr_drivers)/config/robots/$(arg robot).yaml" doc="robot profile YAML (overrides robot)"/>
  <arg name="ground_z_m" default="-0.098" doc="the ground below base_link [m] (the simulated Jackal: -0.098, its wheel radius)"/>
  <arg name="image" default="camera/image_raw" doc="camera image topic (rgb8 or bgr8)"/>
  <arg name="camera_info" default="camera/camera_info" doc="its CameraInfo topic"/>
  <node pkg="badgr_eval" type="plan_image" name="plan_image" output="log">
    <param name="profile" value="$(arg profile)"/>
    <param name="ground_z_m" value="$(arg ground_z_m)"/>
    <remap from="camera/image_raw" to="$(arg image)"/>
    <remap from="camera/camera_info" to="$(arg camera_info)"/>
  </node>
</launch>
