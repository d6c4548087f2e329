# Planner parameters (private namespace of the planner nodelet / node). Defaults of the paper and its
# released code (see README); launch args override policy, model, goal, rate, seed, alpha_pos, alpha_bumpy.
rate: 4.0                     # control rate [Hz]; 10 Hz supported (the warm start shifts by the elapsed time);
                              # a throttled warning when the achieved rate (ROS time) is below 0.9 x this
lockstep: false               # true: no timer; one step per tick of a simulator in lockstep (sim/lockstep),
                              # answered on cmd_vel_stamped (launch arg lockstep; badgr_sim README)
goal_radius_m: 2.0            # goal reached within this distance: stop and report [m]
max_goal_distance_m: 10000.0  # goals farther from the robot's fix are refused [m]
# Optimizer (Algorithm 2): N sequences of H steps, one iteration per control step.
num_samples: 4096             # N [-]
horizon: 0                    # H [-]; 0: the model's (model.json) under policy badgr, 8 (2 s) under
                              # lidar and naive; a value set here must equal the model's
dt: 0.25                      # model step [s]; must equal the model's
sigma: 1.0                    # noise std in units of half the action range [-]
beta: 0.6                     # time correlation of the samples [-]
gamma: 50.0                   # sharpness of the reward-weighted update, (0, 1e6] [-]
horizon_reduction: mean       # cost over the horizon: mean (released code, with gamma 50) | sum (the paper's eq.)
filter_init: zero             # a~_{-1}: zero (the paper; centre of the range) | previous (released code: a^_0)
use_best_sample: false        # false: the paper's reward-weighted mean; true: execute the best sample (see README)
constant_samples: 0           # K of the N samples held constant over the horizon, evenly over the limits (not in the paper; README)
linear_min_mps: 0.75          # action limits (required: the planner has no default; the robot profile
                              # overrides them); under policy badgr they must equal the model.json's [m/s]
linear_max_mps: 1.25
angular_min_radps: -1.0       # [rad/s]
angular_max_radps: 1.0
plan_linear: false            # the released code fixed the linear velocity and planned only the yaw rate
plan_angular: true
fixed_linear_mps: 0.8         # linear velocity when plan_linear is false [m/s]
fixed_angular_radps: 0.0      # angular velocity when plan_angular is false [rad/s]
# Reward R = -sum_t [R_coll + alpha_pos R_pos + alpha_bum R_bum] (+ optional terms, 0 = off); live via
# dynamic_reconfigure under the same names.
alpha_pos: 1.0
goal_angle_form: linear       # R_pos of the angle to the goal: linear (the paper: angle / pi) | sigmoid (the
                              # released code: sigmoid(scale (angle / pi - center)), ~0 inside the cone of
                              # center * 180 deg, ~1 outside; README "The goal term")
goal_sigmoid_center: 0.4      # sigmoid form: angle / pi of the step, [0, 1] (0.4: 72 deg) [-]
goal_sigmoid_scale: 100.0     # sigmoid form: steepness, [1, 1000] (100: 0.1 to 0.9 within 68-76 deg) [-]
alpha_bumpy: 1.0
action_magnitude_weight: 0.0
action_smoothness_weight: 0.0
# Input watchdog: the robot stops while any input the policy uses is older than this [s].
max_age_camera_s: 0.5
max_age_scan_s: 0.5
max_age_odom_s: 0.5
max_age_gps_s: 1.5
max_age_heading_s: 1.0
# Learned model (policy badgr); its image size comes from model.json (images of another size are resized,
# area interpolation)
num_threads: 2                # threads of the model forward (its operator; the rest on one)
profiling_executor: false     # TorchScript profiling executor (false measured faster and steadier)
precision: auto               # model forward: auto (bf16 where the CPU has AVX512-BF16 or AMX-BF16, else fp32;
                              # logged at load) | fp32 | bf16 (forced: emulated, slower, on a CPU without it)
# LIDAR model (policy lidar): unicycle rollout, collision when the inflated footprint holds a scan point.
footprint_length_m: 0.51      # Jackal 0.508 m [m]
footprint_width_m: 0.43       # Jackal 0.430 m [m]
footprint_margin_m: 0.2       # inflation on every side [m]; = the LIDAR detector's trip_distance_m, so the
                              # policy keeps out of what the collector calls a collision
lidar_rotate_in_place: true   # no sampled path free: rotate in place (the paper's LIDAR policy); full turn -> trapped;
                              # the swept footprint is checked first: blocked -> the other way; both -> trapped
recovery_sweep_s: 0.5         # the swept check covers max(control period, this) of rotation at the angular limit [s]
recovery_margin_m: 0.1        # clearance the turning footprint keeps from scan points [m] (< footprint_margin_m)
recovery_backup_m: 0.3        # both turns blocked: back up straight at most this far, rear checked alike, then turn
                              # again; still blocked -> trapped [m] (0 = never: the paper's rotate-only policy)
recovery_backup_mps: 0.2      # reversing speed of that back-up [m/s]
laser_x_m: 0.12               # laser position in base_link (sim Jackal: 0.12, 0, 0.20) [m]
laser_y_m: 0.0
laser_yaw_rad: 0.0
# Naive policy: angular = clip(naive_gain * goal bearing), linear = fixed_linear_mps.
naive_gain: 1.0               # [1/s]
marker_candidates: 64         # sampled trajectories drawn in planner/candidates (0 = none)
seed: -1                      # noise seed; -1 = random
