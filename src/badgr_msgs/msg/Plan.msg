# One planning step of the MPPI planner: the chosen action sequence (the update's reward-weighted mean, or
# the best sample under use_best_sample) and the model's predictions for the best sample of the step (the
# highest-reward sampled sequence), which the mean is near but not equal to: no forward is run on the mean.
uint8 STATE_PLANNING = 0         # driving on the optimised plan
uint8 STATE_RECOVERING = 1       # LIDAR policy: rotating in place (or backing up), no collision-free sample
uint8 STATE_TRAPPED = 2          # LIDAR policy: a full turn without a free sample, or no safe turn or back-up; stopped
uint8 STATE_GOAL_REACHED = 3     # within the goal radius; stopped
uint8 STATE_STOPPED = 4          # stopped for another reason (stale input, model error, no goal): see stop_reason

Header header                    # stamp of the camera image planned on; frame base_link
string policy                    # badgr | lidar | naive [-]
float32 dt_s                     # time between steps of the sequence [s]
float32[] linear_mps             # chosen linear velocities, H entries [m/s]
float32[] angular_radps          # chosen angular velocities, H entries [rad/s]
float32[] collision_prob         # predicted collision probability per step, of the best sample, H entries [-]
float32[] bumpy_prob             # predicted bumpiness probability per step, of the best sample, H entries [-]
float32[] position_x_m           # predicted x per step in base_link at plan time, of the best sample, H entries [m]
float32[] position_y_m           # predicted y per step in base_link at plan time, of the best sample, H entries [m]
float32 reward                   # reward of the best sample [-]
float32 goal_distance_m          # distance to the GPS goal [m]
float32 goal_bearing_rad         # bearing of the goal in base_link, counter-clockwise [rad]
float32 planning_time_ms         # wall time of this planning step [ms]
uint32 num_samples               # sampled action sequences N [-]
bool goal_reached                # true once within the goal radius [-]
uint8 state                      # STATE_* constant [-]
string stop_reason               # why the planner is stopped (STATE_STOPPED / TRAPPED); empty while driving [-]
float32 rate_hz                  # achieved control rate over the last second of ROS (sim) time [Hz]
