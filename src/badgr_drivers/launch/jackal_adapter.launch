<launch>
  <!-- Maps a real Clearpath Jackal's topic names onto the stack's (DESIGN.md), for the nodes that take
       the stack's names (collector, recorder, export, planner). The detectors need no relay: run them
       with detectors.launch robot:=jackal, which remaps their inputs directly.
       Jackal names (jackal_robot / jackal_base / jackal_control, Noetic):
         front/scan            LMS1xx / UST-10 front laser (sensor_msgs/LaserScan)     -> scan
         imu/data              imu_filter_madgwick output (~50 Hz)                     (same name)
         odometry/filtered     robot_localization EKF (wheels + IMU)                   (same name)
         navsat/fix            GPS (nmea_navsat_driver)                                (same name)
         cmd_vel               twist_mux input the stack publishes; the executed command is
                               jackal_velocity_controller/cmd_vel (twist_mux output)  (same name)
         front/image_color, front/camera_info  pointgrey_camera_driver + image_proc (Flea3; bgr8!)
                               -> camera/image_raw, camera/camera_info (a relay does not convert encodings:
                               set camera_topic to an rgb8 stream or convert in the consumer). -->
  <arg name="scan_topic" default="front/scan" doc="the Jackal's laser scan"/>
  <arg name="camera_topic" default="front/image_color" doc="the Jackal's colour image (the paper's camera was an add-on)"/>
  <arg name="camera_info_topic" default="front/camera_info" doc="its CameraInfo"/>
  <arg name="relay_camera" default="true" doc="relay the camera too (false for detector-only use)"/>
  <arg name="detectors" default="true" doc="also start the detectors (detectors.launch robot:=jackal)"/>
  <arg name="detector" default="imu" doc="lidar | imu | both (the paper used the IMU detector off-road)"/>
  <arg name="manager" default="" doc="existing nodelet manager for the detectors; empty: their own"/>

  <node pkg="topic_tools" type="relay" name="relay_scan" args="$(arg scan_topic) scan"/>
  <group if="$(arg relay_camera)">
    <node pkg="topic_tools" type="relay" name="relay_image" args="$(arg camera_topic) camera/image_raw"/>
    <node pkg="topic_tools" type="relay" name="relay_camera_info" args="$(arg camera_info_topic) camera/camera_info"/>
  </group>
  <include if="$(arg detectors)" file="$(find badgr_drivers)/launch/detectors.launch">
    <arg name="robot" value="jackal"/>
    <arg name="detector" value="$(arg detector)"/>
    <arg name="manager" value="$(arg manager)"/>
    <arg name="scan_topic" value="$(arg scan_topic)"/>
  </include>
</launch>
