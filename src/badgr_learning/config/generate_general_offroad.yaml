# The general model's off-road data (issue #28 items 1-2): the paper's 170-degree fisheye, the IMU detector
# (impact threshold 0.3 m/s, badgr_drivers config/detectors.yaml), export settings as the default model's.
# 200 world seeds never used elsewhere (200-399) of every off-road world type, plus 8 h of random walk in
# offroad_dense seed 105, the in-place world of experiments/offroad_inplace.yaml (the paper: about 8 h in its
# off-road area). Seeds as generate_general_urban.yaml.
#   rosrun badgr_learning generate $(rospack find badgr_learning)/config/generate_general_offroad.yaml \
#       --out DATA/general_offroad --jobs 2
# 28800 s (8 h) + 200 x (180 + 300 + 135 + 135) s (41.7 h) = 49.7 h of sim time.
camera: fisheye
worlds:
  - {world: offroad_dense, seeds: "105", detector: imu, duration_s: 28800}
  - {world: offroad, seeds: "200-399", detector: imu, duration_s: 180}
  - {world: offroad_dense, seeds: "200-399", detector: imu, duration_s: 300}
  - {world: offroad_thick, seeds: "200-399", detector: imu, duration_s: 135}
  - {world: offroad_forest, seeds: "200-399", detector: imu, duration_s: 135}
export:
  bumpy_threshold_radps: 0.12
  stuck_onset_s: 0.7
