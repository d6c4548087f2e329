# The self-improvement experiment's initial area (README.md here): the default model's 40 urban worlds x 300 s
# of sim time through generate, with the LIDAR collision detector and bumpy above 0.12 rad/s, rendered with
# the paper's 170-degree fisheye (the pinhole's 106 degrees cannot see the ground a hard turn ends on). Stage
# `urban` of initial_recipe.yaml:
#   rosrun badgr_learning generate $(rospack find badgr_eval)/experiments/self_improvement/generate_initial_urban.yaml \
#       --out DATA/self_improvement/initial/urban --jobs 2
# urban_s6 is held out by train_initial.yaml.
camera: fisheye
duration_s: 300
worlds:
  - {world: urban, seeds: "1-40", detector: lidar}
export:
  bumpy_threshold_radps: 0.12
