# Robot profile: the simulated Jackal of badgr_sim (the default, robot:=sim).
# One source for everything robot-specific. Launch files load this file into the private namespace of every
# node that needs it (detectors, collector, planner); `rosrun badgr_learning export --robot sim` reads it too.
# Every key is documented in generic.yaml; the values here are the simulator's (badgr_sim model.py).
name: sim
simulated: true                # a flip calls sim/reset (collector); false: wait for an operator
base_frame: base_link

# Geometry in base_link (REP 103: x forward, y left, z up) [m, rad]
footprint_length_m: 0.508      # Jackal 508 mm
footprint_width_m: 0.430       # Jackal 430 mm
laser_x_m: 0.12                # laser origin (model.py LASER_POS 0.12, 0, 0.20)
laser_y_m: 0.0
laser_yaw_rad: 0.0
camera:
  x_m: 0.25                    # model.py CAMERA_POS 0.25, 0, 0.14
  y_m: 0.0
  z_m: 0.14
  pitch_rad: 0.13963           # 8 deg down (CAMERA_PITCH_DEG)

# Action limits of the random walk and the planner (BADGR's) [m/s, rad/s]
linear_min_mps: 0.75
linear_max_mps: 1.25
angular_min_radps: -1.0
angular_max_radps: 1.0

# IMU: REP 145; the detectors rotate it into base_link and check gravity over the first second.
imu:
  mounting: rpy                # rpy: mounting_rpy_rad below | tf: base_link <- the IMU's frame_id from tf2
  mounting_rpy_rad: [0.0, 0.0, 0.0]  # imu_link is aligned with base_link in the simulator
  accel_units: mps2            # mps2 | g
  gravity_check_s: 1.0         # IMU time averaged at start; 0 disables the check

# Topic names (relative: the robot may live in a namespace)
topics:
  image: camera/image_raw
  camera_info: camera/camera_info
  scan: scan
  imu: imu/data
  odometry: odometry/filtered
  cmd_vel: cmd_vel             # what the collector and the planner publish
  cmd_executed: cmd_vel        # what the base executes (the IMU detector's "commanded")
  gps: navsat/fix
  heading: compass/heading

# Nominal rates [Hz]: `export --check` flags a stream far below its rate (sim.launch defaults)
rates_hz:
  image: 10.0
  scan: 10.0
  imu: 100.0
  odometry: 50.0
  gps: 5.0
  heading: 10.0
