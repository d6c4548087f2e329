# The general model's urban data (issue #28 items 1-2): the paper's 170-degree fisheye, the LIDAR detector
# (impact threshold 0.3 m/s, badgr_drivers config/detectors.yaml), bumpy threshold 0.12 rad/s as the default
# model's. 200 world seeds never used elsewhere (200-399) x 300 s, plus 8 h of random walk in urban seed 105,
# the in-place world of experiments/urban_inplace.yaml (the paper collected its urban hours where it tested).
# Seeds: 1-99 the default model's training worlds, 100-199 evaluation (101-102 the reported experiments,
# 103-104 validation, 105 the in-place worlds), 200-399 this model's.
#   rosrun badgr_learning generate $(rospack find badgr_learning)/config/generate_general_urban.yaml \
#       --out DATA/general_urban --jobs 2
# 200 x 300 s (16.7 h) + 28800 s (8 h) = 24.7 h of sim time.
camera: fisheye
duration_s: 300
worlds:
  - {world: urban, seeds: "105", detector: lidar, duration_s: 28800}
  - {world: urban, seeds: "200-399", detector: lidar}
export:
  bumpy_threshold_radps: 0.12
