# Bumpiness label from the IMU: roll/pitch-rate magnitude over a sliding window.
Header header                    # stamp of the newest IMU sample in the window; IMU frame
float32 angular_speed_radps      # mean |(omega_x, omega_y)| over the window [rad/s]
float32 threshold_radps          # threshold in force when this was computed [rad/s]
bool bumpy                       # angular_speed_radps > threshold_radps [-]
float32 window_s                 # length of the window [s]
uint32 samples                   # IMU samples in the window [-]
