# Defaults of the collector node (badgr_learning/nodes/collector), loaded by collect.launch.
# Names, units and meaning: README_collect.md ("Collection"); the same values are the in-class defaults of
# badgr_learning.collector (RandomWalkConfig, CollectorConfig). An unknown name is an error at start-up.
# Random walk: latent Ornstein-Uhlenbeck process per dimension, clipped into the limits, held dt_s.
# The limits (linear_min_mps, linear_max_mps, angular_min_radps, angular_max_radps) are the robot's: they
# come from the robot profile (badgr_drivers/config/robots/<robot>.yaml), which collect.launch loads after this file.
linear_std_mps: 0.125          # stationary std of the latent process [m/s]
linear_tau_s: 2.0              # correlation time [s]: autocorrelation exp(-k dt_s / tau)
angular_std_radps: 0.5         # [rad/s]
angular_tau_s: 1.0             # [s]
dt_s: 0.25                     # hold period of one command = the dataset / planner step [s]
# Reset manoeuvre after a collision, with escalation.
backup_speed_mps: 0.5          # reverse speed [m/s]
backup_distance_m: 0.6         # back-up distance at level 1 [m]
backup_max_distance_m: 2.0     # cap of the escalated back-up [m]
turn_speed_radps: 1.0          # in-place turn speed [rad/s]
turn_min_rad: 0.7853981633974483   # turn angle ~ U[min, max] (random sign) at level 1: 45 deg ...
turn_max_rad: 2.356194490192345    # ... to 135 deg [rad]
escalation_factor: 1.5         # distance and angle range x this per consecutive collision [-]
max_escalation_level: 4        # [-]
drive_clear_s: 2.0             # clear driving this long ends the escalation [s]
max_consecutive_collisions: 8  # trapped: handled like a flip [-]
maneuver_timeout_factor: 2.0   # a manoeuvre odometry does not confirm ends after factor * nominal + 1 s [-]
stuck_timeout_s: 5.0           # odometry watchdog: driving this long with ...
stuck_distance_m: 0.15         # ... less path than this is a collision [m]; 0 = off
# Flips and safety.
flip_tilt_rad: 1.0471975511965976  # IMU tilt above 60 deg ...
flip_hold_s: 1.0               # ... for 1 s is a flip [s]; flip_tilt_rad 0 = off
reset_retry_s: 2.0             # retry a failed sim/reset after [s]
max_input_age_s: 1.0           # events/collision, events/bumpiness, odometry, imu older than this: stop [s]
max_odom_jump_m: 2.0           # odometry step longer than this is a teleport, not path [m]
