# The urban experiment (experiments/urban.yaml: same world, pairs and seeds) with a model that predicts
# 3 s ahead instead of 2 s (H 12; badgr_learning/config/horizon12.yaml) and the planner planning over H 12.
# This model is now the shipped default (badgr_planner/models/default); the results in
# results/archive/horizon_urban ran with it before it was shipped:
#   BADGR_H12_MODEL=$(rospack find badgr_planner)/models/default/model.pt \
#       rosrun badgr_eval run experiments/horizon/urban_h12.yaml --out DIR --jobs 1
name: urban_h12
runs: 3
sim_time_cap_s: 120
rtf: 2
detectors: true
detector: lidar
worlds:
  - type: urban
    seed: 101
    pairs:
      - {start: [5.5, 1.1, 2.514], goal: [-11.3, 13.3]}  # 20.8 m; line: concrete 41%, grass 59%; obstacles on it: wall_0, wall_3, bush_1; paved route 27.3 m
      - {start: [-18.5, -2.9, 0.878], goal: [-3.9, 14.7]}  # 22.9 m; line: concrete 28%, grass 72%; obstacles on it: building_3, wall_3; paved route 29.7 m
      - {start: [-15.7, 10.9, -0.74], goal: [0.5, -3.9]}  # 21.9 m; line: concrete 57%, grass 43%; obstacles on it: building_3, bush_5, pole_10; paved route 26.3 m
      - {start: [11.1, -9.7, 2.554], goal: [-14.7, 7.5]}  # 31.0 m; line: concrete 40%, grass 60%; obstacles on it: building_3, bush_5, pole_10; paved route 38.9 m
      - {start: [-10.7, 7.9, -0.45], goal: [12.1, -3.1]}  # 25.3 m; line: concrete 43%, grass 57%; obstacles on it: bush_8, bush_9, pole_7; paved route 31.3 m
methods:
  - {name: badgr_h12, policy: badgr, rtf: 1, model: $BADGR_H12_MODEL, planner: {horizon: 12}}
