# Stamped compass heading in ENU convention (REP 103): east = 0, counter-clockwise positive.
Header header                    # stamp of the measurement; frame of the compass (base_link)
float64 heading_rad              # yaw of base_link in ENU, in (-pi, pi] [rad]
float64 variance_rad2            # measurement variance [rad^2]
