# Robot profile template: copy this file, fill it in for your robot and pass it as robot:=/path/to/it.yaml
# (launch files) or --robot /path/to/it.yaml (export). One source for everything robot-specific: the
# detectors, the collector, the export and the planner read the same file; launch files load it into each
# node's private namespace, after the node's own defaults. Units are in the names; frames follow REP 103
# (base_link: x forward, y left, z up) and REP 145 (IMU).
name: generic                  # shown in logs and stored with exported datasets
simulated: false               # true only for badgr_sim (the collector calls sim/reset after a flip)
base_frame: base_link          # the robot's body frame (tf)

# Geometry in base_link [m, rad]
footprint_length_m: 0.50       # length of the body rectangle, centred on base_link (LIDAR detector, planner)
footprint_width_m: 0.40        # its width
laser_x_m: 0.0                 # laser origin in base_link: from your URDF (base_link -> laser frame)
laser_y_m: 0.0
laser_yaw_rad: 0.0             # laser yaw; an upside-down laser is not supported (flip the scan upstream)
camera:                        # camera pose (stored with the dataset; the model learns from its images)
  x_m: 0.0
  y_m: 0.0
  z_m: 0.0
  pitch_rad: 0.0               # positive looks down

# Action limits of the random walk and the planner [m/s, rad/s]
linear_min_mps: 0.75
linear_max_mps: 1.25
angular_min_radps: -1.0
angular_max_radps: 1.0

# IMU (sensor_msgs/Imu: linear_acceleration is the specific force, +9.81 m/s^2 up at rest, REP 145)
imu:
  # How the IMU frame sits in base_link: rpy uses mounting_rpy_rad; tf looks up base_link <- the IMU
  # messages' frame_id on tf2 (robot_state_publisher from your URDF).
  mounting: rpy
  # Fixed-axis roll, pitch, yaw of the IMU frame in base_link [rad]: v_base = Rz(yaw) Ry(pitch) Rx(roll) v_imu.
  # Upright: [0, 0, 0]; upside down: [3.14159, 0, 0]; gravity on +y: [1.5708, 0, 0]; on -y: [-1.5708, 0, 0];
  # on +x: [0, -1.5708, 0]. The detectors' start-up check tells you which one it measured.
  mounting_rpy_rad: [0.0, 0.0, 0.0]
  accel_units: mps2            # mps2, or g for IMUs that report acceleration in g (|a| about 1 at rest)
  # At start the detectors average this much IMU time and require about 9.81 m/s^2 along +z of base_link
  # (within 20 % and 34 deg); otherwise they refuse to label, saying what they measured. 0 disables it.
  gravity_check_s: 1.0

# Topic names, relative (a robot may live in a namespace). Launch-file topic arguments override them.
topics:
  image: camera/image_raw      # sensor_msgs/Image (rgb8, bgr8, mono8, ...) or CompressedImage (colour)
  camera_info: camera/camera_info
  scan: scan                   # sensor_msgs/LaserScan
  imu: imu/data                # sensor_msgs/Imu
  odometry: odometry/filtered  # nav_msgs/Odometry
  cmd_vel: cmd_vel             # geometry_msgs/Twist the collector and the planner publish
  cmd_executed: cmd_vel        # the Twist the base executes (after a mux), the IMU detector's command
  gps: navsat/fix              # sensor_msgs/NavSatFix
  heading: compass/heading     # badgr_msgs/Heading

# Nominal rates [Hz]: `export --check` flags a stream whose measured rate is below half of these. The
# detectors size their windows by the measured IMU rate (a slow IMU still labels, with a warning).
rates_hz:
  image: 10.0
  scan: 10.0
  imu: 100.0
  odometry: 50.0
  gps: 5.0
  heading: 10.0
