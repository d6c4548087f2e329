# The off-road half of the shipped default model's data (src/badgr_planner/models/default, "Data"), made by
# generate instead of collect_many: 44 worlds x 300 s of sim time with the IMU collision detector, the
# pinhole camera, bumpy above 0.12 rad/s and "stuck" labelled from the stall's onset (stuck_onset_s 0.7, as
# the shipped model's last training stage). Stage `offroad` of models/default/recipe.yaml.
#   rosrun badgr_learning generate $(rospack find badgr_learning)/config/generate_default_offroad.yaml \
#       --out DATA/offroad --jobs 2
# Training seeds only (the experiments use >= 100, the improve loop offroad_dense 9-10); offroad_s6 is
# held out (config/generated_holdout.yaml).
camera: pinhole
duration_s: 300
worlds:
  - {world: offroad, seeds: "1-6", detector: imu}
  - {world: offroad_dense, seeds: "1-8, 11-22", detector: imu}
  - {world: offroad_thick, seeds: "1-18", detector: imu}
export:
  bumpy_threshold_radps: 0.12
  stuck_onset_s: 0.7
