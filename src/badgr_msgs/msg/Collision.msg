# A collision (or stuck / flip) event from one of the self-supervised detectors.
uint8 SOURCE_LIDAR = 0           # LidarCollisionDetector: a return inside the inflated footprint
uint8 SOURCE_IMU = 1             # ImuCollisionDetector: impact, stuck or flip from IMU + odometry
uint8 KIND_NONE = 0              # no event
uint8 KIND_CLOSE = 1             # obstacle within the trip distance of the footprint (LIDAR)
uint8 KIND_IMPACT = 2            # sudden drop of linear acceleration / angular velocity (IMU)
uint8 KIND_STUCK = 3             # commanded to move, but body not moving (IMU + odometry)
uint8 KIND_FLIP = 4              # gravity far from the robot's z axis (IMU)

Header header                    # stamp of the sensor message that decided; frame of that sensor
bool collision                   # true while the detector reports a collision [-]
uint8 source                     # SOURCE_* constant [-]
uint8 kind                       # KIND_* constant [-]
float32 nearest_range_m          # LIDAR: range of the return nearest the footprint [m] (NaN if none)
float32 nearest_bearing_rad      # LIDAR: bearing of that return in the laser frame [rad] (NaN if none)
float32 footprint_clearance_m    # LIDAR: distance of that return outside the footprint [m] (<0 inside)
float32 linear_accel_mps2        # IMU: gravity-free linear acceleration magnitude [m/s^2]
float32 angular_speed_radps      # IMU: angular velocity magnitude [rad/s]
float32 body_speed_mps           # odometry: measured forward speed [m/s]
float32 commanded_speed_mps      # cmd_vel: commanded forward speed [m/s]
float32 tilt_rad                 # IMU: angle between gravity and the robot's -z axis [rad]
