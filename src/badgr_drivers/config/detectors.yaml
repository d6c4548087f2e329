# Thresholds of the event detectors (same values as the in-class defaults of the core config structs).
# Why each value: see README.md (chosen from the simulator's measured signals). Robot facts (footprint,
# laser pose, IMU mounting and units, topics) are not here: they come from the robot profile
# (badgr_drivers/config/robots/<robot>.yaml), which detectors.launch loads into each detector's namespace.
lidar_collision_detector:
  trip_distance_m: 0.2        # return closer than this to the footprint is a hit [m]
  min_cluster_beams: 3        # hits in one cluster to report a collision [-]
  max_gap_beams: 1            # non-hit beams bridged inside a cluster [-]
imu_collision_detector:
  publish_rate_hz: 20.0
  flip_tilt_rad: 1.0471975511965976
  tilt_window_s: 0.5
  min_cmd_speed_mps: 0.2
  cmd_timeout_s: 1.0
  impact_window_s: 0.1
  impact_speed_drop_mps: 0.3
  impact_hold_s: 1.0
  quiet_window_s: 1.0         # stuck from the IMU: commanded, and over this window ...
  quiet_gyro_radps: 0.06      # ... mean |w| below this [rad/s] (0: rule off) ...
  quiet_accel_mps2: 0.0       # ... and mean gravity-free |a| below this [m/s^2] (0: not read) ...
  moving_gyro_radps: 0.15     # ... after a window with mean |w| above this [rad/s] (0: no drop needed)
  stall_speed_ratio: 0.3
  stall_time_s: 0.7
  odom_timeout_s: 0.5
  jump_back_s: 1.0
bumpiness_labeller:
  publish_rate_hz: 20.0
  window_s: 0.5
  threshold_radps: 0.1
  min_samples: 5
  jump_back_s: 1.0
