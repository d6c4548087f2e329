# Export settings of loops in off-road target areas: the labels of badgr_learning's generate_default_offroad.yaml
# (bumpy when the detector's 1 s bumpiness exceeds 0.12 rad/s; "stuck" at the onset of a stall, 0.7 s before
# the IMU detector reports it).
bumpy_threshold_radps: 0.12
stuck_onset_s: 0.7
