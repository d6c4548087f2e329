# State of the autonomous random-walk collector.
uint8 STATE_WAITING = 0          # waiting for fresh sensors / event sources
uint8 STATE_DRIVING = 1          # executing the time-correlated random walk
uint8 STATE_BACKING_UP = 2       # reset manoeuvre: reversing after a collision
uint8 STATE_TURNING = 3          # reset manoeuvre: rotating in place by a random angle
uint8 STATE_FLIPPED = 4          # robot flipped: sim reset requested, or waiting for an operator
uint8 STATE_STALE = 5            # an input is stale: stopped
uint8 STATE_DONE = 6             # duration reached: stopped

Header header                    # time of this status
uint8 state                      # STATE_* constant [-]
string state_name                # human-readable state [-]
float64 time_collected_s         # sim/robot time spent driving since start [s]
float64 distance_m               # odometry path length since start [m]
uint32 collisions                # collision events since start [-]
uint32 resets                    # completed reset manoeuvres [-]
uint32 flips                     # flips since start [-]
uint32 consecutive_collisions    # collisions without a completed drive in between (escalation level) [-]
float32 linear_cmd_mps           # last commanded linear velocity [m/s]
float32 angular_cmd_radps        # last commanded angular velocity [rad/s]
string message                   # last notable event, for logs [-]
