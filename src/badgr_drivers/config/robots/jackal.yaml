# Robot profile: a real Clearpath Jackal (jackal_robot / jackal_base / jackal_control, Noetic names),
# robot:=jackal. Keys are documented in generic.yaml. Checked on simulator bags replayed under these topic
# names (badgr_drivers test bag_wall_jackal); not run on a physical Jackal: check each value on yours.
name: jackal
simulated: false               # a flip waits for an operator (collector/resume)
base_frame: base_link

# Geometry in base_link (REP 103) [m, rad]
footprint_length_m: 0.508      # Jackal 508 x 430 mm
footprint_width_m: 0.430
laser_x_m: 0.12                # front laser: take it from your URDF (base_link -> front_laser:
laser_y_m: 0.0                 # front_mount + JACKAL_LASER_OFFSET); 0.12 is the simulator's
laser_yaw_rad: 0.0
camera:                        # the paper's camera was an add-on: measure yours
  x_m: 0.25
  y_m: 0.0
  z_m: 0.14
  pitch_rad: 0.13963

# Action limits (BADGR's; the Jackal does 2.0 m/s) [m/s, rad/s]
linear_min_mps: 0.75
linear_max_mps: 1.25
angular_min_radps: -1.0
angular_max_radps: 1.0

imu:
  mounting: rpy                # or tf: the Jackal's robot_state_publisher has base_link -> imu_link
  mounting_rpy_rad: [0.0, 0.0, 0.0]  # jackal_description mounts imu_link level, aligned with base_link
  accel_units: mps2            # imu_filter_madgwick publishes m/s^2
  gravity_check_s: 1.0

topics:
  image: front/image_color     # pointgrey_camera_driver + image_proc (bgr8)
  camera_info: front/camera_info
  scan: front/scan             # $JACKAL_LASER_TOPIC
  imu: imu/data                # imu_filter_madgwick
  odometry: odometry/filtered  # robot_localization EKF (wheels + IMU)
  cmd_vel: cmd_vel             # twist_mux input the stack publishes on
  cmd_executed: jackal_velocity_controller/cmd_vel  # twist_mux output: what the base executes
  gps: navsat/fix
  heading: compass/heading

rates_hz:
  image: 15.0
  scan: 50.0
  imu: 50.0
  odometry: 50.0
  gps: 1.0
  heading: 10.0
