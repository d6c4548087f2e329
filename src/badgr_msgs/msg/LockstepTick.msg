# Lockstep (badgr_sim with lockstep true): the simulator has ended one control period and waits until the
# planner answers for it (cmd_vel_stamped stamped with header.stamp). It names the newest message it has
# published on each planner input, so the planner plans once it holds them all (topics of several
# connections arrive in no fixed order) and never on a free-running timer.
Header header                    # sim time at the end of the period [s]
time image_stamp                 # newest camera/image_raw published (zero: none yet) [s]
time scan_stamp                  # newest scan published (zero: none yet) [s]
time odom_stamp                  # newest odometry/filtered published (zero: none yet) [s]
time fix_stamp                   # newest navsat/fix published (zero: none yet) [s]
time heading_stamp               # newest compass/heading published (zero: none yet) [s]
