# The urban half of the shipped default model's data (src/badgr_planner/models/default, "Data"), made by
# generate instead of collect_many: 40 urban worlds x 300 s of sim time with the LIDAR collision detector,
# the pinhole camera, bumpy above 0.12 rad/s. Stage `urban` of models/default/recipe.yaml.
#   rosrun badgr_learning generate $(rospack find badgr_learning)/config/generate_default_urban.yaml \
#       --out DATA/urban --jobs 2
# World seeds 1-40 are training worlds (the experiments use seeds >= 100); urban_s6 is held out
# (config/generated_holdout.yaml).
camera: pinhole
duration_s: 300
worlds:
  - {world: urban, seeds: "1-40", detector: lidar}
export:
  bumpy_threshold_radps: 0.12
